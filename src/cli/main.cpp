// formsim: the command-line front end. Exit codes: 0 ok, 1 runtime failure, 2 bad input.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <new>
#include <string>

#include "cli/commands.hpp"
#include "cli/heap.hpp"
#include "cli/interrupt.hpp"
#include "cli/python_plugins.hpp"
#include "io/version.hpp"

namespace {

// The heap is set up before the program's other static initialisers run, HDF5's library set-up
// among them (io/h5.cpp): what they allocate comes from huge pages too, not from small pages
// that each fault on first touch.
struct HeapFirst {
  HeapFirst() { formsim::cli::setUpHeap(); }
};
__attribute__((init_priority(101))) const HeapFirst kHeapFirst;

int run(int argc, char** argv) {
  CLI::App app{"formsim - deterministic leader-follower formation simulator"};
  app.require_subcommand(1);
  // The same version and revision that every output file records (io/version.hpp).
  app.set_version_flag("--version", std::string("formsim ") + formsim::kVersion + " (git " +
                                        formsim::kGitRevision + ")");
  formsim::cli::addCommands(app);
  // Before anything is read: Ctrl-C or SIGTERM stops formsim in every phase (cli/interrupt.hpp).
  formsim::cli::installInterruptHandlers();
  formsim::cli::enablePythonPlugins();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 exits 0 for --help; usage errors are bad input (2).
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return formsim::cli::exitCode();
}

}  // namespace

int main(int argc, char** argv) {
  // Every command catches its own errors (cli/commands.hpp, guarded); this is for what is
  // outside them: building the command line under a tiny address space.
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fputs("formsim: error: out of memory\n", stderr);
    return 1;
  }
}
