// `gopla train` of a build without libtorch (GOPLA_WITH_TORCH=OFF or no
// libtorch-dev): the subcommand exists, takes any arguments and says why it
// cannot train, with the bad-input status, so scripts fail loudly.
#include <CLI/CLI.hpp>

#include "app.hpp"
#include "gopla/kernel/error.hpp"

namespace gopla::app {

Command add_train_command(CLI::App& app, const GlobalOptions& /*options*/) {
  CLI::App* cmd =
      app.add_subcommand("train", "train the learned mapper, planner or recogniser (needs a libtorch build)");
  // Any arguments are taken (not passed up to the global options), so the message below is what
  // the user sees rather than a complaint about options this build does not know.
  cmd->allow_extras();
  cmd->fallthrough(false);
  return []() -> int {
    throw InputError(
        "this gopla was built without libtorch (GOPLA_WITH_TORCH=OFF or libtorch-dev missing): "
        "gopla train is not available");
  };
}

}  // namespace gopla::app
