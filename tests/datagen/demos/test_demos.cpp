// The human demonstration scenes of the data generator (data/demos/,
// docs/datagen.md): each file matches schemas/demo.schema.json, reads as a
// layout, uses procedural categories at real sizes, keeps every footprint on
// the support and 1 cm clear of the others (except `on` stacks), and renders
// with every object visible; data/demos/index.yaml lists each file once with
// its split. The broken fixtures of bad/ are each rejected with a message
// naming the file and the line.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>
#include <vector>

#include <Eigen/Geometry>

#include "yaml_to_json.hpp"

#include "gopla/geometry/categories.hpp"
#include "gopla/geometry/layout.hpp"
#include "gopla/geometry/procedural.hpp"
#include "gopla/kernel/error.hpp"

namespace fs = std::filesystem;
namespace geo = gopla::geometry;

namespace {

const fs::path kSource = GOPLA_SOURCE_DIR;
const fs::path kDemos = kSource / "data/demos";
const fs::path kBad = GOPLA_DEMO_BAD_DIR;

constexpr double kClearance = 0.01;        // between two footprints (m)
constexpr long kMinObjectPixels = 50;      // of each object in the rendered frame
constexpr double kMinSupportShare = 0.10;  // of the frame covered by the table

const geo::CategoryTable& table() {
  static const geo::CategoryTable t = geo::CategoryTable::load(kSource / "data/categories.yaml");
  return t;
}

const nlohmann::json& schema_json() {
  static const nlohmann::json j = [] {
    std::ifstream in(kSource / "schemas/demo.schema.json");
    std::stringstream text;
    text << in.rdbuf();
    return nlohmann::json::parse(text.str());
  }();
  return j;
}

const valijson::Schema& schema() {
  static const std::unique_ptr<valijson::Schema> s = [] {
    auto out = std::make_unique<valijson::Schema>();
    valijson::SchemaParser parser;
    valijson::adapters::NlohmannJsonAdapter adapter(schema_json());
    parser.populateSchema(adapter, *out);
    return out;
  }();
  return *s;
}

// "file:line:col: error: " for a node of the file (just "file: error: " where it has no mark).
std::string at(const fs::path& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0) return file.string() + ": error: ";
  return file.string() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": error: ";
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string fmt(const Eigen::Vector3d& v) {
  return "[" + fmt(v.x()) + ", " + fmt(v.y()) + ", " + fmt(v.z()) + "]";
}

// Where a valijson context (<root>, [objects], [3], [position]) points in the
// document, as deep as it goes (a map entry at its key), and that context as
// text (objects[3].position).
std::pair<YAML::Mark, std::string> locate(const YAML::Node& root, const std::vector<std::string>& context) {
  YAML::Node node;
  node.reset(root);
  YAML::Mark mark = root.Mark();
  std::string path;
  for (std::size_t i = 1; i < context.size(); ++i) {
    std::string key = context[i];
    if (key.size() >= 2 && key.front() == '[' && key.back() == ']') key = key.substr(1, key.size() - 2);
    const YAML::Node here = node;
    bool found = false;
    if (here.IsSequence()) {
      path += "[" + key + "]";
      try {
        const std::size_t index = std::stoul(key);
        if (index < here.size()) {
          node.reset(here[index]);
          mark = node.Mark();
          found = true;
        }
      } catch (const std::exception&) {
      }
    } else {
      path += (path.empty() ? "" : ".") + key;
      if (here.IsMap()) {
        for (const auto& kv : here) {
          if (kv.first.Scalar() == key) {
            node.reset(kv.second);
            mark = kv.first.Mark();
            found = true;
            break;
          }
        }
      }
    }
    if (!found) break;
  }
  return {mark, path.empty() ? std::string("(document)") : path};
}

std::string at(const fs::path& file, const YAML::Mark& m) {
  if (m.line < 0) return file.string() + ": error: ";
  return file.string() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": error: ";
}

struct Footprint {
  std::array<Eigen::Vector2d, 4> corners;          // table frame, counter-clockwise
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // of the (scaled) mesh
};

// The object's mesh, scaled as render_layout scales it, its xy bounds posed on the table.
Footprint footprint(const geo::LayoutObject& o) {
  const gopla::Mesh mesh = geo::make_procedural_mesh(o.category, o.seed);
  const Eigen::AlignedBox3f b = mesh.bounds();
  Eigen::Vector3d lo = b.min().cast<double>();
  Eigen::Vector3d hi = b.max().cast<double>();
  if (o.size) {
    const Eigen::Vector3d scale = o.size->cwiseQuotient((hi - lo).cwiseMax(1e-6));
    lo = lo.cwiseProduct(scale);
    hi = hi.cwiseProduct(scale);
  }
  Footprint f;
  f.size = hi - lo;
  const Eigen::Rotation2Dd R(o.yaw);
  const std::array<Eigen::Vector2d, 4> local{Eigen::Vector2d(lo.x(), lo.y()), Eigen::Vector2d(hi.x(), lo.y()),
                                             Eigen::Vector2d(hi.x(), hi.y()),
                                             Eigen::Vector2d(lo.x(), hi.y())};
  for (int i = 0; i < 4; ++i) f.corners[i] = R * local[i] + o.position;
  return f;
}

// The largest gap between two convex footprints along the edge normals of
// either (negative: they overlap by that much).
double gap(const Footprint& a, const Footprint& b) {
  double best = -1e9;
  for (const Footprint* f : {&a, &b}) {
    for (int e = 0; e < 2; ++e) {
      const Eigen::Vector2d edge = (f->corners[e + 1] - f->corners[e]).normalized();
      const Eigen::Vector2d n(-edge.y(), edge.x());
      double a_lo = 1e9, a_hi = -1e9, b_lo = 1e9, b_hi = -1e9;
      for (const auto& c : a.corners) a_lo = std::min(a_lo, n.dot(c)), a_hi = std::max(a_hi, n.dot(c));
      for (const auto& c : b.corners) b_lo = std::min(b_lo, n.dot(c)), b_hi = std::max(b_hi, n.dot(c));
      best = std::max(best, std::max(b_lo - a_hi, a_lo - b_hi));
    }
  }
  return best;
}

bool inside(const Footprint& f, const Eigen::Vector2d& p) {
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d e = f.corners[(i + 1) % 4] - f.corners[i];
    const Eigen::Vector2d d = p - f.corners[i];
    if (e.x() * d.y() - e.y() * d.x() < -1e-9) return false;
  }
  return true;
}

