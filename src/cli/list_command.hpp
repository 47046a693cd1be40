// `formsim list <section> [--json | --markdown]`: every section's parameters, from the schemas.
// The markdown form is what the parameter tables in docs/ are (scripts/gen_docs.sh).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "core/schema.hpp"

namespace formsim::cli {

enum class ListFormat { kText, kJson, kMarkdown };

/// The listing of `sections` in `format` (what `formsim list` prints).
std::string formatSections(const std::vector<SectionInfo>& sections, ListFormat format);

void addListCommand(CLI::App& app);

}  // namespace formsim::cli
