// Loading maps in the ROS map_server format (a YAML file naming a PGM image), interpreted the
// way nav2's map_server does.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "maps/occupancy_map.hpp"

namespace formsim {

/// A greyscale image as read from a PGM file; row 0 is the TOP row, as in the file.
struct GrayImage {
  int width = 0;
  int height = 0;
  int maxval = 255;                   ///< 1..65535
  std::vector<std::uint16_t> pixels;  ///< width * height values in [0, maxval]
};

/// Reads a binary (P5) or ASCII (P2) PGM, comments allowed anywhere in the header. Throws
/// ConfigError(path, header line, `key`, ...) on a missing file, bad magic, bad header or
/// truncated data.
GrayImage readPgm(const std::string& path, const std::string& key = "image");

/// Loads a map_server YAML (keys: image, resolution, origin [x, y, yaw], negate,
/// occupied_thresh, free_thresh, optional mode trinary|scale|raw, default trinary). `image` is
/// relative to the YAML's folder unless absolute. Per pixel, with shade = value / maxval and
/// occ = negate ? shade : 1 - shade:
///   trinary: occ > occupied_thresh -> 100, occ < free_thresh -> 0, else -1;
///   scale:   as trinary at the ends, in between round(100 (occ - free) / (occupied - free));
///   raw:     the pixel value itself if <= 100, else -1.
/// The image's top row becomes the grid's top row (the grid's row 0 is the image's last row).
/// Bad input throws ConfigError naming the file, the 1-based line and the key: numbers must be
/// finite, the origin within the world's coordinates (core/schema.hpp), the resolution in
/// [0.001, 1000] m, the image at most kMaxGridCells pixels and as long as its header says.
/// Keys map_server does not know: a warning each (appended to `warnings` when given), or an
/// error when `strict`.
struct MapLoadOptions {
  bool strict = false;
  std::vector<std::string>* warnings = nullptr;
};
OccupancyMap loadRosMap(const std::string& yaml_path, const MapLoadOptions& options = {});

}  // namespace formsim
