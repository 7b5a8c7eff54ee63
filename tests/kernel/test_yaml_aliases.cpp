// YAML aliases in pipeline files and --set values: a value that refers to
// itself (`&a [*a]`) or expands without bound ("billion laughs") is an error
// at its place, not a stack overflow or gigabytes of copies (issue 21, B1/B2).
#include <string>

#include <gtest/gtest.h>

#include "gopla/kernel/pipeline.hpp"
#include "gopla_test/fixture_plugins.hpp"
#include "support/pipelines.hpp"
#include "support/support.hpp"

namespace gopla_test {
namespace {

using gopla::Diagnostics;
using gopla::LoadOptions;
using gopla::Override;
using gopla::Pipeline;

class YamlAliases : public testing::Test {
 protected:
  Diagnostics validate(const std::string& text, const std::string& override_text = {}) {
    LoadOptions options;
    if (!override_text.empty()) options.overrides.push_back(Override{override_text, 1});
    return Pipeline::validate_string(registry_, text, "p.yaml", options);
  }

  gopla::Registry registry_ = fixture_registry();
};

bool mentions(const Diagnostics& d, const std::string& text) {
  for (const auto& m : d.items())
    if (m.message.find(text) != std::string::npos) return true;
  return false;
}

// The base pipeline with the detector's params replaced by `params`.
std::string with_detector_params(const std::string& params) {
  std::string text = kBasePipeline;
  const std::string old = "params: { count: 3 }";
  return text.replace(text.find(old), old.size(), "params: " + params);
}

// Ten levels of ten aliases: 10^10 scalars once expanded.
std::string alias_bomb() {
  std::string out = "{ count: 3, junk: { l0: &l0 [x, x, x, x, x, x, x, x, x, x]";
  for (int level = 1; level < 10; ++level) {
    const std::string prev = "*l" + std::to_string(level - 1);
    out += ", l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) out += (k ? ", " : "") + prev;
    out += "]";
  }
  return out + " } }";
}

TEST_F(YamlAliases, SelfReferenceInAParameterIsAnError) {
  const Diagnostics d = validate(with_detector_params("{ count: 3, junk: &a [*a] }"));
  EXPECT_TRUE(d.has_errors());
  EXPECT_TRUE(mentions(d, "nested deeper than 64 levels")) << d.str();
}

TEST_F(YamlAliases, SelfReferenceInACostWeightIsAnError) {
  std::string text = kBasePipeline;
  const std::string old = "{ plugin: distance, weight: 2 }";
  text.replace(text.find(old), old.size(), "{ plugin: distance, weight: &w [*w] }");
  const Diagnostics d = validate(text);
  EXPECT_TRUE(d.has_errors());
  EXPECT_TRUE(mentions(d, "nested deeper than 64 levels")) << d.str();
}

TEST_F(YamlAliases, SelfReferenceInAnOverrideIsAnError) {
  const Diagnostics d = validate(kBasePipeline, "plan.hypotheses=&a [*a]");
  EXPECT_TRUE(d.has_errors());
  EXPECT_TRUE(mentions(d, "nested deeper than 64 levels")) << d.str();
}

TEST_F(YamlAliases, AnAliasBombIsRefusedBeforeItExpands) {
  const Diagnostics d = validate(with_detector_params(alias_bomb()));
  EXPECT_TRUE(d.has_errors());
  EXPECT_TRUE(mentions(d, "more than 100000 elements")) << d.str();
}

TEST_F(YamlAliases, OrdinaryAliasesStillWork) {
  // An anchor used twice is a plain copy: no error.
  const Diagnostics d = validate(with_detector_params("{ count: &n 3 }"));
  EXPECT_FALSE(d.has_errors()) << d.str();
}

}  // namespace
}  // namespace gopla_test
