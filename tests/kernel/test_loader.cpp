// The plugin loader against real libraries: good ones load and list, broken
// ones are refused with an InputError naming the file and the reason (never
// a crash), directory scans skip what is not a gopla plugin with a warning.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/kernel/plugin_loader.hpp"
#include "gopla/types/placement.hpp"
#include "gopla/types/request.hpp"
#include "support/pipelines.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

namespace fs = std::filesystem;
using gopla::PluginLoader;

class Loader : public testing::Test {
 protected:
  bool has(const std::string& kind, const std::string& name) const {
    return registry_.find(kind, name) != nullptr;
  }

  // The warnings that mention `text`.
  std::size_t warned(const std::string& text) const {
    std::size_t n = 0;
    for (const auto& w : warnings_) n += w.find(text) != std::string::npos ? 1 : 0;
    return n;
  }

  std::string all_warnings() const {
    std::string out;
    for (const auto& w : warnings_) out += w + "\n";
    return out;
  }

  gopla::Registry registry_;
  std::vector<std::string> warnings_;
  PluginLoader loader_{registry_, [this](const std::string& w) { warnings_.push_back(w); }};
};

TEST_F(Loader, LoadsAndListsTheGoodLibrary) {
  loader_.load_file(GOPLA_TEST_GOOD_PLUGIN);
  EXPECT_TRUE(warnings_.empty()) << all_warnings();
  ASSERT_EQ(registry_.all().size(), 10u);
  EXPECT_EQ(registry_.kinds(),
            (std::vector<std::string>{"cost", "detector", "mapper", "planner", "translator"}));
  std::vector<std::string> detectors;
  for (const auto* p : registry_.of_kind("detector")) detectors.push_back(p->descriptor.name);
  EXPECT_EQ(detectors, (std::vector<std::string>{"boxes", "refine", "spin", "typed"}));
  const auto canonical = fs::canonical(GOPLA_TEST_GOOD_PLUGIN);
  for (const auto& p : registry_.all()) {
    EXPECT_EQ(p.library, canonical.string()) << p.descriptor.name;
    EXPECT_NE(p.library_handle, nullptr) << p.descriptor.name;
  }
  EXPECT_EQ(loader_.loaded(), (std::vector<fs::path>{canonical}));
  EXPECT_TRUE(registry_.find("planner", "grid")->descriptor.accepts_costs);
}

TEST_F(Loader, LoadingTheSameFileTwiceIsANoOp) {
  loader_.load_file(GOPLA_TEST_GOOD_PLUGIN);
  const fs::path roundabout = fs::path(GOPLA_TEST_GOOD_PLUGIN).parent_path() / ".." / "good" / "good.so";
  loader_.load_file(roundabout);
  EXPECT_EQ(registry_.all().size(), 10u);
  EXPECT_EQ(loader_.loaded().size(), 1u);
}

TEST_F(Loader, ACopyCannotRegisterTheSameNamesAgain) {
  TempDir dir;
  const auto copy = dir.copy(GOPLA_TEST_GOOD_PLUGIN, "copy.so");
  loader_.load_file(GOPLA_TEST_GOOD_PLUGIN);
  try {
    loader_.load_file(copy);
    FAIL() << "a second library registered the same plugins";
  } catch (const gopla::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(copy.string() + ": ", 0), 0u) << what;
    EXPECT_NE(what.find("plugin 'boxes' is already registered by " +
                        fs::canonical(GOPLA_TEST_GOOD_PLUGIN).string()),
              std::string::npos)
        << what;
  }
  EXPECT_EQ(registry_.all().size(), 10u);  // nothing of the copy was added
}

TEST_F(Loader, PipelineAcrossLibraries) {
  loader_.load_file(GOPLA_TEST_GOOD_PLUGIN);
  auto pipeline = gopla::Pipeline::load_string(registry_, kBasePipeline);
  const auto result = pipeline.run({{"request", gopla::Payload::make(gopla::Request{})}});
  EXPECT_EQ(result.timings.size(), 4u);
  EXPECT_EQ(result.find_type("gopla.Placement")->get<gopla::Placement>().candidates.size(), 5u);
  EXPECT_EQ(pipeline.stages()[0].library, fs::canonical(GOPLA_TEST_GOOD_PLUGIN).string());
}

