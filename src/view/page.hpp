// `formsim view`: one self-contained HTML page from a run or sweep file (docs/viewer.md).
#pragma once

#include <string>

#include "view/pack.hpp"

namespace formsim::view {

/// The page for `json` (packRunFile or packSweepFile): the template with the style, the
/// scripts and the data inlined, so that it opens offline from disk.
std::string renderPage(const std::string& json, const std::string& title);

/// `input` with its extension replaced by .html: the default output of `formsim view`.
std::string defaultPagePath(const std::string& input);

/// What `formsim view INPUT -o OUTPUT` does: checks the output path (an existing file only with
/// `force`), reads `input` in a child first as every untrusted file (io/sandboxed_read.hpp),
/// then packs it and writes the page with writeAtomically. Throws ConfigError naming the file
/// for bad input. Returns the page's size in bytes.
std::size_t writeViewPage(const std::string& input, const std::string& output, bool force,
                          const PackLimits& limits = {});

}  // namespace formsim::view
