// A pipeline's own `sources:`: graphs whose input is not the placement
// request (the data-generation pipelines hand each run a job).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "gopla/kernel/pipeline.hpp"
#include "gopla/types/detections.hpp"
#include "gopla/types/request.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

constexpr const char* kDeclared =
    "gopla: 1\n"
    "name: declared\n"
    "sources: { frame_request: gopla.Request }\n"
    "stages:\n"
    "  - { id: detect, kind: detector, plugin: boxes }\n";

gopla::Payload request() {
  gopla::Request r;
  r.instruction = "put it left of the box";
  return gopla::Payload::make(r);
}

TEST(Sources, DeclaredSourcesReplaceTheRequest) {
  const gopla::Registry registry = fixture_registry();
  gopla::Pipeline p = gopla::Pipeline::load_string(registry, kDeclared, "p.yaml");
  const gopla::RunResult result = p.run({{"frame_request", request()}});
  ASSERT_NE(result.find("detect.detections"), nullptr);
  EXPECT_FALSE(result.find("detect.detections")->get<gopla::Detections>().items.empty());
}

TEST(Sources, AStageNeedingAnUndeclaredTypeHasNoProducer) {
  const gopla::Registry registry = fixture_registry();
  const gopla::Diagnostics d = gopla::Pipeline::validate_string(
      registry,
      "gopla: 1\nsources: { job: some.Job }\nstages:\n  - { id: detect, kind: detector, plugin: boxes }\n",
      "p.yaml");
  EXPECT_NE(
      d.str().find("p.yaml:4:5: error: stage 'detect': input 'request' (gopla.Request) has no producer"),
      std::string::npos)
      << d.str();
}

TEST(Sources, MalformedSourcesAreReportedWithTheirLine) {
  const gopla::Registry registry = fixture_registry();
  const gopla::Diagnostics d = gopla::Pipeline::validate_string(
      registry, "gopla: 1\nsources: [job]\nstages:\n  - { id: detect, kind: detector, plugin: boxes }\n",
      "p.yaml");
  EXPECT_NE(d.str().find("p.yaml:2:10: error: 'sources' must be a map of NAME: PAYLOAD_TYPE"),
            std::string::npos)
      << d.str();
}

TEST(Sources, ExtendsInheritsTheBaseSources) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gopla-test-sources";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "base.yaml") << kDeclared;
  std::ofstream(dir / "child.yaml") << "gopla: 1\nextends: base.yaml\nname: child\nstages:\n"
                                       "  - { id: detect, params: { count: 2 } }\n";
  const gopla::Registry registry = fixture_registry();
  gopla::Pipeline p = gopla::Pipeline::load_file(registry, dir / "child.yaml");
  EXPECT_EQ(
      p.run({{"frame_request", request()}}).find("detect.detections")->get<gopla::Detections>().items.size(),
      2u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gopla_test