std::string name_of(const geo::LayoutObject& o) {
  return "object " + std::to_string(o.id) + " (" + o.category + ")";
}

struct Checked {
  std::vector<std::string> problems;  // each "file:line:col: error: ..."
  std::optional<geo::Layout> layout;  // where it read and its geometry is sound
  std::vector<YAML::Node> object_nodes;
};

// Everything but the rendering.
Checked check_demo(const fs::path& file) {
  Checked out;
  auto& problems = out.problems;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& e) {
    problems.push_back(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                       std::to_string(e.mark.column + 1) + ": error: invalid YAML: " + e.msg);
    return out;
  } catch (const YAML::Exception& e) {
    problems.push_back(file.string() + ": error: cannot read: " + e.what());
    return out;
  }

  // The schema: report the innermost failures only (valijson also reports each enclosing one).
  {
    const nlohmann::json doc = gopla_testing::yaml_to_json(root);
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(doc);
    if (!validator.validate(schema(), target, &results)) {
      std::vector<valijson::ValidationResults::Error> errors;
      valijson::ValidationResults::Error e;
      while (results.popError(e)) errors.push_back(e);
      for (const auto& err : errors) {
        const bool enclosing = std::any_of(errors.begin(), errors.end(), [&](const auto& other) {
          return other.context.size() > err.context.size() &&
                 std::equal(err.context.begin(), err.context.end(), other.context.begin());
        });
        if (enclosing) continue;
        const auto [mark, path] = locate(root, err.context);
        problems.push_back(at(file, mark) + "schema (schemas/demo.schema.json): " + path + ": " +
                           err.description);
      }
    }
  }

  geo::Layout layout;
  try {
    layout = geo::read_layout(file);
  } catch (const gopla::Error& e) {
    problems.push_back(e.what());
    return out;
  }
  const YAML::Node objects = root["objects"];
  for (std::size_t i = 0; i < layout.objects.size(); ++i) out.object_nodes.push_back(objects[i]);
  const auto& nodes = out.object_nodes;

  // Categories: the procedural library's and the table's.
  bool categories_ok = true;
  for (std::size_t i = 0; i < layout.objects.size(); ++i) {
    const auto& o = layout.objects[i];
    if (!geo::is_procedural_category(o.category) || table().find(o.category) == nullptr) {
      std::string known;
      for (const auto& c : geo::procedural_categories()) known += (known.empty() ? "" : ", ") + c;
      problems.push_back(at(file, nodes[i]["class"]) + "object " + std::to_string(o.id) +
                         ": unknown category '" + o.category + "' (the procedural library has: " + known +
                         ")");
      categories_ok = false;
    }
  }
  if (!categories_ok) return out;

  std::map<int, std::size_t> index_of;
  for (std::size_t i = 0; i < layout.objects.size(); ++i) index_of[layout.objects[i].id] = i;
  std::vector<Footprint> feet;
  for (const auto& o : layout.objects) feet.push_back(footprint(o));

  const Eigen::Vector2d half = layout.support_size / 2;
  for (std::size_t i = 0; i < layout.objects.size(); ++i) {
    const auto& o = layout.objects[i];
    const Footprint& f = feet[i];
    // Sizes: the category's real range where given, the mesh's own range where not.
    if (o.size) {
      const geo::Category* c = table().find(o.category);
      const Eigen::Vector3d lo = c->size_min.cast<double>(), hi = c->size_max.cast<double>();
      if ((o.size->array() < lo.array() - 1e-6).any() || (o.size->array() > hi.array() + 1e-6).any()) {
        problems.push_back(at(file, nodes[i]["size"]) + name_of(o) + ": size " + fmt(*o.size) +
                           " is outside the category's range " + fmt(lo) + " .. " + fmt(hi) +
                           " (data/categories.yaml)");
      }
    } else if (!geo::procedural_size_range(o.category).contains(f.size.cast<float>(), 1e-4f)) {
      problems.push_back(at(file, nodes[i]) + name_of(o) + ": its mesh's size " + fmt(f.size) +
                         " is outside the procedural range of the category");
    }
    // On the support, all of it.
    double over = -1e9;
    for (const auto& c : f.corners)
      over = std::max({over, std::abs(c.x()) - half.x(), std::abs(c.y()) - half.y()});
    if (over > 1e-9) {
      problems.push_back(at(file, nodes[i]["position"]) + name_of(o) + " hangs " + fmt(over) +
                         " m over the edge of the support (" + fmt(layout.support_size.x()) + " x " +
                         fmt(layout.support_size.y()) + " m, centred at the origin)");
    }
    // Stacks: one level, on a category that holds others, the centre over it.
    if (o.on != 0) {
      const std::size_t j = index_of.at(o.on);
      const auto& base = layout.objects[j];
      if (base.on != 0) {
        problems.push_back(at(file, nodes[i]["on"]) + name_of(o) + " rests on object " +
                           std::to_string(base.id) + ", which rests on another: stacks are one level deep");
      }
      if (!table().find(base.category)->supports) {
        problems.push_back(
            at(file, nodes[i]["on"]) + name_of(o) + " rests on " + name_of(base) +
            ", a category that holds nothing on top (supports: false in data/categories.yaml)");
      }
      if (!inside(feet[j], o.position)) {
        problems.push_back(at(file, nodes[i]["position"]) + name_of(o) + " rests on " + name_of(base) +
                           " but its centre is not over it");
      }
    }
  }
  // No two footprints closer than the clearance, except an object and what it rests on.
  for (std::size_t i = 0; i < layout.objects.size(); ++i) {
    for (std::size_t j = i + 1; j < layout.objects.size(); ++j) {
      const auto& a = layout.objects[i];
      const auto& b = layout.objects[j];
      if (a.on == b.id || b.on == a.id) continue;
      const double g = gap(feet[i], feet[j]);
      if (g < kClearance - 1e-9) {
        const int line_b = nodes[j].Mark().line + 1;
        problems.push_back(at(file, nodes[i]) + name_of(a) + " and " + name_of(b) + " (line " +
                           std::to_string(line_b) + ") " +
                           (g < 0 ? "overlap by " + fmt(-g) + " m" : "are only " + fmt(g) + " m apart") +
                           " (footprints from their sizes and yaw; leave at least " + fmt(kClearance) +
                           " m, or rest one `on` the other)");
      }
    }
  }
  if (problems.empty()) out.layout = std::move(layout);
  return out;
}

