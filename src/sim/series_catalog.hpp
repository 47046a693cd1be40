// The one description of every dataset a run records: its name, unit and meaning. The run file
// writes these as each dataset's `unit` and `description` attributes, so a reader learns what a
// series is from the file itself and never keeps its own copy of the list.
#pragma once

#include <string_view>

namespace formsim {

struct SeriesDescription {
  std::string_view name;         ///< the dataset's name under /robots/<name>/ (or /time)
  std::string_view unit;         ///< e.g. "m", "rad", "s", "m, m, rad"; "1" when unitless
  std::string_view description;  ///< one line: what a row holds
  /// The dataset whose entries the rows pair with, one to one: "time" for a series with a row
  /// per record (/time), "scan_time" for the scans; empty for the rest (path, events, clouds).
  std::string_view rows = {};
};

/// The dataset `name`'s description, or null when it has none (a reading of a sensor that is
/// not in the catalog yet).
const SeriesDescription* describeSeries(std::string_view name);

}  // namespace formsim
