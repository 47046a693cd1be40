// A thin RAII layer over the HDF5 C API: just what formsim's files need. Every failure throws
// std::runtime_error naming the object; HDF5's own error stack printing is silenced.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace formsim::h5 {

/// Owns one hid_t and closes it with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what);
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t id() const { return id_; }
  void reset();

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

Handle createFile(const std::string& path);  ///< truncates
Handle openFile(const std::string& path, bool writable);
Handle createGroup(hid_t parent, const std::string& name);  ///< creates intermediate groups
Handle openGroup(hid_t parent, const std::string& name);
bool exists(hid_t parent, const std::string& path);

void writeAttr(hid_t obj, const std::string& name, const std::string& value);
void writeAttr(hid_t obj, const std::string& name, std::uint64_t value);
void writeAttr(hid_t obj, const std::string& name, double value);
std::string readStringAttr(hid_t obj, const std::string& name);
bool hasAttr(hid_t obj, const std::string& name);

/// A (rows x cols) double dataset (1-D when cols == 0), optionally chunked + gzip.
void writeMatrix(hid_t parent, const std::string& name, const std::vector<double>& data,
                 std::size_t rows, std::size_t cols, bool compress = false);
void writeScalar(hid_t parent, const std::string& name, double value);
/// 1-D datasets of strings and integers (columns of tables).
void writeStrings(hid_t parent, const std::string& name, const std::vector<std::string>& v);
void writeU64(hid_t parent, const std::string& name, const std::vector<std::uint64_t>& v);

std::vector<double> readDoubles(hid_t parent, const std::string& name);
std::vector<std::uint64_t> readU64(hid_t parent, const std::string& name);
std::vector<std::string> readStrings(hid_t parent, const std::string& name);
/// Names of the links in a group, in name order.
std::vector<std::string> children(hid_t group);

}  // namespace formsim::h5
