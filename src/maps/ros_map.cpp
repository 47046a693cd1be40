#include "maps/ros_map.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "config/yaml_reader.hpp"
#include "core/config_error.hpp"
#include "core/params.hpp"
#include "core/schema.hpp"

namespace formsim {

namespace {

using yaml::lineOf;

// Messages built with a stream: GCC 12's -Wrestrict misfires on chained std::string operator+.
template <typename... T>
std::string cat(const T&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

// A cursor over the PGM bytes that tracks the line number for error messages.
struct PgmCursor {
  const std::string& bytes;
  std::size_t pos = 0;
  int line = 1;

  bool atEnd() const { return pos >= bytes.size(); }
  // Skips whitespace and '#' comments (to end of line), which the format allows between any
  // two header tokens.
  void skipSpaceAndComments() {
    while (!atEnd()) {
      const char c = bytes[pos];
      if (c == '#') {
        while (!atEnd() && bytes[pos] != '\n') ++pos;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line;
        ++pos;
      } else {
        return;
      }
    }
  }
  // Reads a decimal integer token; false when there is none.
  bool readInt(long& out) {
    skipSpaceAndComments();
    if (atEnd() || !std::isdigit(static_cast<unsigned char>(bytes[pos]))) return false;
    long v = 0;
    while (!atEnd() && std::isdigit(static_cast<unsigned char>(bytes[pos]))) {
      v = v * 10 + (bytes[pos++] - '0');
      if (v > 1000000000L) return false;
    }
    out = v;
    return true;
  }
};

std::string yamlDir(const std::string& yaml_path) {
  return std::filesystem::path(yaml_path).parent_path().string();
}

// Fetches a required key of the root map, or throws naming the file and the root's line.
YAML::Node require(const YAML::Node& root, const std::string& file, const std::string& key) {
  const YAML::Node n = root[key];
  if (!n) throw ConfigError(file, lineOf(root), key, "missing required key");
  return n;
}

template <typename T>
T scalar(const YAML::Node& n, const std::string& file, const std::string& key, const char* what) {
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "not a scalar");
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw ConfigError(file, lineOf(n), key, std::string("expected ") + what);
  }
}

// Every number of a map YAML: finite (yaml-cpp reads .nan and .inf) and within [min, max].
double number(const YAML::Node& n, const std::string& file, const std::string& key, double min,
              double max, const std::string& range) {
  const auto v = scalar<double>(n, file, key, "a number");
  if (!std::isfinite(v))
    throw ConfigError(file, lineOf(n), key, cat("must be finite, got '", n.Scalar(), "'"));
  if (!(v >= min && v <= max))
    throw ConfigError(file, lineOf(n), key,
                      cat("out of range: must be in ", range, ", got ", n.Scalar()));
  return v;
}

}  // namespace

GrayImage readPgm(const std::string& path, const std::string& key) {
  if (const std::string problem = inputFileProblem(path); !problem.empty())
    throw ConfigError(path, 0, key, "image file " + problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, key, "cannot open image file");
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  PgmCursor cur{bytes};
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw ConfigError(path, 1, key, "not a PGM file (magic must be P5 or P2)");
  }
  const bool binary = bytes[1] == '5';
  cur.pos = 2;
  long w = 0, h = 0, maxval = 0;
  if (!cur.readInt(w) || !cur.readInt(h) || !cur.readInt(maxval) || w <= 0 || h <= 0 ||
      maxval <= 0 || maxval > 65535) {
    throw ConfigError(path, cur.line, key, "bad PGM header (width, height, maxval 1..65535)");
  }
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (static_cast<double>(n) > kMaxGridCells)
    throw ConfigError(
        path, cur.line, key,
        cat("PGM of ", w, " x ", h, " pixels: more than the ", std::llround(kMaxGridCells),
            " cells a map may have (memory for its ray caster and likelihood "
            "fields); use a coarser resolution"));
  // What the file can hold is checked before anything is allocated: P5 has one or two bytes a
  // sample, P2 at least a digit and a separator.
  const std::size_t room = bytes.size() - std::min(bytes.size(), cur.pos + 1);
  const std::size_t need = binary ? n * (maxval > 255 ? 2 : 1) : 2 * n - 1;
  if (room < need)
    throw ConfigError(
        path, cur.line, key,
        cat("truncated PGM data: the header says ", w, " x ", h, " pixels, which need at least ",
            need, " bytes; the file has ", room, " after the header"));
  GrayImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.maxval = static_cast<int>(maxval);
  img.pixels.resize(n);
  if (binary) {
    // Exactly one whitespace byte separates maxval from the raster.
    if (cur.atEnd() || !std::isspace(static_cast<unsigned char>(bytes[cur.pos]))) {
      throw ConfigError(path, cur.line, key, "bad PGM header: no whitespace after maxval");
    }
    ++cur.pos;
    const std::size_t bpp = maxval > 255 ? 2 : 1;  // 16-bit samples are big-endian
    if (bytes.size() - cur.pos < n * bpp) {
      throw ConfigError(path, cur.line, key,
                        "truncated PGM data: expected " + std::to_string(n * bpp) +
                            " bytes, found " + std::to_string(bytes.size() - cur.pos));
    }
    const auto* raw = reinterpret_cast<const unsigned char*>(bytes.data() + cur.pos);
    for (std::size_t i = 0; i < n; ++i) {
      img.pixels[i] =
          bpp == 1 ? raw[i] : static_cast<std::uint16_t>(raw[2 * i] << 8 | raw[2 * i + 1]);
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      long v = 0;
      if (!cur.readInt(v)) {
        throw ConfigError(
            path, cur.line, key,
            "truncated PGM data: " + std::to_string(i) + " of " + std::to_string(n) + " samples");
      }
      if (v > maxval) throw ConfigError(path, cur.line, key, "PGM sample above maxval");
      img.pixels[i] = static_cast<std::uint16_t>(v);
    }
  }
  return img;
}

