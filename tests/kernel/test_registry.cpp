// The registry: descriptor checks, duplicates, lookups and object creation.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/kernel/registry.hpp"
#include "gopla_test/fixture_plugins.hpp"

namespace gopla_test {
namespace {

using gopla::ParamSpec;
using gopla::PluginDescriptor;
using gopla::RegisteredPlugin;
using gopla::Registry;

RegisteredPlugin plugin(PluginDescriptor d, gopla::PluginFactory factory = {}) {
  if (!factory) {
    factory = [](const gopla::StageConfig& c) -> std::unique_ptr<gopla::PluginObject> {
      return std::make_unique<Refine>(c);
    };
  }
  return RegisteredPlugin{nullptr, std::move(d), std::move(factory), "(test)"};
}

PluginDescriptor named(std::string name, std::string kind = "detector") {
  PluginDescriptor d;
  d.name = std::move(name);
  d.kind = std::move(kind);
  return d;
}

std::string add_error(PluginDescriptor d) {
  Registry registry;
  try {
    registry.add(plugin(std::move(d)));
  } catch (const gopla::Error& e) {
    return e.what();
  }
  return "";
}

TEST(Registry, RefusesInvalidDescriptors) {
  EXPECT_EQ(add_error(named("")), "plugin '' (detector): invalid descriptor: empty name");
  EXPECT_EQ(add_error(named("x", "")), "plugin 'x' (): invalid descriptor: empty kind");
  EXPECT_EQ(add_error(named("x").param(ParamSpec::integer(""))),
            "plugin 'x' (detector): invalid descriptor: parameter without a name");
  EXPECT_EQ(add_error(named("x").param(ParamSpec::integer("n")).param(ParamSpec::real("n"))),
            "plugin 'x' (detector): invalid descriptor: parameter 'n' declared twice");
  EXPECT_EQ(add_error(named("x").param(ParamSpec::enumeration("e", {}))),
            "plugin 'x' (detector): invalid descriptor: enum 'e' has no choices");
  EXPECT_EQ(add_error(named("x").param(ParamSpec::integer("n").def(1).mandatory())),
            "plugin 'x' (detector): invalid descriptor: required parameter 'n' has a default");
  EXPECT_EQ(add_error(named("x").input({"a", "t", true, ""}).input({"a", "t", true, ""})),
            "plugin 'x' (detector): invalid descriptor: input port 'a' declared twice");
  EXPECT_EQ(add_error(named("x").output({"a", "t", true, ""}).output({"a", "u", true, ""})),
            "plugin 'x' (detector): invalid descriptor: output port 'a' declared twice");
  EXPECT_EQ(add_error(named("x").output({"a", "t", true, "", true})),
            "plugin 'x' (detector): invalid descriptor: output port 'a' cannot come from the caller");
  EXPECT_EQ(add_error(named("x")), "");
}

TEST(Registry, RefusesDuplicatesPerKind) {
  Registry registry;
  registry.add(plugin(named("same")));
  registry.add(plugin(named("same", "mapper")));  // another kind: fine
  try {
    registry.add(plugin(named("same")));
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(), "detector plugin 'same' from (test) is already registered by (test)");
  }
  EXPECT_EQ(registry.all().size(), 2u);
}

TEST(Registry, Lookups) {
  const Registry registry = fixture_registry();
  EXPECT_EQ(registry.kinds(),
            (std::vector<std::string>{"cost", "detector", "mapper", "planner", "translator"}));
  ASSERT_NE(registry.find("planner", "grid"), nullptr);
  EXPECT_EQ(registry.find("planner", "grid")->library, "(built in)");
  EXPECT_EQ(registry.find("detector", "grid"), nullptr);
  EXPECT_EQ(registry.find("planner", "nope"), nullptr);
  std::vector<std::string> costs;
  for (const auto* p : registry.of_kind("cost")) costs.push_back(p->descriptor.name);
  EXPECT_EQ(costs, (std::vector<std::string>{"distance", "yaw"}));
  EXPECT_TRUE(registry.of_kind("nothing").empty());
}

TEST(Registry, DescriptorLookups) {
  PluginDescriptor d = Refine::describe();
  EXPECT_TRUE(d.params.empty());
  EXPECT_EQ(d.find_param("nope"), nullptr);
  ASSERT_NE(d.find_input("previous"), nullptr);
  EXPECT_FALSE(d.find_input("previous")->required);
  EXPECT_EQ(d.find_input("absent"), nullptr);
  ASSERT_NE(d.find_output("detections"), nullptr);
  EXPECT_EQ(d.find_output("detections")->type, "gopla.Detections");
  d.optional_input("request");
  EXPECT_FALSE(d.find_input("request")->required);
  EXPECT_THROW(d.optional_input("absent"), gopla::Error);
  EXPECT_NE(Boxes::describe().find_param("count"), nullptr);
  EXPECT_EQ(Boxes::describe().find_param("absent"), nullptr);
}

TEST(Registry, CreateConvertsConstructorFailures) {
  Registry registry;
  registry.add(plugin(named("plain"), [](const gopla::StageConfig&) -> std::unique_ptr<gopla::PluginObject> {
    throw std::runtime_error("no memory for you");
  }));
  registry.add(plugin(named("input"), [](const gopla::StageConfig&) -> std::unique_ptr<gopla::PluginObject> {
    throw gopla::InputError("bad value");
  }));
  registry.add(plugin(named("odd"),
                      [](const gopla::StageConfig&) -> std::unique_ptr<gopla::PluginObject> { throw 7; }));
  registry.add(plugin(named("null"), [](const gopla::StageConfig&) -> std::unique_ptr<gopla::PluginObject> {
    return nullptr;
  }));
  const gopla::StageConfig config{"s", "", {}, {}};
  auto message = [&](const char* name) -> std::string {
    try {
      (void)registry.create(*registry.find("detector", name), config);
    } catch (const gopla::InputError& e) {
      return std::string("InputError: ") + e.what();
    } catch (const gopla::Error& e) {
      return std::string("Error: ") + e.what();
    }
    return "no exception";
  };
  EXPECT_EQ(message("plain"), "Error: stage 's' (plugin plain): construction failed: no memory for you");
  EXPECT_EQ(message("input"), "InputError: stage 's' (plugin input): bad value");
  EXPECT_EQ(message("odd"), "Error: stage 's' (plugin odd): construction failed with an unknown exception");
  EXPECT_EQ(message("null"), "Error: stage 's' (plugin null): factory returned nothing");
}

TEST(Registry, RegistrarCountsAndLabels) {
  Registry registry;
  auto handle = std::make_shared<int>(0);
  {
    gopla::Registrar registrar(registry, "libx.so", handle);
    registrar.add<Boxes>();
    registrar.add<Yaw>();
    EXPECT_EQ(registrar.added(), 2);
  }
  ASSERT_NE(registry.find("cost", "yaw"), nullptr);
  EXPECT_EQ(registry.find("cost", "yaw")->library, "libx.so");
  EXPECT_EQ(registry.find("cost", "yaw")->library_handle, handle);
  EXPECT_EQ(handle.use_count(), 3);  // `handle` and the two registered plugins
  // Objects keep the handle alive through their deleter.
  auto object =
      registry.create(*registry.find("detector", "boxes"),
                      gopla::StageConfig{"d", "boxes", gopla::Params({{"count", 1}, {"fail", "never"}}), {}});
  registry = Registry{};
  EXPECT_EQ(handle.use_count(), 2);  // `handle` and the object's deleter
  object.reset();
  EXPECT_EQ(handle.use_count(), 1);
}

}  // namespace
}  // namespace gopla_test
