// gopla dataset index DIR: merges the shard indexes of a sharded run
// (index.shard-I-of-N.json) into DIR/index.json.
// gopla dataset stats DIR [--json]: what the data set holds (dataset_stats.hpp).
// gopla dataset show DIR IDX --out PNG [--plan K]: one sample on one sheet (dataset_sheet.hpp).
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "app.hpp"
#include "dataset_folder.hpp"
#include "dataset_sheet.hpp"
#include "dataset_stats.hpp"
#include "gopla/datagen/dataset.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::app {
namespace {

struct DatasetArgs {
  std::string dir;
  bool json = false;
  std::uint64_t index = 0;
  std::string out;
  std::optional<std::size_t> plan;
};

int run_stats(const DatasetArgs& args) {
  const DatasetStats stats = compute_dataset_stats(open_dataset(args.dir));
  if (args.json)
    std::cout << stats_to_json(stats).dump(2) << '\n';
  else
    std::cout << stats_to_text(stats);
  return kOk;
}

int run_show(const DatasetArgs& args, const GlobalOptions& options) {
  const std::filesystem::path out = args.out;
  std::string ext = out.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".png") throw InputError(args.out + ": --out must name a .png file");
  if (std::filesystem::is_directory(out))
    throw InputError("--out " + args.out + ": is a folder; name a file in it");
  const DatasetSample sample = read_sample_by_index(open_dataset(args.dir), args.index);
  SheetOptions sheet_options;
  sheet_options.plan = args.plan;
  const Sheet sheet = draw_sample_sheet(sample, sheet_options);
  write_sheet(sheet, out);
  if (!options.quiet) {
    std::cout << fmt::format("wrote {} ({} x {})", out.string(), sheet.image.cols, sheet.image.rows);
    if (sheet.projected > 0)
      std::cout << fmt::format(
          "; {} of {} scene points project onto their own instance ({} of {} object points)",
          sheet.on_own_instance, sheet.projected, sheet.object_on_own_instance, sheet.object_projected);
    std::cout << '\n';
  }
  return kOk;
}

}  // namespace

Command add_dataset_command(CLI::App& app, const GlobalOptions& options) {
  auto args = std::make_shared<DatasetArgs>();
  CLI::App* cmd = app.add_subcommand("dataset", "inspect and maintain a generated data set");
  cmd->require_subcommand(1);
  CLI::App* index = cmd->add_subcommand("index", "merge the shard indexes of a sharded run into index.json");
  index->add_option("DIR", args->dir, "data set folder")->required();

  CLI::App* stats = cmd->add_subcommand(
      "stats",
      "samples, categories, relations, objects per scene, collisions before/after refinement, sources");
  stats->add_option("DIR", args->dir, "data set folder (with index.json)")->required();
  stats->add_flag("--json", args->json, "JSON for programs instead of tables");

  CLI::App* show = cmd->add_subcommand(
      "show", "one sample on one PNG sheet: RGB, depth, instances, affordance map, plans and instructions");
  show->add_option("DIR", args->dir, "data set folder (with index.json)")->required();
  show->add_option("IDX", args->index, "sample index (`index` of the index.json entries)")->required();
  show->add_option("--out", args->out, "PNG file to write")->required()->type_name("PNG");
  show->add_option("--plan", args->plan,
                   "colour the points by this plan's affordance (default: the maximum over "
                   "the plans)")
      ->type_name("K");

  return [args, index, stats, show, &options]() -> int {
    if (index->parsed()) {
      const auto file = datagen::merge_shard_indexes(args->dir);
      if (!options.quiet) std::cout << "wrote " << file.string() << '\n';
      return kOk;
    }
    if (stats->parsed()) return run_stats(*args);
    if (show->parsed()) return run_show(*args, options);
    return kOk;
  };
}

}  // namespace gopla::app
