// formsim merge: shard files of one experiment -> one sweep file with every run exactly once.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace formsim {

struct MergeSummary {
  std::size_t parts = 0;
  std::size_t rows = 0;
};

/// "0, 3-7, 9": compact list of indices for messages.
std::string indexList(const std::vector<std::uint64_t>& indices, std::size_t max_items = 20);

/// Merges sweep (shard) files into `output`, rows sorted by index. Throws ConfigError when the
/// parts come from different experiments or do not cover every run exactly once (naming the
/// missing and duplicated indices), when a part cannot be read (each is read first in a child
/// process: io/sandboxed_read.hpp) and when `output` is a bad output path (checkOutputPath).
/// `writing_next`, when given, is called once everything is read and checked, just before the
/// output is written (the CLI defers SIGINT/SIGTERM from there, so the file is written whole).
MergeSummary mergeSweepFiles(const std::vector<std::string>& parts, const std::string& output,
                             bool force, const std::function<void()>& writing_next = {});

}  // namespace formsim
