// What every libFuzzer harness of tests/fuzz shares: a working folder of its own process, input
// bytes written to a file there (formsim's readers take file names), and the one rule a harness
// checks beyond the sanitizers: bad input is answered with a ConfigError.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <typeinfo>

#include "core/config_error.hpp"

namespace formsim::fuzz {

namespace fs = std::filesystem;

/// This process's folder under $TMPDIR (scripts/fuzz.sh points it into build/fuzz/tmp), so that
/// parallel fuzzers never share a file. Removed at a normal exit; a crash leaves it for a look.
inline const fs::path& workDir() {
  static const fs::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    fs::path d = fs::path(tmp && *tmp ? tmp : "/tmp") /
                 ("formsim-fuzz-" + std::to_string(static_cast<long>(getpid())));
    fs::remove_all(d);
    fs::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(workDir(), ec);
    });
    return d;
  }();
  return dir;
}

/// The source checkout (scenarios, maps), from the build.
inline fs::path sourceDir() { return fs::path(FORMSIM_SOURCE_DIR); }

inline void writeFile(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A link `link` -> `target` made once (the harness's input file then sits beside the shipped
/// files it names by relative paths, e.g. scenarios/maps/lab.yaml).
inline void linkOnce(const fs::path& target, const fs::path& link) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(link, ec))) fs::create_directory_symlink(target, link);
}

/// Inputs that name a controller plugin are skipped: loading one is dlopen(), which runs the
/// named library's code — no reader of formsim to test there, and a mutated path may name any
/// shared library of the system.
inline bool namesPlugin(std::string_view text) { return text.find("plugin") != text.npos; }

/// Runs `body`. A ConfigError is formsim's answer to bad input, as it should be. Any other
/// exception would reach the command line as exit code 1 ("not the input's fault"): with
/// FORMSIM_FUZZ_STRICT=1 in the environment that is a finding (abort, so libFuzzer saves the
/// input); without it the fuzzer looks for crashes, hangs, leaks and blow-ups only.
template <class Body>
void expectConfigErrors(const char* what, Body&& body) {
  static const bool strict = [] {
    const char* s = std::getenv("FORMSIM_FUZZ_STRICT");
    return s && std::string_view(s) == "1";
  }();
  try {
    body();
  } catch (const ConfigError&) {
  } catch (const std::exception& e) {
    if (strict) {
      std::fprintf(stderr, "formsim fuzz: %s threw %s, not ConfigError: %s\n", what,
                   typeid(e).name(), e.what());
      std::abort();
    }
  }
}

}  // namespace formsim::fuzz

#include "batch/experiment.hpp"

namespace formsim::fuzz {

/// The experiment whose sweep files and journals seed the file harnesses (fuzz_prepare writes
/// them) and which those harnesses resume: experiments/smoke.yaml with one seed and 1 s runs.
inline ExperimentOptions smokeOptions() {
  ExperimentOptions o;
  o.seeds = 1;
  o.sets = {"duration=1"};
  return o;
}

inline const Experiment& smokeExperiment() {
  static const Experiment e = [] {
    ControllerRegistry registry = builtinControllers();
    return loadExperiment((sourceDir() / "experiments" / "smoke.yaml").string(), smokeOptions(),
                          registry);
  }();
  return e;
}

}  // namespace formsim::fuzz