struct Broken {
  const char* name;
  const char* file;
  const char* reason;  // follows "FILE: "
};

void PrintTo(const Broken& b, std::ostream* out) {
  *out << b.name;
}

class BrokenLibrary : public Loader, public testing::WithParamInterface<Broken> {};

TEST_P(BrokenLibrary, IsRefusedByName) {
  const Broken& b = GetParam();
  try {
    loader_.load_file(b.file);
    FAIL() << b.file << " was loaded";
  } catch (const gopla::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(std::string(b.file) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(b.reason), std::string::npos) << what;
  }
  EXPECT_TRUE(registry_.all().empty());
  EXPECT_TRUE(loader_.loaded().empty());
}

INSTANTIATE_TEST_SUITE_P(
    Loader, BrokenLibrary,
    testing::Values(Broken{"missing_entry", GOPLA_TEST_MISSING_ENTRY_PLUGIN,
                           "not a gopla plugin: it does not export gopla_plugin_abi_v1"},
                    Broken{
                        "abi_only", GOPLA_TEST_ABI_ONLY_PLUGIN,
                        "not a gopla plugin: it exports gopla_plugin_abi_v1 but not gopla_plugin_entry_v1"},
                    Broken{"abi_mismatch", GOPLA_TEST_ABI_MISMATCH_PLUGIN,
                           "ABI mismatch: built for gopla ABI 999.0, this kernel has ABI 2.0"},
                    Broken{"entry_throws", GOPLA_TEST_ENTRY_THROWS_PLUGIN,
                           "plugin registration failed: registration exploded"},
                    Broken{"foreign", GOPLA_TEST_FOREIGN_LIBRARY,
                           "not a gopla plugin: it does not export gopla_plugin_abi_v1"},
                    Broken{"directory", GOPLA_TEST_MIXED_DIR, "not a regular file"},
                    Broken{"missing_file", GOPLA_TEST_MIXED_DIR "/absent.so", "plugin library not found"}),
    [](const testing::TestParamInfo<Broken>& info) { return std::string(info.param.name); });

TEST_F(Loader, NotAnElfFile) {
  TempDir dir;
  const auto garbage = dir.write("garbage.so", "this is not a shared library\n");
  try {
    loader_.load_file(garbage);
    FAIL();
  } catch (const gopla::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(garbage.string() + ": not a shared library (", 0), 0u) << what;
  }
  const auto empty = dir.write("empty.so", "");
  EXPECT_THROW(loader_.load_file(empty), gopla::InputError);
}

TEST_F(Loader, AbiMismatchNeverCallsTheEntry) {
  try {
    loader_.load_file(GOPLA_TEST_ABI_MISMATCH_PLUGIN);
    FAIL();
  } catch (const gopla::InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("was called"), std::string::npos) << e.what();
  }
}

// Reading a foreign library's symbols must not load it: its initialiser would run.
TEST_F(Loader, ForeignCodeNeverRuns) {
  ASSERT_EQ(std::getenv("GOPLA_TEST_FOREIGN_LOADED"), nullptr);
  EXPECT_THROW(loader_.load_file(GOPLA_TEST_FOREIGN_LIBRARY), gopla::InputError);
  loader_.load_directory(GOPLA_TEST_MIXED_DIR);
  EXPECT_EQ(std::getenv("GOPLA_TEST_FOREIGN_LOADED"), nullptr);
}

TEST_F(Loader, DirectoryScanSkipsForeignLibrariesWithAWarning) {
  loader_.load_directory(GOPLA_TEST_MIXED_DIR);
  EXPECT_TRUE(has("detector", "second"));
  EXPECT_EQ(registry_.all().size(), 1u);
  ASSERT_EQ(warnings_.size(), 1u) << all_warnings();
  EXPECT_EQ(warnings_[0],
            "skipping " + (fs::path(GOPLA_TEST_MIXED_DIR) / "foreign.so").string() + ": not a gopla plugin");
}