namespace {

enum class MapMode { kTrinary, kScale, kRaw };

// What a ROS map YAML says about its image.
struct MapMeta {
  std::string image;  // resolved against the YAML's folder
  double resolution = 0.0;
  Pose2 origin;
  bool negate = false;
  double occ_th = 0.0, free_th = 0.0;
  MapMode mode = MapMode::kTrinary;
  int image_line = 0;
};

Pose2 readOrigin(const YAML::Node& root, const std::string& yaml_path) {
  const YAML::Node origin_node = require(root, yaml_path, "origin");
  if (!origin_node.IsSequence() || origin_node.size() != 3) {
    throw ConfigError(yaml_path, lineOf(origin_node), "origin", "expected [x, y, yaw]");
  }
  // Bounded like every scenario coordinate (core/schema.hpp): Box2D and the cell indices need
  // finite positions near the origin.
  const double xy = kWorldCoordinate.max, yaw = kAngleRange.max;
  const std::string xy_range = cat("[", formatNumber(-xy), ", ", formatNumber(xy), "] m");
  const std::string yaw_range = cat("[", formatNumber(-yaw), ", ", formatNumber(yaw), "] rad");
  Pose2 origin;
  origin.x = number(origin_node[0], yaml_path, "origin[0]", -xy, xy, xy_range);
  origin.y = number(origin_node[1], yaml_path, "origin[1]", -xy, xy, xy_range);
  origin.theta = number(origin_node[2], yaml_path, "origin[2]", -yaw, yaw, yaw_range);
  return origin;
}

// negate, occupied_thresh, free_thresh and mode: how shades become cells.
void readShading(const YAML::Node& root, const std::string& yaml_path, MapMeta& m) {
  // negate is written as 0/1 by map_saver, sometimes as true/false by hand.
  const YAML::Node negate_node = require(root, yaml_path, "negate");
  const std::string negate = negate_node.IsScalar() ? negate_node.Scalar() : "";
  if (negate == "0" || negate == "1") {
    m.negate = negate == "1";
  } else {
    m.negate = scalar<bool>(negate_node, yaml_path, "negate", "0, 1, true or false");
  }
  const YAML::Node occ_node = require(root, yaml_path, "occupied_thresh");
  m.occ_th = number(occ_node, yaml_path, "occupied_thresh", 0.0, 1.0, "[0, 1]");
  const YAML::Node free_node = require(root, yaml_path, "free_thresh");
  m.free_th = number(free_node, yaml_path, "free_thresh", 0.0, 1.0, "[0, 1]");
  if (!(m.free_th <= m.occ_th)) {
    throw ConfigError(yaml_path, lineOf(free_node), "free_thresh",
                      "must be in [0, occupied_thresh]");
  }
  if (const YAML::Node mode_node = root["mode"]) {
    const auto mode = scalar<std::string>(mode_node, yaml_path, "mode", "a string");
    if (mode == "trinary") {
      m.mode = MapMode::kTrinary;
    } else if (mode == "scale") {
      m.mode = MapMode::kScale;
    } else if (mode == "raw") {
      m.mode = MapMode::kRaw;
    } else {
      throw ConfigError(yaml_path, lineOf(mode_node), "mode",
                        "must be trinary, scale or raw, got '" + mode + "'");
    }
  }
}

// Keys map_server does not know are ignored there with a warning; here too, or an error when
// `strict`.
void checkKeys(const YAML::Node& root, const std::string& yaml_path, const MapLoadOptions& o) {
  static const std::vector<std::string> known = {
      "image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"};
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    const std::string hint = didYouMean(k, known);
    const ConfigError e(yaml_path, lineOf(kv.first), k,
                        hint.empty() ? std::string("unknown map key")
                                     : cat("unknown map key (did you mean '", hint, "'?)"));
    if (o.strict) throw e;
    if (o.warnings)
      o.warnings->push_back(cat("warning: ", e.what(), " (ignored; --strict: error)"));
  }
}

