// Reading files that formsim did not just write itself (merge inputs, info, export, a resumed
// sweep's output and series parts) first in a child process with a time limit. libhdf5 1.10
// can crash, abort or loop forever on a damaged file; in the child that becomes an exit-2
// ConfigError naming the file, never a crash or a hang of formsim (docs/hdf5_layout.md).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace formsim {

/// Forks one child that calls `read(path)` for each of `paths` in order, then returns when
/// every call returned. Throws ConfigError naming the first file whose read threw, crashed the
/// child (a signal, an abort), or took longer than readTimeLimit(file): "FILE: not a readable
/// formsim <what> file (<why>)"; a ConfigError thrown by `read` is passed on as it is.
/// `read` runs in a copy of this process and its effects are lost: callers read the file again
/// afterwards, which is then safe because the same bytes took the same code path.
/// Call it before the process starts a thread: fork copies only the calling thread, and a lock
/// another thread holds would stay locked in the child.
void readInChild(const std::vector<std::string>& paths, const std::string& what,
                 const std::function<void(const std::string&)>& read);

/// Seconds the child may spend on `path`: the environment variable FORMSIM_READ_TIMEOUT when
/// set (a positive number), else 10 s plus 1 s per 20 MB of the file.
double readTimeLimit(const std::string& path);

}  // namespace formsim