// One bad library does not take the others down.
TEST_F(Loader, DirectoryScanReportsBrokenPluginsAndLoadsTheRest) {
  TempDir dir;
  dir.copy(GOPLA_TEST_GOOD_PLUGIN, "a_good.so");
  dir.copy(GOPLA_TEST_ABI_MISMATCH_PLUGIN, "abi_mismatch.so");
  dir.copy(GOPLA_TEST_ENTRY_THROWS_PLUGIN, "entry_throws.so");
  dir.copy(GOPLA_TEST_MISSING_ENTRY_PLUGIN, "missing_entry.so");
  dir.copy(GOPLA_TEST_FOREIGN_LIBRARY, "foreign.so");
  dir.copy(GOPLA_TEST_SECOND_PLUGIN, "z_second.so");
  dir.write("garbage.so", "not ELF");
  dir.write("README.txt", "not a library at all");
  loader_.load_directory(dir.path());
  EXPECT_EQ(registry_.all().size(), 11u);
  EXPECT_TRUE(has("detector", "boxes"));
  EXPECT_TRUE(has("detector", "second"));
  EXPECT_FALSE(has("detector", "doomed"));
  EXPECT_EQ(loader_.loaded().size(), 2u);
  const std::string p = dir.path().string() + "/";
  EXPECT_EQ(warned("skipping " + p + "abi_mismatch.so: ABI mismatch: built for gopla ABI 999.0"), 1u)
      << all_warnings();
  EXPECT_EQ(warned("skipping " + p + "entry_throws.so: plugin registration failed: registration exploded"),
            1u)
      << all_warnings();
  EXPECT_EQ(warned("skipping " + p + "missing_entry.so: not a gopla plugin"), 1u) << all_warnings();
  EXPECT_EQ(warned("skipping " + p + "foreign.so: not a gopla plugin"), 1u) << all_warnings();
  EXPECT_EQ(warned("skipping " + p + "garbage.so: not a gopla plugin"), 1u) << all_warnings();
  EXPECT_EQ(warned("README"), 0u) << all_warnings();
  EXPECT_EQ(warnings_.size(), 5u) << all_warnings();
}

TEST_F(Loader, MissingDirectoryIsAWarning) {
  const fs::path missing = fs::path(GOPLA_TEST_MIXED_DIR) / "no-such-folder";
  loader_.load_directory(missing);
  ASSERT_EQ(warnings_.size(), 1u);
  EXPECT_EQ(warnings_[0], "plugin folder " + missing.string() + " does not exist");
}

TEST_F(Loader, ThrowingConstructorBecomesAnError) {
  loader_.load_file(GOPLA_TEST_GOOD_PLUGIN);
  loader_.load_file(GOPLA_TEST_THROWING_CTOR_PLUGIN);
  const std::string stage = "gopla: 1\nstages:\n  - { id: detect, kind: detector, plugin: throwing";
  try {
    (void)gopla::Pipeline::load_string(registry_, stage + " }\n");
    FAIL();
  } catch (const gopla::InputError& e) {
    FAIL() << "a plain exception became an InputError: " << e.what();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(), "stage 'detect' (plugin throwing): construction failed: constructor exploded");
  }
  try {
    (void)gopla::Pipeline::load_string(registry_, stage + ", params: { what: input } }\n");
    FAIL();
  } catch (const gopla::InputError& e) {
    EXPECT_STREQ(e.what(), "stage 'detect' (plugin throwing): the configuration makes no sense");
  }
}

TEST_F(Loader, ThrowingCostConstructorNamesTheTerm) {
  loader_.load_file(GOPLA_TEST_GOOD_PLUGIN);
  loader_.load_file(GOPLA_TEST_THROWING_CTOR_PLUGIN);
  gopla::LoadOptions options;
  options.overrides = {{"plan.costs.bad.plugin=throwing_cost", 1}};
  try {
    (void)gopla::Pipeline::load_string(registry_, kBasePipeline, "p.yaml", options);
    FAIL();
  } catch (const gopla::Error& e) {
    EXPECT_STREQ(e.what(),
                 "stage 'plan.bad' (plugin throwing_cost): construction failed: cost constructor exploded");
  }
}

class SearchPath : public Loader {};

