// A plugin library stays loaded while anything made by its code lives: stage
// objects, cost terms and the payloads they output — even after the registry
// and the pipeline are gone. Then it is unloaded.
#include <dlfcn.h>

#include <optional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/request.hpp"
#include "support/pipelines.hpp"

namespace gopla_test {
namespace {

bool is_loaded(const char* library) {
  void* handle = dlopen(library, RTLD_LAZY | RTLD_NOLOAD);
  if (handle == nullptr) return false;
  dlclose(handle);
  return true;
}

TEST(Lifetime, ObjectsAndResultsKeepTheirLibraryLoaded) {
  const char* good = GOPLA_TEST_GOOD_PLUGIN;
  ASSERT_FALSE(is_loaded(good)) << "another test left the library loaded";
  std::optional<gopla::Pipeline> pipeline;
  {
    gopla::Registry registry;
    gopla::PluginLoader(registry).load_file(good);
    ASSERT_TRUE(is_loaded(good));
    pipeline.emplace(gopla::Pipeline::load_string(registry, kBasePipeline));
  }
  // The registry is gone: the stage objects hold the library.
  ASSERT_TRUE(is_loaded(good));
  EXPECT_EQ(pipeline->stages().size(), 4u);
  std::optional<gopla::RunResult> result =
      pipeline->run({{"request", gopla::Payload::make(gopla::Request{})}});
  pipeline.reset();
  // The pipeline is gone: the payloads (made and deleted by library code) hold it.
  ASSERT_TRUE(is_loaded(good));
  EXPECT_EQ(result->find("detect.detections")->get<gopla::Detections>().items.size(), 3u);
  const nlohmann::json j = result->to_json();  // runs the library's serialiser
  EXPECT_EQ(j["outputs"]["detect.detections"]["type"], "gopla.Detections");
  EXPECT_EQ(j["outputs"]["detect.detections"]["value"]["objects"].size(), 3u);
  result.reset();
  EXPECT_FALSE(is_loaded(good)) << "nothing of the library lives, yet it is still loaded";
}

TEST(Lifetime, FailedLoadLeavesNothingLoaded) {
  gopla::Registry registry;
  gopla::PluginLoader loader(registry, [](const std::string&) {});
  EXPECT_THROW(loader.load_file(GOPLA_TEST_ENTRY_THROWS_PLUGIN), gopla::InputError);
  EXPECT_FALSE(is_loaded(GOPLA_TEST_ENTRY_THROWS_PLUGIN));
  EXPECT_THROW(loader.load_file(GOPLA_TEST_ABI_MISMATCH_PLUGIN), gopla::InputError);
  EXPECT_FALSE(is_loaded(GOPLA_TEST_ABI_MISMATCH_PLUGIN));
}

}  // namespace
}  // namespace gopla_test
