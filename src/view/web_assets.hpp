// The page's code (src/view/web/), embedded at build time by embed_web.cmake.
#pragma once

#include <string_view>

namespace formsim::view {

/// The text of the web file `name` (e.g. "index.html", "replay.js"), empty when there is none.
std::string_view webAsset(std::string_view name);

}  // namespace formsim::view