// The rendered view: every object visible, the table a fair share of the frame.
std::vector<std::string> check_render(const fs::path& file, const geo::Layout& layout,
                                      const std::vector<YAML::Node>& nodes) {
  std::vector<std::string> problems;
  geo::RenderedLayout r;
  try {
    r = geo::render_layout(layout);
  } catch (const gopla::Error& e) {
    problems.push_back(e.what());
    return problems;
  }
  const auto& image = r.scene.frame.instances;
  if (image.empty()) {
    problems.push_back(file.string() + ": error: the renderer gave no instance image");
    return problems;
  }
  std::map<int, long> pixels;
  for (const std::uint16_t v : image.data) ++pixels[v];
  const double frame = static_cast<double>(image.width) * image.height;
  const std::string camera_hint = " (add or adjust a `camera:` block: eye, target, fx)";
  if (pixels[layout.support_id] < kMinSupportShare * frame) {
    problems.push_back(file.string() + ": error: the support covers only " +
                       fmt(100.0 * pixels[layout.support_id] / frame) + "% of the rendered frame (at least " +
                       fmt(100 * kMinSupportShare) + "%)" + camera_hint);
  }
  for (std::size_t i = 0; i < layout.objects.size(); ++i) {
    const auto& o = layout.objects[i];
    if (pixels[o.id] < kMinObjectPixels) {
      problems.push_back(at(file, nodes[i]) + name_of(o) + " covers " + std::to_string(pixels[o.id]) +
                         " pixels of the " + std::to_string(image.width) + " x " +
                         std::to_string(image.height) + " rendered frame (at least " +
                         std::to_string(kMinObjectPixels) + "): hidden or out of view" + camera_hint);
    }
  }
  return problems;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::vector<std::string> demo_files() {
  std::vector<std::string> files;
  if (!fs::is_directory(kDemos)) return files;
  for (const auto& e : fs::directory_iterator(kDemos)) {
    const fs::path p = e.path();
    if (e.is_regular_file() && p.extension() == ".yaml" && p.filename() != "index.yaml")
      files.push_back(p.filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string s = fs::path(info.param).stem().string();
  for (char& c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0) c = '_';
  }
  return s;
}

// 1-based line of the first line of `file` holding `text` (0 if none).
int line_of(const fs::path& file, const std::string& text) {
  std::ifstream in(file);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(text) != std::string::npos) return n;
  }
  return 0;
}

}  // namespace

