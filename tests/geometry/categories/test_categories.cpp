// The category table and WordNet functional similarity.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "yaml_to_json.hpp"

#include "gopla/geometry/categories.hpp"
#include "gopla/kernel/error.hpp"

namespace fs = std::filesystem;
using gopla::geometry::CategoryTable;
using gopla::geometry::functional_similarity;

namespace {

const fs::path kTable = fs::path(GOPLA_SOURCE_DIR) / "data/categories.yaml";

const CategoryTable& table() {
  static const CategoryTable t = CategoryTable::load(kTable);
  return t;
}

double sim(const std::string& a, const std::string& b) {
  return functional_similarity(table(), a, b);
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("gopla-categories-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(Categories, TableLoadsAndMatchesItsSchema) {
  EXPECT_GE(table().size(), 40U);
  std::ifstream in(fs::path(GOPLA_SOURCE_DIR) / "schemas/categories.schema.json");
  std::stringstream text;
  text << in.rdbuf();
  const auto schema_json = nlohmann::json::parse(text.str());
  valijson::Schema schema;
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter schema_adapter(schema_json);
  parser.populateSchema(schema_adapter, schema);
  const auto doc = gopla_testing::yaml_to_json(YAML::LoadFile(kTable.string()));
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(doc);
  std::string why;
  if (!validator.validate(schema, target, &results)) {
    valijson::ValidationResults::Error e;
    while (results.popError(e)) why += e.description + "\n";
  }
  EXPECT_TRUE(why.empty()) << why;
}

TEST(Categories, PrintedShares) {
  // Packaging is printed, tableware mostly plain, and left out means plain.
  EXPECT_EQ(table().find("cereal box")->printed, 1.0);
  EXPECT_GT(table().find("can")->printed, 0.5);
  EXPECT_EQ(table().find("fork")->printed, 0.0);
  const fs::path p =
      write("printed.yaml",
            "gopla_categories: 1\ncategories:\n  mug: { wordnet: mug.n.04, size_min: [0.1, 0.1, "
            "0.1], size_max: [0.1, 1, 1], printed: 0.25 }\n");
  EXPECT_EQ(CategoryTable::load(p).find("mug")->printed, 0.25);
  fs::remove(p);
}

TEST(Categories, EveryWordNetSenseExists) {
  for (const auto& name : table().names()) {
    const auto* c = table().find(name);
    EXPECT_NO_THROW((void)gopla::geometry::wordnet_similarity(c->wordnet, "artifact.n.01"))
        << name << " " << c->wordnet;
  }
}

TEST(Categories, AliasesResolve) {
  ASSERT_NE(table().resolve("Coffee Mug"), nullptr);
  EXPECT_EQ(table().resolve("coffee mug")->name, "mug");
  EXPECT_EQ(table().resolve("smartphone")->name, "phone");
  EXPECT_EQ(table().resolve("unicorn"), nullptr);
}

// The senses matter: mug.n.01 is a mugful and mouse.n.01 the rodent (DESIGN §8).
TEST(Categories, NamedSensesAreTheObjects) {
  EXPECT_GT(gopla::geometry::wordnet_similarity("mouse.n.04", "keyboard.n.01"),
            gopla::geometry::wordnet_similarity("mouse.n.01", "keyboard.n.01"));
}

// A table of pairs: functionally close categories score above unrelated ones.
TEST(Categories, SimilarityRanksFunctionalNeighboursFirst) {
  EXPECT_DOUBLE_EQ(sim("mug", "mug"), 1.0);
  EXPECT_NEAR(sim("mug", "cup"), sim("cup", "mug"), 1e-12);
  const std::vector<std::tuple<std::string, std::string, std::string>> closer{
      // (a, b, c): sim(a, b) > sim(a, c)
      {"mug", "cup", "keyboard"},     {"mug", "teacup", "book"},    {"mug", "bottle", "laptop"},
      {"fork", "spoon", "phone"},     {"fork", "knife", "bowl"},    {"pen", "pencil", "plate"},
      {"bowl", "plate", "pen"},       {"laptop", "monitor", "mug"}, {"keyboard", "mouse", "spoon"},
      {"book", "notebook", "bottle"}, {"orange", "pear", "box"},    {"can", "bottle", "book"}};
  for (const auto& [a, b, c] : closer) {
    EXPECT_GT(sim(a, b), sim(a, c)) << a << "~" << b << " = " << sim(a, b) << " vs " << a << "~" << c << " = "
                                    << sim(a, c);
  }
  EXPECT_GT(sim("mug", "cup"), 0.7);
  EXPECT_LT(sim("mug", "keyboard"), sim("mug", "cup") - 0.1);
}

TEST(Categories, SimilarCategoriesAboveAThreshold) {
  const auto near = gopla::geometry::similar_categories(table(), "mug", 0.75);
  ASSERT_FALSE(near.empty());
  for (std::size_t i = 1; i < near.size(); ++i) EXPECT_GE(near[i - 1].second, near[i].second);
  bool has_cup = false;
  for (const auto& [name, s] : near) {
    EXPECT_NE(name, "keyboard");
    has_cup = has_cup || name == "cup";
  }
  EXPECT_TRUE(has_cup);
}

TEST(Categories, BadTablesAreRejectedWithTheirLine) {
  auto expect_error = [](const std::string& text, const std::string& fragment) {
    const fs::path p = write("bad.yaml", text);
    try {
      (void)CategoryTable::load(p);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const gopla::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
    fs::remove(p);
  };
  expect_error("categories: {}\n", "expected 'gopla_categories: 1'");
  expect_error("gopla_categories: 1\ncategories:\n  mug: { size_min: [1, 1, 1], size_max: [1, 1, 1] }\n",
               ":3:8: error: category 'mug' needs 'wordnet");
  expect_error(
      "gopla_categories: 1\ncategories:\n  mug: { wordnet: mug.n.04, size_min: [0.1, 0.1], size_max: [1, 1, "
      "1] }\n",
      ":3:39: error: size_min must be a list of three sizes");
  expect_error(
      "gopla_categories: 1\ncategories:\n  mug: { wordnet: mug.n.04, size_min: [0.2, 0.1, 0.1], size_max: "
      "[0.1, 1, 1], "
      "colour: red }\n",
      "unknown field 'colour'");
  expect_error(
      "gopla_categories: 1\ncategories:\n  mug: { wordnet: mug.n.04, size_min: [0.2, 0.1, 0.1], size_max: "
      "[0.1, 1, 1] }\n",
      "size_min of 'mug' exceeds its size_max");
  expect_error(
      "gopla_categories: 1\ncategories:\n  mug: { wordnet: mug.n.04, size_min: [0.1, 0.1, 0.1], size_max: "
      "[0.1, 1, 1], printed: 1.5 }\n",
      "printed of 'mug' must be a share from 0 to 1");
  EXPECT_THROW((void)CategoryTable::load("/nonexistent/categories.yaml"), gopla::InputError);
  EXPECT_THROW((void)gopla::geometry::wordnet_similarity("mug.n.99", "cup.n.01"), gopla::InputError);
  EXPECT_THROW((void)gopla::geometry::wordnet_similarity("mug", "cup.n.01"), gopla::InputError);
}
