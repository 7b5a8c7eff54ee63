// gopla dataset index DIR: merges the shard indexes of a sharded run
// (index.shard-I-of-N.json) into DIR/index.json.
#include <iostream>

#include <CLI/CLI.hpp>

#include "app.hpp"
#include "gopla/datagen/dataset.hpp"

namespace gopla::app {
namespace {

struct DatasetArgs {
  std::string dir;
};

}  // namespace

Command add_dataset_command(CLI::App& app, const GlobalOptions& options) {
  auto args = std::make_shared<DatasetArgs>();
  CLI::App* cmd = app.add_subcommand("dataset", "inspect and maintain a generated data set");
  cmd->require_subcommand(1);
  CLI::App* index = cmd->add_subcommand("index", "merge the shard indexes of a sharded run into index.json");
  index->add_option("DIR", args->dir, "data set folder")->required();
  return [args, index, &options]() -> int {
    if (index->parsed()) {
      const auto file = datagen::merge_shard_indexes(args->dir);
      if (!options.quiet) std::cout << "wrote " << file.string() << '\n';
    }
    return kOk;
  };
}

}  // namespace gopla::app
