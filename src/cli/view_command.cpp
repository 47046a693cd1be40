#include "cli/view_command.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "view/page.hpp"

namespace formsim::cli {

namespace {

struct ViewArgs {
  std::string input;
  std::string output;  ///< empty: the input with .html
  bool force = false;
};

}  // namespace

void addViewCommand(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* view = app.add_subcommand(
      "view", "Write one self-contained HTML page replaying a run file or showing a sweep file");
  view->add_option("file", args->input, "formsim run or sweep file (HDF5)")->required();
  CLI::Option* out =
      view->add_option("-o,--output", args->output, "output HTML file (default: FILE.html)");
  view->add_flag("--force", args->force, "overwrite an existing output file");
  view->callback([args, out] {
    setExitCode(guarded([&] {
      const std::string page = out->count() > 0 ? args->output : view::defaultPagePath(args->input);
      const std::size_t bytes = view::writeViewPage(args->input, page, args->force);
      std::printf("%s -> %s (%.2f MB)\n", args->input.c_str(), page.c_str(), bytes / 1e6);
      return 0;
    }));
  });
}

}  // namespace formsim::cli