// ---------------------------------------------------------------- every demo

class DemoFile : public testing::TestWithParam<std::string> {};

TEST_P(DemoFile, MatchesSchemaAndIsGeometricallySound) {
  const Checked c = check_demo(kDemos / GetParam());
  EXPECT_TRUE(c.problems.empty()) << joined(c.problems);
  EXPECT_TRUE(c.layout.has_value());
}

TEST_P(DemoFile, RendersWithEveryObjectInView) {
  const fs::path file = kDemos / GetParam();
  const Checked c = check_demo(file);
  if (!c.layout)
    GTEST_SKIP() << "not sound (see MatchesSchemaAndIsGeometricallySound):\n" << joined(c.problems);
  const auto problems = check_render(file, *c.layout, c.object_nodes);
  EXPECT_TRUE(problems.empty()) << joined(problems);
}

INSTANTIATE_TEST_SUITE_P(Demos, DemoFile, testing::ValuesIn(demo_files()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(DemoFile);

// ---------------------------------------------------------------- the set

TEST(DemoSet, SchemaListsExactlyTheProceduralCategories) {
  std::vector<std::string> in_schema =
      schema_json()["definitions"]["object"]["properties"]["class"]["enum"].get<std::vector<std::string>>();
  std::sort(in_schema.begin(), in_schema.end());
  EXPECT_EQ(in_schema, geo::procedural_categories());
  for (const auto& c : geo::procedural_categories()) EXPECT_NE(table().find(c), nullptr) << c;
}

TEST(DemoSet, IndexListsEveryDemoOnceWithItsSplit) {
  const fs::path file = kDemos / "index.yaml";
  ASSERT_TRUE(fs::exists(file)) << file;
  const YAML::Node root = YAML::LoadFile(file.string());
  ASSERT_TRUE(root.IsMap()) << file;
  ASSERT_TRUE(root["gopla_demos"] && root["gopla_demos"].as<int>() == 1) << file << ": needs gopla_demos: 1";
  const YAML::Node demos = root["demos"];
  ASSERT_TRUE(demos && demos.IsSequence()) << file << ": needs a list 'demos'";
  std::map<std::string, int> listed;
  std::map<std::string, std::set<std::string>> scenes_by_split;
  std::map<std::string, int> per_split;
  for (const YAML::Node& d : demos) {
    const std::string where = at(file, d);
    ASSERT_TRUE(d.IsMap()) << where << "each entry is a map (file, split, scene, description)";
    for (const auto& kv : d) {
      const std::string key = kv.first.Scalar();
      EXPECT_TRUE(key == "file" || key == "split" || key == "scene" || key == "description")
          << at(file, kv.first) << "unknown field '" << key << "'";
    }
    for (const char* key : {"file", "split", "scene", "description"}) {
      ASSERT_TRUE(d[key] && d[key].IsScalar() && !d[key].Scalar().empty())
          << where << "needs a non-empty '" << key << "'";
    }
    const std::string name = d["file"].Scalar();
    const std::string split = d["split"].Scalar();
    ++listed[name];
    EXPECT_TRUE(split == "train" || split == "test") << at(file, d["split"]) << "split must be train or test";
    EXPECT_TRUE(fs::is_regular_file(kDemos / name)) << at(file, d["file"]) << name << " is not in data/demos";
    ++per_split[split];
    EXPECT_TRUE(scenes_by_split[split].insert(d["scene"].Scalar()).second || split == "train")
        << at(file, d["scene"]) << "two test demos of the same scene type '" << d["scene"].Scalar() << "'";
  }
  for (const auto& [name, n] : listed)
    EXPECT_EQ(n, 1) << file << ": " << name << " is listed " << n << " times";
  for (const auto& name : demo_files())
    EXPECT_EQ(listed.count(name), 1U) << file << ": " << name << " is not listed";
  EXPECT_GE(listed.size(), 16U);
  EXPECT_GE(per_split["train"], 10);
  EXPECT_GE(per_split["test"], 3);
  EXPECT_LE(per_split["test"], per_split["train"] / 2);
}

// ---------------------------------------------------------------- broken fixtures

namespace {

// The problems of a broken fixture, which must be some, each naming the file.
std::vector<std::string> problems_of(const std::string& name) {
  const fs::path file = kBad / name;
  EXPECT_TRUE(fs::exists(file)) << file;
  Checked c = check_demo(file);
  if (c.problems.empty() && c.layout) c.problems = check_render(file, *c.layout, c.object_nodes);
  for (const auto& p : c.problems)
    EXPECT_EQ(p.rfind(file.string(), 0), 0U) << "does not name the file: " << p;
  return c.problems;
}

// Whether one problem names `file:line:` and holds every one of `words`.
bool reported(const std::vector<std::string>& problems, const std::string& name, int line,
              const std::vector<std::string>& words) {
  const std::string where = (kBad / name).string() + ":" + std::to_string(line) + ":";
  return std::any_of(problems.begin(), problems.end(), [&](const std::string& p) {
    return p.rfind(where, 0) == 0 && std::all_of(words.begin(), words.end(), [&](const auto& w) {
             return p.find(w) != std::string::npos;
           });
  });
}

void expect_reported(const std::string& name, const std::string& marker,
                     const std::vector<std::string>& words) {
  const auto problems = problems_of(name);
  const int line = line_of(kBad / name, marker);
  ASSERT_GT(line, 0) << "marker '" << marker << "' not in " << name;
  EXPECT_TRUE(reported(problems, name, line, words))
      << "expected " << name << ":" << line << ": with the words given; got:\n"
      << joined(problems);
  std::cout << joined(problems);
}

}  // namespace

TEST(BadDemo, UnknownCategory) {
  expect_reported("unknown-category.yaml", "spaceship", {"unknown category 'spaceship'"});
}

TEST(BadDemo, ObjectOffTheSupport) {
  expect_reported("off-support.yaml", "class: bottle", {"bottle", "over the edge"});
}

TEST(BadDemo, Overlap) {
  expect_reported("overlap.yaml", "class: mug", {"mug", "overlap by"});
}

TEST(BadDemo, TooClose) {
  expect_reported("too-close.yaml", "class: plate", {"plate", "fork", "only", "apart"});
}

TEST(BadDemo, StringPosition) {
  expect_reported("string-position.yaml", "\"left\"", {"schema", "objects[2].position[0]"});
}

TEST(BadDemo, UnknownField) {
  expect_reported("unknown-field.yaml", "weight:", {"schema", "weight"});
}

TEST(BadDemo, SizeOutOfRange) {
  expect_reported("size-out-of-range.yaml", "class: mug", {"mug", "outside the category's range"});
}

TEST(BadDemo, TooFewObjects) {
  expect_reported("too-few-objects.yaml", "objects:", {"schema", "objects"});
}

TEST(BadDemo, RestsOnAnObjectThatHoldsNothing) {
  expect_reported("on-a-mug.yaml", "on: 3", {"rests on object 3 (mug)", "supports: false"});
}

TEST(BadDemo, HiddenBehindTheMonitor) {
  expect_reported("hidden.yaml", "class: pen", {"object 9 (pen)", "hidden or out of view"});
}
