// A thin RAII layer over the HDF5 C API: just what formsim's files need. Every failure throws
// std::runtime_error naming the object; HDF5's own error stack printing is silenced. This header
// names no HDF5 type: only io/*.cpp include <hdf5.h>, so a change of HDF5 (or of the format
// library) touches src/io/ alone.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace formsim::h5 {

/// An open HDF5 file, group or dataset; closes it when destroyed. Move-only.
class Handle {
 public:
  Handle() = default;
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  bool isOpen() const { return id_ >= 0; }
  void reset();

 private:
  friend struct Access;  // io/h5.cpp: the one place that sees the HDF5 identifier
  std::int64_t id_ = -1;
  int (*close_)(std::int64_t) = nullptr;
};

/// True when `path` is an HDF5 file (false when it is missing or something else).
bool isHdf5File(const std::string& path);
Handle createFile(const std::string& path);  ///< truncates
Handle openFile(const std::string& path, bool writable);
/// Writes what libhdf5 buffers for `file` out of its caches: to the operating system, but for
/// a new file's small pieces, which the file driver keeps in memory until finish (or the close).
void flush(const Handle& file);
/// Flushes and closes a file being written; throws when either fails (a full disk, EIO), so
/// that a writer never renames a file whose last bytes were lost into place.
void finish(Handle& file);
Handle createGroup(const Handle& parent, const std::string& name);  ///< creates intermediates
/// A group that will hold about `links` links of names about `name_length` bytes long: its
/// header is made big enough for them at once (up to the 8 a group keeps in its header), so
/// that adding them does not grow it piece by piece. Intermediate groups are not created.
Handle createGroup(const Handle& parent, const std::string& name, std::size_t links,
                   std::size_t name_length);
Handle openGroup(const Handle& parent, const std::string& name);
/// A group or a dataset (e.g. to give a dataset attributes).
Handle openObject(const Handle& parent, const std::string& name);
bool exists(const Handle& parent, const std::string& path);
/// Unlinks the object at `path` under `parent` (what a hand edit or a test's damage does).
void remove(const Handle& parent, const std::string& path);
/// Copies the object at `src_path` under `src` (with everything below it) to `dest_name`
/// under `dest`.
void copy(const Handle& src, const std::string& src_path, const Handle& dest,
          const std::string& dest_name);

void writeAttr(const Handle& obj, const std::string& name, const std::string& value);
void writeAttr(const Handle& obj, const std::string& name, std::uint64_t value);
void writeAttr(const Handle& obj, const std::string& name, double value);
std::string readStringAttr(const Handle& obj, const std::string& name);
std::uint64_t readU64Attr(const Handle& obj, const std::string& name);
double readDoubleAttr(const Handle& obj, const std::string& name);
bool hasAttr(const Handle& obj, const std::string& name);
void removeAttr(const Handle& obj, const std::string& name);

/// String attributes (name, value) a dataset is given as it is written: the same attributes
/// as writeAttr on the dataset afterwards, without opening it again.
using StringAttrs = std::vector<std::pair<std::string, std::string>>;

// Every dataset below is checksummed: up to 1 KB compact (the values in the checksummed object
// header), larger chunked with a Fletcher-32 checksum per chunk (h5.cpp, creationList).

/// A (rows x cols) double dataset (1-D when cols == 0); with `compress` (and over 1 KB) gzip.
void writeMatrix(const Handle& parent, const std::string& name, const std::vector<double>& data,
                 std::size_t rows, std::size_t cols, bool compress = false,
                 const StringAttrs& attrs = {});
/// A (rows x cols) float32 dataset (1-D when cols == 0); with `compress` (and over 1 KB)
/// byte-shuffled and gzip-compressed (what a float array of millions of values needs).
void writeFloats(const Handle& parent, const std::string& name, const std::vector<float>& data,
                 std::size_t rows, std::size_t cols, bool compress, const StringAttrs& attrs = {});
/// A 1-D uint8 dataset (flags); with `compress` (and over 1 KB) gzip.
void writeU8(const Handle& parent, const std::string& name, const std::vector<std::uint8_t>& v,
             bool compress = false, const StringAttrs& attrs = {});
/// A (rows x cols) int8 dataset (1-D when cols == 0); with `compress` (and over 1 KB)
/// gzip-compressed (an occupancy grid: mostly runs of one value).
void writeI8(const Handle& parent, const std::string& name, const std::vector<std::int8_t>& v,
             std::size_t rows, std::size_t cols, bool compress);
void writeScalar(const Handle& parent, const std::string& name, double value);
/// 1-D datasets of strings and integers (columns of tables).
void writeStrings(const Handle& parent, const std::string& name, const std::vector<std::string>& v,
                  const StringAttrs& attrs = {});
void writeU64(const Handle& parent, const std::string& name, const std::vector<std::uint64_t>& v,
              const StringAttrs& attrs = {});

std::vector<double> readDoubles(const Handle& parent, const std::string& name);
std::vector<std::uint64_t> readU64(const Handle& parent, const std::string& name);
std::vector<std::uint8_t> readU8(const Handle& parent, const std::string& name);
std::vector<std::int8_t> readI8(const Handle& parent, const std::string& name);
std::vector<std::string> readStrings(const Handle& parent, const std::string& name);
/// The dimensions of the dataset `name` (empty for a scalar), without reading it.
std::vector<std::uint64_t> shapeOf(const Handle& parent, const std::string& name);
/// True when the dataset `name` holds strings.
bool isStringDataset(const Handle& parent, const std::string& name);
/// Names of the links in a group, in name order.
std::vector<std::string> children(const Handle& group);

/// Opens `path` read-only and reads every attribute and every dataset below its root, each
/// whole, as the readers would. Throws std::runtime_error naming the first object that cannot
/// be read. Meant for a child process (io/sandboxed_read.hpp): on a damaged file libhdf5 may
/// crash or hang instead of failing. Objects whose path is in `skip` (e.g. "/series", which
/// info and export never read) are left out with everything below them.
void readEveryObject(const std::string& path, const std::vector<std::string>& skip = {});

}  // namespace formsim::h5
