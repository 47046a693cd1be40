#include "io/h5.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <type_traits>

#include "io/h5_driver.hpp"

namespace formsim::h5 {

// The header stores identifiers and close functions without naming HDF5's types.
static_assert(std::is_same_v<hid_t, std::int64_t>, "h5::Handle stores hid_t as int64_t");
static_assert(std::is_same_v<herr_t, int>, "h5::Handle stores H5*close as int(*)(int64_t)");

struct Access {
  static hid_t id(const Handle& h) { return h.id_; }
  static Handle make(hid_t id, herr_t (*close)(hid_t), const std::string& what);
  // Closes `h` now and returns what the close function returned.
  static herr_t close(Handle& h) {
    const herr_t status = h.id_ >= 0 && h.close_ ? h.close_(h.id_) : 0;
    h.id_ = -1;
    return status;
  }
};

namespace {
struct Silence {
  Silence() {
    // libhdf5 1.10 frees a file (or dataset) whose close fails but keeps its identifier; its
    // atexit shutdown then closes that identifier again and crashes (a full disk ended formsim
    // with SIGSEGV after its error message). Writes no longer fail inside libhdf5
    // (io/h5_driver.hpp), but a close can still fail otherwise (out of memory); formsim closes
    // every handle itself, so the shutdown is not installed. Must precede the first HDF5 call.
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const Silence kSilence;

hid_t id(const Handle& h) { return Access::id(h); }
Handle make(hid_t i, herr_t (*close)(hid_t), const std::string& what) {
  return Access::make(i, close, what);
}

// The operating system's reason for the failure on HDF5's error stack ("errno = 28, error
// message = ..." from its file driver), as strerror text; empty when the failure had none.
// A malloc that failed inside libhdf5 is "out of memory", as a std::bad_alloc is elsewhere.
std::string systemReason() {
  int error = 0;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* e, void* out) -> herr_t {
        int& found = *static_cast<int*>(out);
        const char* at = e->desc ? std::strstr(e->desc, "errno = ") : nullptr;
        if (at != nullptr && found == 0) found = std::atoi(at + std::strlen("errno = "));
        if (e->min_num == H5E_CANTALLOC && found == 0) found = ENOMEM;
        return 0;
      },
      &error);
  H5Eclear2(H5E_DEFAULT);
  if (error == ENOMEM) return "out of memory";
  return error > 0 ? std::strerror(error) : std::string();
}

void check(herr_t status, const std::string& what) {
  if (status >= 0) return;
  const std::string reason = systemReason();
  throw std::runtime_error("HDF5: cannot " + what + (reason.empty() ? "" : " (" + reason + ")"));
}

}  // namespace

Handle Access::make(hid_t id, herr_t (*close)(hid_t), const std::string& what) {
  if (id < 0) check(-1, "open " + what);
  Handle h;
  h.id_ = id;
  h.close_ = close;
  return h;
}

namespace {

// A write the file driver could not make (io/h5_driver.hpp: it tells libhdf5 nothing, so that
// libhdf5's error paths are never taken) is an error of the writer's from here on.
void checkWrites(hid_t obj, const std::string& what) {
  if (const int error = writeError(obj))
    throw std::runtime_error("HDF5: cannot " + what + " (" + std::strerror(error) + ")");
}

// A dataset keeps its last chunks in HDF5's cache until it is closed: a writer closes each
// dataset through this, and learns there whether they reached the file.
void closeChecked(Handle& h, const std::string& what) {
  const hid_t file = H5Iget_file_id(Access::id(h));
  const herr_t status = Access::close(h);
  if (file >= 0) {
    const int error = writeError(file);
    H5Fclose(file);
    if (error != 0)
      throw std::runtime_error("HDF5: cannot write " + what + " (" + std::strerror(error) + ")");
  }
  check(status, "write " + what);
}

// Variable-length strings: only to read files written before formsim 0.x wrote fixed-length
// ones. libhdf5 1.10 reads them through the global heap without bounds checks, so a damaged
// file can crash the reader (docs/hdf5_layout.md); they are never written any more.
Handle variableStringType() {
  Handle t = make(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  check(H5Tset_size(id(t), H5T_VARIABLE), "set string size");
  check(H5Tset_cset(id(t), H5T_CSET_UTF8), "set string charset");
  return t;
}

// A handle to `h`'s identifier that does not close it: for the identifiers the process shares.
Handle borrow(const Handle& h) { return Access::make(Access::id(h), nullptr, "shared handle"); }

// Fixed-length strings of `size` bytes, padded with NULs: the bytes live in the object itself,
// so reading them needs no heap lookup.
Handle makeFixedStringType(std::size_t size) {
  Handle t = make(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  check(H5Tset_size(id(t), std::max<std::size_t>(size, 1)), "set string size");
  check(H5Tset_strpad(id(t), H5T_STR_NULLPAD), "set string padding");
  check(H5Tset_cset(id(t), H5T_CSET_UTF8), "set string charset");
  return t;
}

// The string types of the short lengths that names, units and descriptions have, made once for
// the process: a run file of 1,000 robots writes ~10,000 string attributes, and each would
// otherwise make, set up and close a type of its own. libhdf5 copies a type into the object it
// describes, so one type serves every object.
constexpr std::size_t kSharedStringTypes = 256;
Handle fixedStringType(std::size_t size) {
  size = std::max<std::size_t>(size, 1);
  if (size > kSharedStringTypes) return makeFixedStringType(size);
  static std::mutex guard;
  static std::array<Handle, kSharedStringTypes + 1> shared;
  const std::lock_guard lock(guard);
  if (!shared[size].isOpen()) shared[size] = makeFixedStringType(size);
  return borrow(shared[size]);
}

// The bytes of a fixed-length string up to its first NUL.
std::string unpad(const char* p, std::size_t size) {
  std::size_t n = 0;
  while (n < size && p[n] != '\0') ++n;
  return std::string(p, n);
}

// The size of the file holding `obj`: an upper bound for what a sane object can claim.
std::uint64_t fileSizeOf(hid_t obj) {
  const hid_t f = H5Iget_file_id(obj);
  if (f < 0) return 0;
  hsize_t size = 0;
  const herr_t rc = H5Fget_filesize(f, &size);
  H5Fclose(f);
  return rc < 0 ? 0 : size;
}

// Refuses an object whose header claims more bytes than the file could hold even compressed
// (deflate packs at most ~1032:1), so that a flipped size field cannot exhaust memory.
void checkClaim(hid_t obj, std::uint64_t elements, std::uint64_t element_size,
                const std::string& what) {
  const std::uint64_t limit = 1100 * fileSizeOf(obj) + (1u << 20);
  if (element_size != 0 && elements > limit / element_size)
    throw std::runtime_error("HDF5: " + what + " claims " + std::to_string(elements) + " x " +
                             std::to_string(element_size) + " bytes, more than the file holds");
}

Handle typeOf(hid_t type_id, const std::string& what) {
  return make(type_id, H5Tclose, "type of " + what);
}

// How a dataset of `bytes` bytes is stored (untimed, like every object formsim writes). An
// empty one gets no storage of its own. One of at most kCompactBytes is compact: its
// values live in its object header, which libhdf5 checksums like every header of this format
// (version 2 headers, from the 1.8 floor of createFile), so it needs no chunk, chunk index or
// filter of its own, and costs a third less to write. A larger one is chunked as `chunk` says
// and gets a Fletcher-32 checksum per chunk, last in the pipeline so that it covers the bytes as
// stored. Either way every reader (h5py too) checks what it reads: a flipped byte in the data is
// an error, not a silently different number.
struct Chunking {
  int rank = 1;
  hsize_t dims[2] = {1, 1};
  bool shuffle = false;
  bool deflate = false;
};
constexpr std::size_t kCompactBytes = 1024;

// A creation list (of a file, group or dataset) whose objects record no times: libhdf5 would
// stamp every object header with four clock times, so that two runs of one scenario and seed,
// a second apart, wrote different bytes (every header and its checksum). Without them a file
// is a function of what it holds.
Handle untimedList(hid_t list_class, const std::string& what) {
  Handle list = make(H5Pcreate(list_class), H5Pclose, what + " properties");
  check(H5Pset_obj_track_times(id(list), 0), "untime " + what);
  return list;
}

Handle creationList(std::size_t bytes, const Chunking& c, const std::string& name) {
  if (bytes == 0) {
    static const Handle empty = untimedList(H5P_DATASET_CREATE, "dataset");
    return borrow(empty);
  }
  if (bytes <= kCompactBytes) {
    // One list for every compact dataset of the process (a swarm's run file has thousands).
    static const Handle compact = [&] {
      Handle dcpl = untimedList(H5P_DATASET_CREATE, "dataset");
      check(H5Pset_layout(id(dcpl), H5D_COMPACT), "compact layout " + name);
      return dcpl;
    }();
    return borrow(compact);
  }
  Handle dcpl = untimedList(H5P_DATASET_CREATE, "dataset");
  check(H5Pset_chunk(id(dcpl), c.rank, c.dims), "chunk " + name);
  if (c.shuffle) check(H5Pset_shuffle(id(dcpl)), "shuffle " + name);
  if (c.deflate) check(H5Pset_deflate(id(dcpl), 4), "compress " + name);
  check(H5Pset_fletcher32(id(dcpl)), "checksum " + name);
  return dcpl;
}

// One scalar dataspace for the process: every metric and attribute is over it.
Handle scalarSpace() {
  static const Handle scalar = make(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
  return borrow(scalar);
}

Handle openDataset(const Handle& parent, const std::string& name) {
  return make(H5Dopen2(id(parent), name.c_str(), H5P_DEFAULT), H5Dclose, "dataset " + name);
}

std::size_t elementCount(const Handle& ds) {
  Handle space = make(H5Dget_space(id(ds)), H5Sclose, "dataset space");
  const hssize_t n = H5Sget_simple_extent_npoints(id(space));
  return n < 0 ? 0 : static_cast<std::size_t>(n);
}

template <typename T>
void writeNumberAttr(const Handle& obj, const std::string& name, hid_t file_type, hid_t mem_type,
                     T value) {
  Handle space = scalarSpace();
  Handle attr =
      make(H5Acreate2(id(obj), name.c_str(), file_type, id(space), H5P_DEFAULT, H5P_DEFAULT),
           H5Aclose, "attribute " + name);
  check(H5Awrite(id(attr), mem_type, &value), "write attribute " + name);
}

template <typename T>
T readNumberAttr(const Handle& obj, const std::string& name, hid_t mem_type) {
  Handle attr = make(H5Aopen(id(obj), name.c_str(), H5P_DEFAULT), H5Aclose, "attribute " + name);
  T v{};
  check(H5Aread(id(attr), mem_type, &v), "read attribute " + name);
  return v;
}

template <typename T>
std::vector<T> readNumbers(const Handle& parent, const std::string& name, hid_t mem_type) {
  Handle ds = openDataset(parent, name);
  const std::size_t n = elementCount(ds);
  checkClaim(id(ds), n, sizeof(T), "dataset " + name);
  std::vector<T> v(n);
  if (!v.empty())
    check(H5Dread(id(ds), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "read " + name);
  return v;
}
}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && close_) close_(id_);
  id_ = -1;
}

bool isHdf5File(const std::string& path) { return H5Fis_hdf5(path.c_str()) > 0; }

Handle createFile(const std::string& path) {
  // The 1.8 object format at the least: with the 1.0 format an attribute must fit in its
  // object's 64 KiB header, and the resolved scenario of a swarm (about 300 bytes a robot) does
  // not. Every reader since HDF5 1.8 (2008; h5py included) reads it.
  Handle fapl = make(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access property list");
  check(H5Pset_libver_bounds(id(fapl), H5F_LIBVER_V18, H5F_LIBVER_LATEST), "set format bounds");
  check(H5Pset_driver(id(fapl), guardedDriver(), nullptr), "set the file driver");
  // A writer closes each object it made for good: its metadata leaves the cache then, in the
  // order the objects were made (so the driver gets few, long writes), instead of filling the
  // cache with ~3.5 KB of heap an object and being evicted in scattered small writes once the
  // cache is full (a 1,000-robot run file: 46 MB of heap and 22,000 writes of 8-1,136 bytes).
  // Which bytes the file holds does not change, only when they are written.
  check(H5Pset_evict_on_close(id(fapl), 1), "set evict on close");
  const Handle fcpl = untimedList(H5P_FILE_CREATE, "file");  // its root group's header
  return make(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, id(fcpl), id(fapl)), H5Fclose,
              "file " + path + " for writing");
}

Handle openFile(const std::string& path, bool writable) {
  return make(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT),
              H5Fclose, "file " + path);
}

void flush(const Handle& file) { check(H5Fflush(id(file), H5F_SCOPE_GLOBAL), "flush file"); }

void finish(Handle& file) {
  flush(file);
  writeImage(id(file));
  checkWrites(id(file), "write the file");
  takeClosingError();
  check(Access::close(file), "close the file");
  if (const int error = takeClosingError())
    throw std::runtime_error(std::string("HDF5: cannot close the file (") + std::strerror(error) +
                             ")");
}

Handle createGroup(const Handle& parent, const std::string& name) {
  Handle lcpl = make(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property list");
  check(H5Pset_create_intermediate_group(id(lcpl), 1), "set intermediate groups");
  const Handle gcpl = untimedList(H5P_GROUP_CREATE, "group " + name);
  return make(H5Gcreate2(id(parent), name.c_str(), id(lcpl), id(gcpl), H5P_DEFAULT), H5Gclose,
              "group " + name + " for writing");
}

Handle createGroup(const Handle& parent, const std::string& name, std::size_t links,
                   std::size_t name_length) {
  // libhdf5 sizes a new group's header for 4 links of 8 bytes; one that holds more grows by a
  // continuation block per overflow, each a piece of metadata of its own. Past 8 links a group
  // moves them to a heap and a B-tree, so a larger estimate would only leave the header empty.
  Handle gcpl = untimedList(H5P_GROUP_CREATE, "group " + name);
  const auto clamp = [](std::size_t v, std::size_t hi) {
    return static_cast<unsigned>(std::min<std::size_t>(v, hi));
  };
  check(H5Pset_est_link_info(id(gcpl), clamp(links, 8), clamp(name_length, 255)),
        "size group " + name);
  return make(H5Gcreate2(id(parent), name.c_str(), H5P_DEFAULT, id(gcpl), H5P_DEFAULT), H5Gclose,
              "group " + name + " for writing");
}

Handle openGroup(const Handle& parent, const std::string& name) {
  return make(H5Gopen2(id(parent), name.c_str(), H5P_DEFAULT), H5Gclose, "group " + name);
}

void remove(const Handle& parent, const std::string& path) {
  check(H5Ldelete(id(parent), path.c_str(), H5P_DEFAULT), "remove " + path);
}

Handle openObject(const Handle& parent, const std::string& name) {
  return make(H5Oopen(id(parent), name.c_str(), H5P_DEFAULT), H5Oclose, "object " + name);
}

bool exists(const Handle& parent, const std::string& path) {
  // Check each component: H5Lexists fails on a missing intermediate link.
  std::size_t pos = 0;
  while (true) {
    pos = path.find('/', pos + 1);
    const std::string prefix = path.substr(0, pos);
    if (!prefix.empty() && prefix != "/") {
      // Each prefix's parent exists, so an error here is damage, not an absent link.
      const htri_t r = H5Lexists(id(parent), prefix.c_str(), H5P_DEFAULT);
      check(r < 0 ? -1 : 0, "look for " + prefix);
      if (r == 0) return false;
    }
    if (pos == std::string::npos) return true;
  }
}

void copy(const Handle& src, const std::string& src_path, const Handle& dest,
          const std::string& dest_name) {
  check(H5Ocopy(id(src), src_path.c_str(), id(dest), dest_name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        "copy " + src_path + " to " + dest_name);
  checkWrites(id(dest), "copy " + src_path + " to " + dest_name);
}

void writeAttr(const Handle& obj, const std::string& name, const std::string& value) {
  Handle type = fixedStringType(value.size());
  Handle space = scalarSpace();
  Handle attr =
      make(H5Acreate2(id(obj), name.c_str(), id(type), id(space), H5P_DEFAULT, H5P_DEFAULT),
           H5Aclose, "attribute " + name);
  std::string padded = value;
  if (padded.empty()) padded.push_back('\0');
  check(H5Awrite(id(attr), id(type), padded.data()), "write attribute " + name);
}

void writeAttr(const Handle& obj, const std::string& name, std::uint64_t value) {
  writeNumberAttr(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, value);
}

void writeAttr(const Handle& obj, const std::string& name, double value) {
  writeNumberAttr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, value);
}

void removeAttr(const Handle& obj, const std::string& name) {
  check(H5Adelete(id(obj), name.c_str()), "remove attribute " + name);
}

bool hasAttr(const Handle& obj, const std::string& name) {
  // An error (a damaged object header fails its checksum) is not an absent attribute: a damaged
  // formsim file must not read as "not a formsim file".
  const htri_t r = H5Aexists(id(obj), name.c_str());
  check(r < 0 ? -1 : 0, "look for attribute " + name);
  return r > 0;
}

std::string readStringAttr(const Handle& obj, const std::string& name) {
  Handle attr = make(H5Aopen(id(obj), name.c_str(), H5P_DEFAULT), H5Aclose, "attribute " + name);
  Handle file_type = typeOf(H5Aget_type(id(attr)), "attribute " + name);
  if (H5Tget_class(id(file_type)) != H5T_STRING)
    throw std::runtime_error("HDF5: attribute " + name + " is not a string");
  Handle space = make(H5Aget_space(id(attr)), H5Sclose, "attribute space");
  if (H5Sget_simple_extent_npoints(id(space)) != 1)
    throw std::runtime_error("HDF5: attribute " + name + " is not a single string");
  if (H5Tis_variable_str(id(file_type)) > 0) {
    Handle type = variableStringType();
    char* p = nullptr;
    check(H5Aread(id(attr), id(type), &p), "read attribute " + name);
    std::string s = p ? p : "";
    H5Dvlen_reclaim(id(type), id(space), H5P_DEFAULT, &p);
    return s;
  }
  const std::size_t size = H5Tget_size(id(file_type));
  checkClaim(id(attr), 1, size, "attribute " + name);
  if (size == 0) throw std::runtime_error("HDF5: attribute " + name + " has size 0");
  std::vector<char> buf(size);
  check(H5Aread(id(attr), id(file_type), buf.data()), "read attribute " + name);
  return unpad(buf.data(), size);
}

std::uint64_t readU64Attr(const Handle& obj, const std::string& name) {
  return readNumberAttr<std::uint64_t>(obj, name, H5T_NATIVE_UINT64);
}

double readDoubleAttr(const Handle& obj, const std::string& name) {
  return readNumberAttr<double>(obj, name, H5T_NATIVE_DOUBLE);
}

namespace {
// Creates the dataset `name` of `file_type` over `space`, writes `data` (from `mem_type`; none
// when null) with the creation list `dcpl` (creationList), gives it `attrs` and closes it,
// checking its writes.
void writeDataset(const Handle& parent, const std::string& name, hid_t file_type, hid_t mem_type,
                  const Handle& space, const Handle& dcpl, const void* data,
                  const StringAttrs& attrs) {
  Handle ds = make(H5Dcreate2(id(parent), name.c_str(), file_type, id(space), H5P_DEFAULT, id(dcpl),
                              H5P_DEFAULT),
                   H5Dclose, "dataset " + name);
  if (data != nullptr)
    check(H5Dwrite(id(ds), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + name);
  for (const auto& [key, value] : attrs) writeAttr(ds, key, value);
  closeChecked(ds, name);
}
}  // namespace

void writeMatrix(const Handle& parent, const std::string& name, const std::vector<double>& data,
                 std::size_t rows, std::size_t cols, bool compress, const StringAttrs& attrs) {
  const hsize_t dims[2] = {rows, cols};
  Handle space = make(H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose, "space of " + name);
  const Chunking chunking{
      cols ? 2 : 1, {std::min<hsize_t>(rows, 4096), cols ? cols : 1}, false, compress};
  writeDataset(parent, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space,
               creationList(rows > 0 ? data.size() * sizeof(double) : 0, chunking, name),
               data.empty() ? nullptr : data.data(), attrs);
}

namespace {
// A (rows x cols) numeric dataset (1-D when cols == 0) of `file_type` from memory of
// `mem_type`, stored and checksummed like every other (creationList); a chunked one shuffled
// then deflated with `compress`.
void writeArray(const Handle& parent, const std::string& name, hid_t file_type, hid_t mem_type,
                const void* data, std::size_t rows, std::size_t cols, bool compress,
                const StringAttrs& attrs) {
  const hsize_t dims[2] = {rows, cols};
  Handle space = make(H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose, "space of " + name);
  const Chunking chunking{
      cols ? 2 : 1, {std::min<hsize_t>(rows, 1u << 15), cols ? cols : 1}, compress, compress};
  const std::size_t bytes = rows * (cols ? cols : 1) * H5Tget_size(file_type);
  writeDataset(parent, name, file_type, mem_type, space, creationList(bytes, chunking, name),
               rows > 0 ? data : nullptr, attrs);
}
}  // namespace

void writeFloats(const Handle& parent, const std::string& name, const std::vector<float>& data,
                 std::size_t rows, std::size_t cols, bool compress, const StringAttrs& attrs) {
  if (data.size() != rows * (cols ? cols : 1))
    throw std::runtime_error("HDF5: " + name + " has " + std::to_string(data.size()) +
                             " values, not rows x cols");
  writeArray(parent, name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, data.data(), rows, cols, compress,
             attrs);
}

void writeU8(const Handle& parent, const std::string& name, const std::vector<std::uint8_t>& v,
             bool compress, const StringAttrs& attrs) {
  writeArray(parent, name, H5T_STD_U8LE, H5T_NATIVE_UINT8, v.data(), v.size(), 0, compress, attrs);
}

void writeI8(const Handle& parent, const std::string& name, const std::vector<std::int8_t>& v,
             std::size_t rows, std::size_t cols, bool compress) {
  if (v.size() != rows * (cols ? cols : 1))
    throw std::runtime_error("HDF5: " + name + " has " + std::to_string(v.size()) +
                             " values, not rows x cols");
  writeArray(parent, name, H5T_STD_I8LE, H5T_NATIVE_INT8, v.data(), rows, cols, compress, {});
}

void writeScalar(const Handle& parent, const std::string& name, double value) {
  writeDataset(parent, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, scalarSpace(),
               creationList(sizeof value, {}, name), &value, {});
}

void writeStrings(const Handle& parent, const std::string& name, const std::vector<std::string>& v,
                  const StringAttrs& attrs) {
  std::size_t width = 1;
  for (const std::string& s : v) width = std::max(width, s.size());
  Handle type = fixedStringType(width);
  std::vector<char> buf(v.size() * width, '\0');
  for (std::size_t i = 0; i < v.size(); ++i) std::copy(v[i].begin(), v[i].end(), &buf[i * width]);
  const hsize_t dims[1] = {v.size()};
  Handle space = make(H5Screate_simple(1, dims, nullptr), H5Sclose, "space of " + name);
  // Every string is padded to the longest: compress a column where that adds up.
  const Chunking chunking{
      1,
      {std::max<hsize_t>(1, std::min<hsize_t>(v.size(), (1u << 20) / width)), 1},
      false,
      buf.size() > (64u << 10)};
  const Handle dcpl = creationList(buf.size(), chunking, name);
  writeDataset(parent, name, id(type), id(type), space, dcpl, v.empty() ? nullptr : buf.data(),
               attrs);
}

void writeU64(const Handle& parent, const std::string& name, const std::vector<std::uint64_t>& v,
              const StringAttrs& attrs) {
  const hsize_t dims[1] = {v.size()};
  Handle space = make(H5Screate_simple(1, dims, nullptr), H5Sclose, "space of " + name);
  const Chunking chunking{1, {std::min<hsize_t>(v.size(), 1u << 16), 1}};
  const Handle dcpl = creationList(v.size() * sizeof(std::uint64_t), chunking, name);
  writeDataset(parent, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, space, dcpl,
               v.empty() ? nullptr : v.data(), attrs);
}

std::vector<double> readDoubles(const Handle& parent, const std::string& name) {
  return readNumbers<double>(parent, name, H5T_NATIVE_DOUBLE);
}

std::vector<std::uint64_t> readU64(const Handle& parent, const std::string& name) {
  return readNumbers<std::uint64_t>(parent, name, H5T_NATIVE_UINT64);
}

std::vector<std::uint8_t> readU8(const Handle& parent, const std::string& name) {
  return readNumbers<std::uint8_t>(parent, name, H5T_NATIVE_UINT8);
}

std::vector<std::int8_t> readI8(const Handle& parent, const std::string& name) {
  return readNumbers<std::int8_t>(parent, name, H5T_NATIVE_INT8);
}

std::vector<std::string> readStrings(const Handle& parent, const std::string& name) {
  Handle ds = openDataset(parent, name);
  const std::size_t n = elementCount(ds);
  Handle file_type = typeOf(H5Dget_type(id(ds)), name);
  if (H5Tget_class(id(file_type)) != H5T_STRING)
    throw std::runtime_error("HDF5: dataset " + name + " does not hold strings");
  std::vector<std::string> v;
  if (n == 0) return v;
  if (H5Tis_variable_str(id(file_type)) > 0) {
    checkClaim(id(ds), n, sizeof(char*), "dataset " + name);
    std::vector<char*> ptrs(n, nullptr);
    Handle type = variableStringType();
    check(H5Dread(id(ds), id(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), "read " + name);
    for (char* p : ptrs) v.emplace_back(p ? p : "");
    Handle space = make(H5Dget_space(id(ds)), H5Sclose, "dataset space");
    H5Dvlen_reclaim(id(type), id(space), H5P_DEFAULT, ptrs.data());
    return v;
  }
  const std::size_t width = H5Tget_size(id(file_type));
  if (width == 0) throw std::runtime_error("HDF5: dataset " + name + " has strings of size 0");
  checkClaim(id(ds), n, width, "dataset " + name);
  std::vector<char> buf(n * width);
  check(H5Dread(id(ds), id(file_type), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "read " + name);
  v.reserve(n);
  for (std::size_t i = 0; i < n; ++i) v.push_back(unpad(&buf[i * width], width));
  return v;
}

std::vector<std::uint64_t> shapeOf(const Handle& parent, const std::string& name) {
  Handle ds = openDataset(parent, name);
  Handle space = make(H5Dget_space(id(ds)), H5Sclose, "dataset space");
  const int rank = H5Sget_simple_extent_ndims(id(space));
  if (rank < 0 || rank > 32) throw std::runtime_error("HDF5: dataset " + name + " has a bad rank");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0)
    check(H5Sget_simple_extent_dims(id(space), dims.data(), nullptr) < 0 ? -1 : 0,
          "read the dimensions of " + name);
  return {dims.begin(), dims.end()};
}

bool isStringDataset(const Handle& parent, const std::string& name) {
  Handle ds = openDataset(parent, name);
  Handle type = make(H5Dget_type(id(ds)), H5Tclose, "type of " + name);
  return H5Tget_class(id(type)) == H5T_STRING;
}

std::vector<std::string> children(const Handle& group) {
  std::vector<std::string> names;
  H5Literate(
      id(group), H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* op) -> herr_t {
        static_cast<std::vector<std::string>*>(op)->push_back(name);
        return 0;
      },
      &names);
  return names;
}

namespace {

// Reads the attribute `name` of `obj` whole, in its own type (no conversion).
void readAnyAttr(hid_t obj, const char* name) {
  Handle attr = make(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, std::string("attribute ") + name);
  Handle type = typeOf(H5Aget_type(id(attr)), std::string("attribute ") + name);
  if (H5Tget_class(id(type)) == H5T_STRING) {
    // readStringAttr takes a Handle: open the object once more under a handle of its own.
    Handle self = make(H5Oopen(obj, ".", H5P_DEFAULT), H5Oclose, "object");
    readStringAttr(self, name);
    return;
  }
  Handle space = make(H5Aget_space(id(attr)), H5Sclose, "attribute space");
  const hssize_t n = H5Sget_simple_extent_npoints(id(space));
  const std::size_t size = H5Tget_size(id(type));
  if (n < 0 || size == 0) throw std::runtime_error(std::string("HDF5: bad attribute ") + name);
  if (H5Tdetect_class(id(type), H5T_VLEN) > 0)
    throw std::runtime_error(std::string("HDF5: attribute ") + name + " has a variable length");
  checkClaim(id(attr), static_cast<std::uint64_t>(n), size, std::string("attribute ") + name);
  std::vector<char> buf(static_cast<std::size_t>(n) * size);
  if (n > 0) check(H5Aread(id(attr), id(type), buf.data()), std::string("read attribute ") + name);
}

void readAllAttrs(hid_t obj, const std::string& where) {
  std::vector<std::string> names;
  const herr_t rc = H5Aiterate2(
      obj, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5A_info_t*, void* op) -> herr_t {
        static_cast<std::vector<std::string>*>(op)->push_back(name);
        return 0;
      },
      &names);
  check(rc, "list the attributes of " + where);
  for (const std::string& n : names) readAnyAttr(obj, n.c_str());
}

void readAnyDataset(const Handle& parent, const std::string& name, const std::string& where) {
  Handle ds = openDataset(parent, name);
  Handle type = typeOf(H5Dget_type(id(ds)), where);
  if (H5Tget_class(id(type)) == H5T_STRING) {
    readStrings(parent, name);
    return;
  }
  if (H5Tdetect_class(id(type), H5T_VLEN) > 0)
    throw std::runtime_error("HDF5: dataset " + where + " has a variable length");
  const std::size_t n = elementCount(ds);
  const std::size_t size = H5Tget_size(id(type));
  if (size == 0) throw std::runtime_error("HDF5: dataset " + where + " has elements of size 0");
  checkClaim(id(ds), n, size, "dataset " + where);
  std::vector<char> buf(n * size);
  if (n > 0)
    check(H5Dread(id(ds), id(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "read " + where);
}

// A damaged file may link a group below itself: the depth bound ends the walk.
constexpr int kMaxDepth = 16;

void readGroup(const Handle& group, const std::string& where, int depth,
               const std::vector<std::string>& skip) {
  if (depth > kMaxDepth)
    throw std::runtime_error("HDF5: groups nested deeper than " + std::to_string(kMaxDepth) +
                             " at " + where);
  readAllAttrs(id(group), where);
  std::vector<std::string> names;
  const herr_t rc = H5Literate(
      id(group), H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* op) -> herr_t {
        static_cast<std::vector<std::string>*>(op)->push_back(name);
        return 0;
      },
      &names);
  check(rc, "list the links of " + where);
  for (const std::string& name : names) {
    const std::string path = where == "/" ? "/" + name : where + "/" + name;
    if (std::find(skip.begin(), skip.end(), path) != skip.end()) continue;
    Handle obj = make(H5Oopen(id(group), name.c_str(), H5P_DEFAULT), H5Oclose, "object " + path);
    const H5I_type_t t = H5Iget_type(id(obj));
    if (t == H5I_GROUP) {
      readGroup(obj, path, depth + 1, skip);
    } else if (t == H5I_DATASET) {
      readAllAttrs(id(obj), path);
      readAnyDataset(group, name, path);
    } else {
      throw std::runtime_error("HDF5: " + path + " is neither a group nor a dataset");
    }
  }
}

}  // namespace

void readEveryObject(const std::string& path, const std::vector<std::string>& skip) {
  Handle f = openFile(path, false);
  Handle root = openGroup(f, "/");
  readGroup(root, "/", 0, skip);
}

}  // namespace formsim::h5
