#include "batch/resume_plan.hpp"

#include <filesystem>
#include <stdexcept>

#include "core/config_error.hpp"
#include "io/run_file.hpp"
#include "io/sandboxed_read.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

// True when a file of another experiment or shard is to be ignored (force); throws otherwise.
bool mismatches(const std::string& file, const std::string& hash, const std::string& shard,
                const std::string& want_hash, const std::string& want_shard, bool force) {
  if (hash == want_hash && shard == want_shard) return false;
  if (force) return true;
  throw ConfigError(
      "", 0, "",
      file + " belongs to " +
          (hash != want_hash ? "another experiment (hash " + hash + ", this one " + want_hash + ")"
                             : "shard '" + shard + "', not '" + want_shard + "'") +
          "; pass --force to start over");
}

// The rows and series an earlier attempt left in the output and the journal; the journal wins
// for a run in both. Returns whether the output was taken over.
bool readEarlierAttempt(const Experiment& x, const ShardOf& shard, const ResumeMode& mode,
                        const SweepPaths& paths, ResumePlan& plan,
                        std::map<std::uint64_t, SeriesRef>& output_series) {
  bool use_output = false;
  if (fs::exists(paths.output)) {
    // An earlier attempt's output may be damaged: read it in a child first.
    checkSweepFilesInChild({paths.output});
    const SweepAttrs a = readSweepAttrs(paths.output);
    use_output = !mismatches(paths.output, a.experiment_hash, a.shard, x.hashHex(), shard.attr(),
                             mode.force);
  }
  if (fs::exists(paths.journal)) {
    JournalContents c = readJournal(paths.journal);
    if (!c.has_header && !mode.force)
      throw std::runtime_error(paths.journal +
                               " is not a formsim journal; pass --force to start over");
    if (c.has_header && !mismatches(paths.journal, c.header.experiment_hash, c.header.shard,
                                    x.hashHex(), shard.id(), mode.force))
      plan.journal = std::move(c);
  }
  if (use_output) {
    SweepTable previous = readSweepFile(paths.output);
    for (RunRow& r : previous.rows) plan.done[r.index] = std::move(r);
    output_series = std::move(previous.series);
  }
  if (plan.journal)
    for (const RunRow& r : plan.journal->rows) plan.done[r.index] = r;
  return use_output;
}

}  // namespace

std::string SweepPaths::part(std::uint64_t index) const {
  return (fs::path(parts) / (std::to_string(index) + ".h5")).string();
}

ResumePlan planResume(const Experiment& x, const ShardOf& shard, const ResumeMode& mode,
                      const SweepPaths& paths) {
  const bool have_output = fs::exists(paths.output), have_journal = fs::exists(paths.journal);
  if (!mode.resume && !mode.force && (have_output || have_journal))
    throw ConfigError(have_output ? paths.output : paths.journal, 0, "",
                      "exists; pass --resume to continue that sweep or --force to start over");
  ResumePlan plan;
  std::map<std::uint64_t, SeriesRef> output_series;
  const bool use_output =
      mode.resume && readEarlierAttempt(x, shard, mode, paths, plan, output_series);
  // Starting over (or resuming from the output alone): old partial state is discarded.
  plan.discard_parts = !plan.journal && !use_output;
  plan.discard_journal = have_journal && !plan.journal;

  // Only rows of this shard count; their params follow from the index.
  const std::uint64_t run_count = x.runCount();
  for (std::uint64_t i = shard.k - 1; i < run_count; i += shard.n) ++plan.total;
  for (auto it = plan.done.begin(); it != plan.done.end();) {
    if (it->first >= run_count || !shard.contains(it->first)) {
      it = plan.done.erase(it);
      continue;
    }
    // A failed run is done like any other (resuming does not loop on a run that aborts)
    // unless asked to try it again.
    if (mode.retry_failed && it->second.status == RunStatus::failed) {
      it = plan.done.erase(it);
      continue;
    }
    const RunPoint p = x.point(it->first);
    it->second.params = x.values(p.combination);
    it->second.seed = p.seed;
    ++it;
  }
  // Series come from a part file or the previous output; a run asked for with series whose
  // series is nowhere is run again (its row comes out the same). The parts a crashed attempt
  // left are read in a child first (io/sandboxed_read.hpp).
  if (!plan.discard_parts) {
    std::vector<std::string> parts;
    for (const auto& [i, row] : plan.done)
      if (fs::exists(paths.part(i))) parts.push_back(paths.part(i));
    readInChild(parts, "series part", checkSeriesPart);
  }
  for (auto it = plan.done.begin(); it != plan.done.end();) {
    const std::uint64_t i = it->first;
    if (!plan.discard_parts && fs::exists(paths.part(i)))
      plan.series[i] = {paths.part(i), "/"};
    else if (output_series.count(i))
      plan.series[i] = output_series.at(i);
    if (mode.series && !plan.series.count(i)) {
      it = plan.done.erase(it);
      continue;
    }
    ++it;
  }
  for (std::uint64_t i = shard.k - 1; i < run_count; i += shard.n)
    if (!plan.done.count(i)) plan.todo.push_back(i);
  return plan;
}

void prepareSideFiles(const ResumePlan& plan, const ResumeMode& mode, const SweepPaths& paths) {
  std::error_code ec;
  // Only the journal the plan saw: one that appeared since is another sweep's claim on the
  // output, which Journal::create then refuses to take over.
  if (plan.discard_journal) fs::remove(paths.journal, ec);
  if (plan.discard_parts) fs::remove_all(paths.parts, ec);
  if (mode.series && !plan.todo.empty()) fs::create_directories(paths.parts);
}

}  // namespace formsim
