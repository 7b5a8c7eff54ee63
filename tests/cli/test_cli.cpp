// The gopla command end to end: exit codes, messages, JSON, the checked-in
// pipelines and the schema generated from the plugin descriptors.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "run_shell.hpp"
#include "yaml_to_json.hpp"

namespace fs = std::filesystem;

namespace {

using Outcome = gopla_testing::ShellOutcome;

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `gopla ARGS` from the source tree with no GOPLA_PLUGIN_PATH.
Outcome gopla(const std::string& args) {
  return gopla_testing::run_shell("cd '" GOPLA_SOURCE_DIR "' && env -u GOPLA_PLUGIN_PATH '" GOPLA_BIN "' " +
                                  args);
}

std::vector<fs::path> pipeline_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(GOPLA_SOURCE_DIR) / "pipelines")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("gopla-cli-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

}  // namespace

TEST(Cli, VersionAndHelp) {
  auto v = gopla("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("gopla 0."), std::string::npos) << v.out;
  auto h = gopla("run --help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("--request"), std::string::npos);
}

// Issue 21: every command says what its exit status means.
TEST(Cli, EveryHelpListsTheExitCodes) {
  // The footer is set on the tree of commands at once: the top, a few, and nested ones.
  for (const char* command : {"", "place", "bench", "mesh export", "scene render", "dataset show"}) {
    auto h = gopla(std::string(command) + " --help");
    EXPECT_EQ(h.status, 0) << command;
    EXPECT_NE(h.out.find("Exit status: 0 done; 2 bad input"), std::string::npos) << command << ": " << h.out;
    EXPECT_NE(h.out.find("1 anything else: a gopla bug"), std::string::npos) << command;
  }
}

TEST(Cli, UnknownSubcommandIsBadInput) {
  auto o = gopla("frobnicate");
  EXPECT_EQ(o.status, 2) << o.err;
}

TEST(Cli, PluginsJsonListsEveryField) {
  auto o = gopla("plugins --json");
  ASSERT_EQ(o.status, 0) << o.err;
  const auto list = nlohmann::json::parse(o.out);
  ASSERT_TRUE(list.is_array());
  ASSERT_FALSE(list.empty());
  bool has_grid_search = false;
  for (const auto& p : list) {
    for (const char* field : {"name", "kind", "version", "library", "params"}) {
      EXPECT_TRUE(p.contains(field)) << field << " missing in " << p.dump();
    }
    if (p["name"] == "grid_search") {
      has_grid_search = true;
      EXPECT_EQ(p["kind"], "planner");
      EXPECT_TRUE(p["accepts_costs"].get<bool>());
      EXPECT_FALSE(p["params"].empty());
    }
  }
  EXPECT_TRUE(has_grid_search);
  auto costs = gopla("plugins --json --kind cost");
  ASSERT_EQ(costs.status, 0);
  for (const auto& p : nlohmann::json::parse(costs.out)) EXPECT_EQ(p["kind"], "cost");
}

TEST(Cli, CheckedInSchemaIsCurrent) {
  if (!GOPLA_WITH_LEARNED)
    GTEST_SKIP() << "built without libtorch: the checked-in schema also lists the learned plugins";
  auto o = gopla("schema");
  ASSERT_EQ(o.status, 0) << o.err;
  const auto generated = nlohmann::json::parse(o.out);
  const auto checked_in =
      nlohmann::json::parse(read_file(fs::path(GOPLA_SOURCE_DIR) / "schemas/pipeline.schema.json"));
  EXPECT_EQ(generated, checked_in)
      << "schemas/pipeline.schema.json is stale: run `make schema` and commit it";
}

// One `gopla validate` of every file: a process per file spent most of this
// test's 26 s loading the plugins again.
TEST(Cli, EveryPipelineValidates) {
  const auto files = pipeline_files();
  ASSERT_FALSE(files.empty());
  std::string arguments;
  std::vector<fs::path> checked;
  for (const auto& f : files) {
    // The learned pipeline and its ablations need the plugins of a build with libtorch.
    const std::string name = f.filename().string();
    if (!GOPLA_WITH_LEARNED && (name == "gopla.yaml" || name.rfind("learned_", 0) == 0)) continue;
    arguments += " '" + f.string() + "'";
    checked.push_back(f);
  }
  auto o = gopla("validate" + arguments);
  EXPECT_EQ(o.status, 0) << o.out << o.err;
  for (const auto& f : checked)
    EXPECT_NE(o.out.find(f.string() + ": ok"), std::string::npos) << f << "\n" << o.out;
}

TEST(Cli, EveryPipelineMatchesTheJsonSchema) {
  const auto schema_json =
      nlohmann::json::parse(read_file(fs::path(GOPLA_SOURCE_DIR) / "schemas/pipeline.schema.json"));
  valijson::Schema schema;
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter schema_adapter(schema_json);
  parser.populateSchema(schema_adapter, schema);
  for (const auto& f : pipeline_files()) {
    const nlohmann::json doc = gopla_testing::yaml_to_json(YAML::LoadFile(f.string()));
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(doc);
    std::string why;
    if (!validator.validate(schema, target, &results)) {
      valijson::ValidationResults::Error e;
      while (results.popError(e)) why += e.description + "\n";
    }
    EXPECT_TRUE(why.empty()) << f << ":\n" << why;
  }
  // And the schema is not vacuous: an unknown parameter is rejected.
  const nlohmann::json bad = gopla_testing::yaml_to_json(YAML::Load(
      "gopla: 1\nstages:\n  - { id: d, kind: detector, plugin: tabletop_yaml, params: { nope: 1 } }\n"));
  valijson::Validator validator;
  valijson::adapters::NlohmannJsonAdapter target(bad);
  EXPECT_FALSE(validator.validate(schema, target, nullptr));
}

TEST(Cli, ValidateReportsEveryMistakeWithItsLine) {
  const auto file = temp_file("broken.yaml",
                              "gopla: 1\n"
                              "name: broken\n"
                              "stages:\n"
                              "  - id: detect\n"
                              "    kind: detector\n"
                              "    plugin: tabletop_yml\n"
                              "  - id: translate\n"
                              "    kind: translator\n"
                              "    plugin: keyword\n"
                              "    params: { any_anchor: maybe }\n"
                              "  - id: plan\n"
                              "    kind: planner\n"
                              "    plugin: grid_search\n"
                              "    params: { hypotheses: 0, colour: red }\n");
  auto o = gopla("validate '" + file.string() + "'");
  EXPECT_EQ(o.status, 2);
  const std::string f = file.string();
  EXPECT_NE(
      o.err.find(f + ":6:13: error: stage 'detect': unknown detector plugin 'tabletop_yml'; did you mean "
                     "'tabletop_yaml'?"),
      std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find(f + ":10:27: error: stage 'translate': parameter 'any_anchor' must be bool"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find(f + ":14:27: error: stage 'plan': parameter 'hypotheses' = 0 is out of range"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find(f + ":14:30: error: stage 'plan': plugin 'grid_search' has no parameter 'colour'"),
            std::string::npos)
      << o.err;
}

TEST(Cli, DemoPlacesTheMugRightOfTheKeyboardWithoutOverlap) {
  auto o = gopla("run pipelines/demo.yaml --request data/demo/request.yaml");
  ASSERT_EQ(o.status, 0) << o.err;
  const auto result = nlohmann::json::parse(o.out);
  const auto& placement = result["outputs"]["plan.placement"]["value"];
  ASSERT_TRUE(placement["feasible"].get<bool>());
  const double x = placement["pose"]["x"];
  const double y = placement["pose"]["y"];
  // Keyboard centre (0, -0.05): the direction must lie within ±45° of +x.
  const double angle = std::atan2(y + 0.05, x);
  EXPECT_LT(std::abs(angle), M_PI / 4) << "x=" << x << " y=" << y;
  EXPECT_EQ(placement["candidates"][0]["costs"]["footprint_overlap"].get<double>(), 0.0);
  EXPECT_EQ(result["timings"].size(), 4U);
  EXPECT_NE(o.err.find("placement: x="), std::string::npos);
}

TEST(Cli, SetOverridesChangeTheOutcome) {
  auto base = gopla("run pipelines/demo.yaml --request data/demo/request.yaml -q");
  auto ablated = gopla(
      "run pipelines/demo.yaml --request data/demo/request.yaml -q --set "
      "plan.costs.footprint_overlap.enabled=false");
  ASSERT_EQ(base.status, 0);
  ASSERT_EQ(ablated.status, 0) << ablated.err;
  const auto a = nlohmann::json::parse(base.out)["outputs"]["plan.placement"]["value"]["pose"];
  const auto b = nlohmann::json::parse(ablated.out)["outputs"]["plan.placement"]["value"]["pose"];
  EXPECT_NE(a, b) << "without the overlap cost the mug should move onto the affordance peak";
}

TEST(Cli, BadOverrideIsLocated) {
  auto o = gopla("validate pipelines/demo.yaml --set plan.hypotheses=lots --set nosuch.x=1");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("--set:1:17: error: stage 'plan': parameter 'hypotheses' must be int"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("--set:2:1: error: no stage 'nosuch'"), std::string::npos) << o.err;
}

// Issue 21, B1: a self-referencing alias was a stack overflow (SIGSEGV).
TEST(Cli, SelfReferencingAliasInAnOverrideIsBadInput) {
  auto o = gopla("validate pipelines/demo.yaml --set 'plan.hypotheses=&a [*a]'");
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("nested deeper than 64 levels"), std::string::npos) << o.err;
}

// Issue 21, B5 and B15: a huge timeout overflowed into an immediate deadline,
// a negative one printed DBL_MAX; both are out of the stated range now.
TEST(Cli, TimeoutsOutOfRangeAreBadInput) {
  for (const char* value : {"-5", "9223372036854775807", "1e20", "2592000001"}) {
    auto o =
        gopla(std::string("run pipelines/demo.yaml --request data/demo/request.yaml --timeout-ms ") + value);
    EXPECT_EQ(o.status, 2) << value << ": " << o.err;
    EXPECT_NE(o.err.find("not in range 0 to 2592000000"), std::string::npos) << o.err;
    EXPECT_LT(o.err.size(), 400u) << "a short message";
  }
  auto ok = gopla("run pipelines/demo.yaml --request data/demo/request.yaml -q --timeout-ms 2592000000");
  EXPECT_EQ(ok.status, 0) << ok.err;
}

// Issue 21, B4: "-1" was read as 2^64 - 1 samples, and the run never ended.
TEST(Cli, DatagenSampleCountsOutOfRangeAreBadInput) {
  for (const char* value : {"-1", "0", "99999999999999999999"}) {
    auto o = gopla(std::string("datagen --pipeline pipelines/datagen/gopla.yaml --out '") +
                   temp_file("unused", "").parent_path().string() + "/never' --samples " + value);
    EXPECT_EQ(o.status, 2) << value << ": " << o.err;
    EXPECT_NE(o.err.find("not in range 1 to 100000000"), std::string::npos) << o.err;
  }
}

// Issue 21, B3: a byte that is not UTF-8 in the instruction cost the whole
// result (json type_error.316, exit 1); it is replaced by U+FFFD now.
TEST(Cli, NonUtf8InstructionStillWritesTheResult) {
  const fs::path out = temp_file("utf8.json", "").replace_filename("non-utf8-result.json");
  auto o = gopla(
      "place --pipeline pipelines/demo.yaml --scene data/demo/desk.yaml --object mug -q "
      "--instruction \"$(printf 'put the mug \\377 right of the keyboard')\" --out '" +
      out.string() + "'");
  EXPECT_EQ(o.status, 0) << o.err;
  const nlohmann::json result = nlohmann::json::parse(read_file(out));
  EXPECT_EQ(result.at("status"), "placed");
  EXPECT_NE(result.at("request").at("instruction").get<std::string>().find("\xEF\xBF\xBD"),
            std::string::npos);
}

// Issue 21, B11 and B13: output paths are checked before the work, and a
// failed run leaves an earlier result as it was.
TEST(Cli, BadOutputPathsAreRefusedBeforeThePlacement) {
  const fs::path out = temp_file("previous.json", "OLD");
  const std::string place =
      "place --pipeline pipelines/demo.yaml --scene data/demo/desk.yaml --object mug -q "
      "--instruction 'put the mug right of the keyboard' --out '" +
      out.string() + "'";
  const std::pair<std::string, std::string> cases[] = {
      {" --viz x.xyz", "--viz x.xyz: expected a file ending in .png, .jpg, .jpeg, .bmp"},
      {" --viz '" + out.parent_path().string() + "'", "is a folder; name a file in it"},
      {" --ply nope/scene.ply", "--ply nope/scene.ply: the folder nope does not exist"},
      {" --ply scene.pcd", "expected a file ending in .ply"}};
  for (const auto& [extra, message] : cases) {
    auto o = gopla(place + extra);
    EXPECT_EQ(o.status, 2) << extra << ": " << o.err;
    EXPECT_NE(o.err.find(message), std::string::npos) << o.err;
    EXPECT_EQ(read_file(out), "OLD") << "the earlier result was overwritten";
  }
  auto missing = gopla(
      "place --pipeline pipelines/demo.yaml --scene data/demo/desk.yaml --object mug -q "
      "--instruction 'put the mug right of the keyboard' --out nope/x.json");
  EXPECT_EQ(missing.status, 2) << missing.err;
  EXPECT_NE(missing.err.find("the folder nope does not exist"), std::string::npos) << missing.err;
  // A good run replaces the file whole, and leaves no temporary beside it.
  EXPECT_EQ(gopla(place).status, 0);
  EXPECT_EQ(nlohmann::json::parse(read_file(out)).at("status"), "placed");
  for (const auto& entry : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

TEST(Cli, MissingRequestFileIsBadInput) {
  auto o = gopla("run pipelines/demo.yaml --request does/not/exist.yaml");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("does/not/exist.yaml: request file not found"), std::string::npos) << o.err;
}

// Issue 21, B12: a file that is not a request (a password file) is named,
// not quoted back.
TEST(Cli, ARequestFileThatIsNoRequestIsNotEchoed) {
  const auto request = temp_file("shadow", "root:$y$j9T$secret:19000:0:99999:7:::\ndaemon:*:19000::::::\n");
  auto o = gopla("run pipelines/demo.yaml --request '" + request.string() + "'");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("shadow:1:1: error: not a gopla request: none of its 2 top-level fields"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(o.err.find("secret"), std::string::npos) << o.err;
  auto pipeline = gopla("validate '" + request.string() + "'");
  EXPECT_EQ(pipeline.status, 2);
  EXPECT_NE(pipeline.err.find("not a gopla pipeline"), std::string::npos) << pipeline.err;
  EXPECT_EQ(pipeline.err.find("secret"), std::string::npos) << pipeline.err;
}

TEST(Cli, StageFailureNamesStageAndPlugin) {
  const auto request =
      temp_file("request.yaml", "instruction: left of the mug\nscene: missing-scene.yaml\nobject: mug\n");
  auto o = gopla("run pipelines/demo.yaml --request '" + request.string() + "'");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("stage 'detect' (detector tabletop_yaml): "), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("missing-scene.yaml: scene file not found"), std::string::npos) << o.err;
}

TEST(Cli, ExplicitNonPluginLibraryIsRefused) {
  auto o = gopla("--plugin-path '" GOPLA_NOT_A_PLUGIN "' plugins");
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.err.find("not a gopla plugin: it does not export gopla_plugin_abi_v1"), std::string::npos)
      << o.err;
}

// Issue 21, B16: a plugin the user may not read is "permission denied", not
// "not a shared library". Root reads everything, so the suite drops to
// nobody with setpriv there.
TEST(Cli, AnUnreadablePluginSaysPermissionDenied) {
  std::string as_user;
  if (::geteuid() == 0) {
    if (std::system("command -v setpriv > /dev/null") != 0) GTEST_SKIP() << "root without setpriv";
    as_user = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
    // A checkout under a private home is out of nobody's reach.
    if (gopla_testing::run_shell(as_user + "'" GOPLA_BIN "' --version").status != 0)
      GTEST_SKIP() << "nobody cannot run " GOPLA_BIN;
  }
  const fs::path dir = fs::temp_directory_path() / ("gopla-cli-unreadable-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  const fs::path library = dir / "libsecret_plugin.so";
  fs::copy_file(GOPLA_NOT_A_PLUGIN, library, fs::copy_options::overwrite_existing);
  fs::permissions(library, fs::perms::none);
  auto o = gopla_testing::run_shell("cd '" GOPLA_SOURCE_DIR "' && env -u GOPLA_PLUGIN_PATH " + as_user +
                                    "'" GOPLA_BIN "' --plugin-path '" + library.string() + "' plugins");
  EXPECT_EQ(o.status, 2) << o.err;
  EXPECT_NE(o.err.find("libsecret_plugin.so: cannot read the plugin library: Permission denied"),
            std::string::npos)
      << o.err;
  // In a plugin folder it is skipped with the same reason.
  auto folder = gopla_testing::run_shell("cd '" GOPLA_SOURCE_DIR "' && env -u GOPLA_PLUGIN_PATH " + as_user +
                                         "'" GOPLA_BIN "' --plugin-path '" + dir.string() + "' plugins");
  EXPECT_NE(folder.err.find("skipping " + library.string() + ": cannot read it: Permission denied"),
            std::string::npos)
      << folder.err;
  fs::remove_all(dir);
}

TEST(Cli, MissingPluginFolderInEnvironmentIsOnlyAWarning) {
  auto o = gopla("plugins");  // sanity: works without the variable
  ASSERT_EQ(o.status, 0);
  const std::string cmd = "GOPLA_PLUGIN_PATH=/nonexistent-gopla-dir '" GOPLA_BIN "' plugins 2>&1 >/dev/null";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  std::string err;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) err.append(buf.data(), n);
  EXPECT_EQ(WEXITSTATUS(::pclose(pipe)), 0);
  EXPECT_NE(err.find("/nonexistent-gopla-dir does not exist"), std::string::npos) << err;
}
