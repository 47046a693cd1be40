// The one durability policy for every file formsim writes whole (run files, sweep files, series
// parts, merged sweeps, CSV exports): a reader sees either the old file or the complete new one,
// never a torn one, and after return the new one survives a power cut.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace formsim {

/// Whether the final rename may replace a file at the destination.
enum class Replace {
  allowed,  ///< --force, or formsim's own checkpoints of a file it owns
  never,    ///< a new output: a file that appeared meanwhile (another formsim) is kept
};

/// Calls `write(tmp)` to write the content to `tmp`, a fresh name in the folder of `path`; then
/// fsyncs `tmp`, renames it over `path` and fsyncs the folder. When `write`, the file's fsync or
/// the rename throws, `tmp` is removed, `path` is left as it was, and the exception propagates
/// (a failing folder fsync after the rename throws too, with `path` already replaced).
/// SIGINT, SIGTERM and SIGHUP are held back from the calling thread meanwhile
/// (io/held_signals.hpp). With Replace::never the rename is atomic and exclusive (renameat2
/// RENAME_NOREPLACE, or link+unlink where the file system lacks it): when `path` exists by then, it
/// is left as it is, `tmp` is removed and ConfigError says that this result was kept nowhere.
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write,
                     Replace replace = Replace::allowed);

/// Writes `bytes` to the new file `path` (a writeAtomically temporary). Throws
/// std::runtime_error with the system's reason (a full disk, EIO) when it cannot.
void writeFileBytes(const std::string& path, std::string_view bytes);

/// fsyncs the folder that holds `path`, so that a create, rename or remove in it is durable.
/// Throws std::runtime_error when the folder cannot be opened or synced.
void syncFolderOf(const std::string& path);

}  // namespace formsim
