// libFuzzer harness: a formsim HDF5 file (run or sweep file) read by formsim's own readers in
// this process, as `formsim info`, `export`, `merge` and `sweep --resume` read it: fileKind, then
// readRunFile (with its /scene, io/scene_file.hpp), or readSweepFile + the CSV export + a merge
// of the file with itself + the resume plan of the experiment it came from
// (fuzz::smokeExperiment) + the /scene of every series, as `formsim view` reads them.
//
// libhdf5 (Debian's 1.10.8) itself crashes on some corrupted files; such crashes show up here
// too. scripts/fuzz.sh classifies each crash by the frames of its stack (docs/testing.md); CI
// replays only this harness's corpus, it does not mutate (the classification is not reliable
// enough to fail CI on it).
#include <cstdint>
#include <sstream>

#include "batch/merge.hpp"
#include "batch/resume_plan.hpp"
#include "fuzz_support.hpp"
#include "io/file_kind.hpp"
#include "io/run_file.hpp"
#include "io/sweep_csv.hpp"
#include "io/sweep_file.hpp"

using namespace formsim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::fs::path dir = [] {
    const fuzz::fs::path d = fuzz::workDir() / "h5";
    fuzz::fs::create_directories(d);
    (void)fuzz::smokeExperiment();
    return d;
  }();
  const fuzz::fs::path file = dir / "input.h5";
  const fuzz::fs::path merged = dir / "merged.h5";
  fuzz::fs::remove(merged);
  fuzz::writeFile(file, fuzz::asText(data, size));
  std::string kind;
  fuzz::expectConfigErrors("fileKind", [&] { kind = fileKind(file.string()); });
  if (kind == "run") {
    // readRunFile reads /scene and checks it against /robots and /metrics.
    fuzz::expectConfigErrors("readRunFile", [&] { (void)readRunFile(file.string()); });
  } else if (kind == "sweep") {
    fuzz::expectConfigErrors("readSweepFile + export", [&] {
      const SweepTable t = readSweepFile(file.string());
      std::ostringstream csv;
      writeSweepCsv(csv, t, {});
    });
    fuzz::expectConfigErrors("series /scene", [&] {
      const SweepTable t = readSweepFile(file.string());
      for (const auto& [index, ref] : t.series) (void)readSeriesScene(ref.file, ref.object);
    });
    fuzz::expectConfigErrors(
        "merge", [&] { (void)mergeSweepFiles({file.string()}, merged.string(), true); });
    fuzz::expectConfigErrors("resume", [&] {
      ResumeMode mode;
      mode.resume = true;
      mode.series = true;
      (void)planResume(fuzz::smokeExperiment(), ShardOf{}, mode, SweepPaths(file.string()));
    });
  }
  return 0;
}