TEST_F(SearchPath, OrderIsBuiltinThenEnvironmentThenExtra) {
  const ScopedEnv env("GOPLA_PLUGIN_PATH", "/a:/b::/c:");
  const auto path = PluginLoader::search_path({"/x", "/y/lib.so"});
  const auto builtin = PluginLoader::builtin_directory();
  ASSERT_FALSE(builtin.empty());
  EXPECT_EQ(builtin.filename(), "plugins");
  EXPECT_EQ(builtin.parent_path().filename(), "gopla");
  EXPECT_EQ(path, (std::vector<fs::path>{builtin, "/a", "/b", "/c", "/x", "/y/lib.so"}));
}

TEST_F(SearchPath, WithoutTheVariable) {
  const ScopedEnv env("GOPLA_PLUGIN_PATH", std::nullopt);
  EXPECT_EQ(PluginLoader::search_path({"/x"}),
            (std::vector<fs::path>{PluginLoader::builtin_directory(), "/x"}));
}

TEST_F(SearchPath, LoadsFoldersAndFilesFromTheVariable) {
  const fs::path missing = fs::path(GOPLA_TEST_MIXED_DIR) / "no-such-folder";
  const ScopedEnv env("GOPLA_PLUGIN_PATH", std::string(GOPLA_TEST_MIXED_DIR) + ":" + missing.string() + ":" +
                                               GOPLA_TEST_GOOD_PLUGIN);
  loader_.load_search_path();
  EXPECT_TRUE(has("detector", "second"));
  EXPECT_TRUE(has("detector", "boxes"));
  EXPECT_EQ(warned("GOPLA_PLUGIN_PATH entry " + missing.string() + " does not exist"), 1u) << all_warnings();
  EXPECT_EQ(warned("foreign.so: not a gopla plugin"), 1u) << all_warnings();
}

TEST_F(SearchPath, ExtraEntriesMustExistAndLoad) {
  const ScopedEnv env("GOPLA_PLUGIN_PATH", std::nullopt);
  const fs::path missing = fs::path(GOPLA_TEST_MIXED_DIR) / "no-such-folder";
  try {
    loader_.load_search_path({missing});
    FAIL();
  } catch (const gopla::InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": plugin path does not exist");
  }
  // A library named explicitly must load; in a scanned folder it would only be skipped.
  EXPECT_THROW(loader_.load_search_path({GOPLA_TEST_ABI_MISMATCH_PLUGIN}), gopla::InputError);
  loader_.load_search_path({GOPLA_TEST_GOOD_PLUGIN, GOPLA_TEST_MIXED_DIR});
  EXPECT_TRUE(has("planner", "grid"));
  EXPECT_TRUE(has("detector", "second"));
}

TEST(AbiMismatch, ComparesEveryField) {
  const GoplaAbiDescriptor kernel = gopla::make_abi_descriptor();
  EXPECT_EQ(gopla::abi_mismatch(kernel, kernel), "");
  auto changed = [&](auto edit) {
    GoplaAbiDescriptor d = kernel;
    edit(d);
    return gopla::abi_mismatch(kernel, d);
  };
  EXPECT_EQ(changed([](auto& d) { d.magic = 0; }), "ABI descriptor has a wrong magic number");
  EXPECT_EQ(changed([](auto& d) { d.abi_major = 3; }), "built for gopla ABI 3.0, this kernel has ABI 2.0");
  EXPECT_EQ(changed([](auto& d) { d.abi_minor = 7; }),
            "built for a newer gopla ABI 2.7 than this kernel's 2.0");
  EXPECT_NE(
      changed([](auto& d) { std::snprintf(d.stdlib, sizeof d.stdlib, "libc++"); }).find("standard library"),
      std::string::npos);
  EXPECT_NE(changed([](auto& d) { std::snprintf(d.cxx_abi, sizeof d.cxx_abi, "msvc"); }).find("C++ ABI"),
            std::string::npos);
  EXPECT_NE(changed([](auto& d) { d.cxx11_string = 0; }).find("_GLIBCXX_USE_CXX11_ABI=0"), std::string::npos);
  EXPECT_NE(changed([](auto& d) { d.debug_stdlib = 1; }).find("_GLIBCXX_DEBUG"), std::string::npos);
  EXPECT_EQ(changed([](auto& d) { d.cxx_standard = 2017; }), "built as C++17, gopla needs C++20");
}

}  // namespace
}  // namespace gopla_test
