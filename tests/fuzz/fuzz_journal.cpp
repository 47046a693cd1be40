// libFuzzer harness: a sweep journal (the text file `sweep --resume` continues from) read by
// readJournal and planned on by planResume for the experiment it names (fuzz::smokeExperiment),
// then reopened for appending as the resumed sweep does.
#include <cstdint>

#include "batch/resume_plan.hpp"
#include "fuzz_support.hpp"
#include "io/journal.hpp"

using namespace formsim;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fuzz::fs::path dir = [] {
    const fuzz::fs::path d = fuzz::workDir() / "journal";
    fuzz::fs::create_directories(d);
    (void)fuzz::smokeExperiment();
    return d;
  }();
  const SweepPaths paths((dir / "out.h5").string());
  fuzz::writeFile(paths.journal, fuzz::asText(data, size));
  fuzz::expectConfigErrors("readJournal", [&] { (void)readJournal(paths.journal); });
  fuzz::expectConfigErrors("resume", [&] {
    ResumeMode mode;
    mode.resume = true;
    const ResumePlan plan = planResume(fuzz::smokeExperiment(), ShardOf{}, mode, paths);
    if (plan.journal) (void)Journal::reopen(paths.journal, plan.journal->valid_bytes);
  });
  return 0;
}