MapMeta readMapMeta(const std::string& yaml_path, const MapLoadOptions& options) {
  const YAML::Node root = loadYamlMap(yaml_path, "map");
  checkKeys(root, yaml_path, options);

  MapMeta m;
  const YAML::Node image_node = require(root, yaml_path, "image");
  const auto image = scalar<std::string>(image_node, yaml_path, "image", "a file name");
  const YAML::Node res_node = require(root, yaml_path, "resolution");
  // Cell indices of any point within kWorldCoordinate must fit an int.
  m.resolution = number(res_node, yaml_path, "resolution", 1e-3, 1e3, "[0.001, 1000] m per cell");
  m.origin = readOrigin(root, yaml_path);
  readShading(root, yaml_path, m);

  std::filesystem::path image_path(image);
  if (image_path.is_relative()) image_path = std::filesystem::path(yamlDir(yaml_path)) / image;
  if (const std::string problem = inputFileProblem(image_path.string()); !problem.empty()) {
    throw ConfigError(yaml_path, lineOf(image_node), "image",
                      cat("image file '", image_path.string(), "' ", problem));
  }
  m.image = image_path.string();
  m.image_line = lineOf(image_node);
  return m;
}

// One pixel's cell: v is the raw pixel, shade = v / maxval.
std::int8_t cellOf(const MapMeta& m, std::uint16_t v, double shade) {
  const double occ = m.negate ? shade : 1.0 - shade;
  const double occ_th = m.occ_th, free_th = m.free_th;
  std::int8_t cell = OccupancyMap::kUnknown;
  switch (m.mode) {
    case MapMode::kTrinary:
      cell = occ > occ_th    ? OccupancyMap::kOccupied
             : occ < free_th ? OccupancyMap::kFree
                             : OccupancyMap::kUnknown;
      break;
    case MapMode::kScale:
      if (occ > occ_th) {
        cell = OccupancyMap::kOccupied;
      } else if (occ < free_th) {
        cell = OccupancyMap::kFree;
      } else if (occ_th > free_th) {
        cell = static_cast<std::int8_t>(std::rint((occ - free_th) / (occ_th - free_th) * 100.0));
      }
      break;
    case MapMode::kRaw:
      cell = v <= 100 ? static_cast<std::int8_t>(v) : OccupancyMap::kUnknown;
      break;
  }
  return cell;
}

}  // namespace

OccupancyMap loadRosMap(const std::string& yaml_path, const MapLoadOptions& options) {
  const MapMeta meta = readMapMeta(yaml_path, options);
  const GrayImage img = readPgm(meta.image, "image");
  // The far corners too must lie within the world's coordinates.
  const double xy = kWorldCoordinate.max;
  for (const Vec2& corner :
       {Vec2(img.width, 0.0), Vec2(0.0, img.height), Vec2(img.width, img.height)}) {
    const Vec2 p = meta.origin.position() + rotate(corner * meta.resolution, meta.origin.theta);
    if (!(std::abs(p.x()) <= xy && std::abs(p.y()) <= xy))
      throw ConfigError(yaml_path, meta.image_line, "image",
                        cat("the map reaches (", formatNumber(p.x()), ", ", formatNumber(p.y()),
                            ") m, beyond the world's coordinates [", formatNumber(-xy), ", ",
                            formatNumber(xy), "] m"));
  }

  OccupancyMap map;
  map.resolution = meta.resolution;
  map.origin = meta.origin;
  map.width = img.width;
  map.height = img.height;
  map.cells.resize(img.pixels.size());
  const double inv_max = 1.0 / img.maxval;
  for (int row = 0; row < img.height; ++row) {
    const int y = img.height - 1 - row;  // the image's top row is the grid's top row
    for (int x = 0; x < img.width; ++x) {
      const std::uint16_t v = img.pixels[static_cast<std::size_t>(row) * img.width + x];
      map.cells[map.index(x, y)] = cellOf(meta, v, v * inv_max);
    }
  }
  return map;
}

}  // namespace formsim
