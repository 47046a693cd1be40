#include "view/page.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/config_error.hpp"
#include "io/atomic_write.hpp"
#include "io/file_kind.hpp"
#include "io/h5.hpp"
#include "io/output_path.hpp"
#include "io/sandboxed_read.hpp"
#include "view/json_writer.hpp"
#include "view/web_assets.hpp"

namespace formsim::view {

namespace {

// The template with each marker replaced by its text. Markers are found in the template alone,
// so a marker's text inside the data (a scenario could hold one) is never taken for one.
std::string fillTemplate(std::string_view tmpl,
                         const std::vector<std::pair<std::string, std::string_view>>& fills) {
  std::vector<std::pair<std::size_t, std::size_t>> at;  // template offset, fill index
  for (std::size_t i = 0; i < fills.size(); ++i) {
    const std::size_t pos = tmpl.find(fills[i].first);
    if (pos == std::string::npos) throw std::logic_error("view template lacks " + fills[i].first);
    at.emplace_back(pos, i);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  std::size_t from = 0;
  for (const auto& [pos, i] : at) {
    out.append(tmpl.substr(from, pos - from));
    out.append(fills[i].second);
    from = pos + fills[i].first.size();
  }
  out.append(tmpl.substr(from));
  return out;
}

std::string pack(const std::string& path, const PackLimits& limits) {
  const std::string kind = fileKind(path);
  if (kind == "run") return packRunFile(path, limits);
  if (kind == "sweep") return packSweepFile(path, limits);
  throw ConfigError(path, 0, "", "unknown formsim file kind '" + kind + "'");
}

}  // namespace

std::string renderPage(const std::string& json, const std::string& title) {
  std::string scripts;
  std::stringstream names(FORMSIM_VIEW_SCRIPTS);
  for (std::string name; std::getline(names, name, ',');) {
    scripts += "<script>/* ";
    scripts += name;
    scripts += " */\n";
    scripts += webAsset(name);
    scripts += "\n</script>\n";
  }
  // The title is escaped as a JSON string's contents are: no markup can come in with a name.
  std::string safe_title;
  for (const char c : title)
    safe_title += c == '<'   ? std::string("&lt;")
                  : c == '&' ? std::string("&amp;")
                             : std::string(1, c);
  return fillTemplate(webAsset("index.html"), {{"@FORMSIM_TITLE@", safe_title},
                                               {"@FORMSIM_STYLE@", webAsset("style.css")},
                                               {"@FORMSIM_DATA@", json},
                                               {"@FORMSIM_SCRIPTS@", scripts}});
}

std::string defaultPagePath(const std::string& input) {
  return std::filesystem::path(input).replace_extension(".html").string();
}

std::size_t writeViewPage(const std::string& input, const std::string& output, bool force,
                          const PackLimits& limits) {
  // With --force the page would replace the file it is made from.
  std::error_code ec;
  if (std::filesystem::equivalent(input, output, ec))
    throw ConfigError(output, 0, "", "is the input file; give another -o");
  checkOutputPath(output, force);
  // The child runs every parser packing uses on the file's bytes and reads every object: a
  // file that crashes or hangs libhdf5 or yaml-cpp does so there.
  readInChild({input}, "run or sweep", checkViewInput);
  const std::string page =
      renderPage(pack(input, limits), std::filesystem::path(input).filename().string());
  writeAtomically(
      output, [&](const std::string& tmp) { writeFileBytes(tmp, page); },
      force ? Replace::allowed : Replace::never);
  return page.size();
}

}  // namespace formsim::view
