// Where gopla finds its files (gopla/kernel/install_paths.hpp): beside the
// kernel library, in this build tree's share/gopla; pipelines by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gopla/kernel/error.hpp"
#include "gopla/kernel/install_paths.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

namespace fs = std::filesystem;

TEST(InstallPaths, EverythingIsFoundBesideTheKernelLibrary) {
  const ScopedEnv env("GOPLA_DATA_DIR", std::nullopt);
  const fs::path lib = gopla::install::library_directory();
  ASSERT_FALSE(lib.empty());
  EXPECT_TRUE(fs::exists(lib / "libgopla_kernel.so")) << lib;
  EXPECT_EQ(gopla::install::plugin_directory(), lib / "gopla" / "plugins");
  const fs::path data = gopla::install::data_directory();
  ASSERT_FALSE(data.empty());
  EXPECT_EQ(data, lib.parent_path() / "share" / "gopla");  // the build tree: build/lib, build/share/gopla
  EXPECT_TRUE(fs::is_regular_file(data / "pipelines/gopla-offline.yaml"));
  EXPECT_EQ(gopla::install::data_file("data/categories.yaml"), data / "data/categories.yaml");
  EXPECT_TRUE(gopla::install::data_file("data/no-such-file.yaml").empty());
}

TEST(InstallPaths, PipelinesByNameOrPath) {
  const ScopedEnv env("GOPLA_DATA_DIR", std::nullopt);
  const fs::path folder = gopla::install::data_directory() / "pipelines";
  for (const char* name : {"gopla-offline", "gopla-offline.yaml", "pipelines/gopla-offline.yaml"})
    EXPECT_EQ(gopla::install::pipeline_by_name(name), folder / "gopla-offline.yaml") << name;
  EXPECT_EQ(gopla::install::pipeline_by_name("ablations/offline_no_collision"),
            folder / "ablations/offline_no_collision.yaml");
  // Not names: empty, outside the folder, absolute.
  for (const char* name : {"", "no-such-pipeline", "../data/categories", "/etc/passwd"})
    EXPECT_TRUE(gopla::install::pipeline_by_name(name).empty()) << name;
  // A path that names a file is used as it is.
  const fs::path own = fs::temp_directory_path() / "gopla-install-paths-own.yaml";
  std::ofstream(own) << "gopla: 1\n";
  EXPECT_EQ(gopla::install::find_pipeline(own.string()), own);
  fs::remove(own);
  try {
    (void)gopla::install::find_pipeline("no-such-pipeline");
    FAIL() << "no InputError";
  } catch (const gopla::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(
        m.find("no-such-pipeline: no such pipeline file, nor a pipeline of that name in " + folder.string()),
        std::string::npos)
        << m;
    EXPECT_NE(m.find("gopla-offline"), std::string::npos) << m;  // the names there are
  }
}

TEST(InstallPaths, TheVariableReplacesTheDataFolder) {
  const fs::path elsewhere = fs::temp_directory_path() / "gopla-install-paths-data";
  fs::create_directories(elsewhere / "pipelines");
  std::ofstream(elsewhere / "pipelines/mine.yaml") << "gopla: 1\n";
  {
    const ScopedEnv env("GOPLA_DATA_DIR", elsewhere.string());
    EXPECT_EQ(gopla::install::data_directory(), elsewhere);
    EXPECT_EQ(gopla::install::pipeline_by_name("mine"), elsewhere / "pipelines/mine.yaml");
    EXPECT_TRUE(gopla::install::pipeline_by_name("gopla-offline").empty());
  }
  fs::remove_all(elsewhere);
}

}  // namespace
}  // namespace gopla_test
