#include "io/h5_driver.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <new>
#include <vector>

namespace formsim::h5 {

namespace {

// A write libhdf5 made after the first failure: kept here instead of on the disk.
struct Kept {
  haddr_t addr;
  std::vector<unsigned char> bytes;
};

// A file the driver creates is built in memory first, up to kImageBytes: libhdf5 writes a run
// file of 1,000 robots in ~11,500 pieces (object headers, heaps, B-tree nodes, each on its own
// when its object is closed), and as many system calls were a fifth of writing it. The image
// goes to the file in one piece when the writer finishes the file (writeImage) or closes it,
// where a failure is the file's first error, as a failed write is; libhdf5's own flushes on
// the way (a run file's every 8 robots) leave it in memory, or each would write it all again.
// Past the image, writes go to the file as they come.
constexpr std::size_t kImageBytes = 64 << 20;
constexpr std::size_t kBulkBytes = 64 << 10;

// What a file needs beyond HDF5's part; behind a pointer, so that File is standard-layout and
// HDF5's H5FD_t is at its start.
struct State {
  std::vector<Kept> kept;     // in write order: a later one wins where they overlap
  std::size_t unflushed = 0;  // bytes written since the disk was last asked to take them
  // Bytes [0, image.size()) of a created file: every write there went to the image, which holds
  // them for reads too. It grows up to kImageBytes, and stops growing ("frozen") when memory
  // for it runs out, or when the file was opened rather than created.
  std::vector<unsigned char> image;
  bool frozen = true;
  std::size_t dirty_from = 0, dirty_to = 0;  // what of the image the file does not have yet
};

// Every this many bytes written, the kernel is asked to start writing them to the disk (and
// not to wait for them): most of a file is then on its way while libhdf5 writes the rest, and
// the writer's fsync at the end (writeAtomically) waits for the last part only.
constexpr std::size_t kFlushStep = 512 << 10;

struct File {
  H5FD_t pub;  // filled in by libhdf5; first, as HDF5 casts between the two
  int fd;
  haddr_t eoa;
  haddr_t eof;
  dev_t device;
  ino_t inode;
  int error;  // errno of the first failed write or truncate, 0 while none failed
  State* state;
};

// The error of a close or a truncate at close, when the file is gone: finish() asks for it.
int g_closing_error = 0;

// The files open with this driver, so that writeError tells one of them from another driver's
// handle by its address alone: asking libhdf5 for the file's driver copies its whole access
// property list, and a writer asks after every dataset (13 % of writing a 1,000-robot run
// file went there).
std::mutex g_open_mutex;
std::vector<const File*> g_open;

void opened(const File* f) {
  const std::lock_guard<std::mutex> lock(g_open_mutex);
  g_open.push_back(f);
}

void closed(const File* f) {
  const std::lock_guard<std::mutex> lock(g_open_mutex);
  g_open.erase(std::remove(g_open.begin(), g_open.end(), f), g_open.end());
}

// The same limit as sec2: the largest offset an off_t holds.
constexpr haddr_t kMaxAddr = (static_cast<haddr_t>(1) << (8 * sizeof(off_t) - 1)) - 1;

File* self(H5FD_t* f) { return reinterpret_cast<File*>(f); }
const File* self(const H5FD_t* f) { return reinterpret_cast<const File*>(f); }

void pushSystemError(const char* what, int error) {
  // Where systemReason() in h5.cpp finds it, in the form HDF5's own drivers use.
  H5Epush2(H5E_DEFAULT, __FILE__, what, __LINE__, H5E_ERR_CLS, H5E_VFL, H5E_CANTOPENFILE,
           "%s: errno = %d, error message = '%s'", what, error, std::strerror(error));
}

// Writes `size` bytes at `addr` to the file, or records why it could not (the first error) and
// keeps them for reads; -1 only when there is no memory left to keep them in.
herr_t writeOut(File* f, haddr_t addr, size_t size, const unsigned char* in);

// The part of the image the file does not have yet, written to it.
void writeImagePart(File* f) {
  State& s = *f->state;
  if (s.dirty_from >= s.dirty_to) return;
  // On failure the image still holds the bytes (writeOut keeps nothing it covers).
  writeOut(f, s.dirty_from, s.dirty_to - s.dirty_from, s.image.data() + s.dirty_from);
  s.dirty_from = s.dirty_to = 0;
}

H5FD_t* open(const char* name, unsigned flags, hid_t, haddr_t maxaddr) {
  if (maxaddr == 0 || maxaddr > kMaxAddr) return nullptr;
  int o = (flags & H5F_ACC_RDWR) ? O_RDWR : O_RDONLY;
  if (flags & H5F_ACC_TRUNC) o |= O_TRUNC;
  if (flags & H5F_ACC_CREAT) o |= O_CREAT;
  if (flags & H5F_ACC_EXCL) o |= O_EXCL;
  const int fd = ::open(name, o | O_CLOEXEC, 0666);
  if (fd < 0) {
    pushSystemError("unable to open file", errno);
    return nullptr;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    pushSystemError("unable to stat file", errno);
    ::close(fd);
    return nullptr;
  }
  File* f = new (std::nothrow) File{};
  State* s = new (std::nothrow) State{};
  if (f == nullptr || s == nullptr) {
    delete f;
    delete s;
    ::close(fd);
    return nullptr;
  }
  f->fd = fd;
  // An empty file, new or truncated, is imaged; one with contents is read and written in place.
  s->frozen = st.st_size != 0 || !(flags & H5F_ACC_RDWR);
  f->eof = static_cast<haddr_t>(st.st_size);
  f->device = st.st_dev;
  f->inode = st.st_ino;
  f->state = s;
  try {
    opened(f);
  } catch (const std::bad_alloc&) {
    delete f;
    delete s;
    ::close(fd);
    return nullptr;
  }
  return &f->pub;
}

herr_t close(H5FD_t* file) {
  File* f = self(file);
  writeImagePart(f);
  if (::close(f->fd) != 0 && f->error == 0) f->error = errno;
  g_closing_error = f->error;
  closed(f);
  delete f->state;
  delete f;
  return 0;
}

int compare(const H5FD_t* a, const H5FD_t* b) {
  const File *x = self(a), *y = self(b);
  if (x->device != y->device) return x->device < y->device ? -1 : 1;
  if (x->inode != y->inode) return x->inode < y->inode ? -1 : 1;
  return 0;
}

herr_t query(const H5FD_t*, unsigned long* flags) {
  // sec2's features but for its POSIX handle: the same aggregation and sieving, so the same
  // layout and bytes as the default driver writes.
  if (flags)
    *flags = H5FD_FEAT_AGGREGATE_METADATA | H5FD_FEAT_ACCUMULATE_METADATA | H5FD_FEAT_DATA_SIEVE |
             H5FD_FEAT_AGGREGATE_SMALLDATA | H5FD_FEAT_DEFAULT_VFD_COMPATIBLE;
  return 0;
}

haddr_t getEoa(const H5FD_t* file, H5FD_mem_t) { return self(file)->eoa; }

herr_t setEoa(H5FD_t* file, H5FD_mem_t, haddr_t addr) {
  self(file)->eoa = addr;
  return 0;
}

haddr_t getEof(const H5FD_t* file, H5FD_mem_t) { return self(file)->eof; }

herr_t getHandle(H5FD_t* file, hid_t, void** handle) {
  *handle = file;
  return 0;
}

herr_t read(H5FD_t* file, H5FD_mem_t, hid_t, haddr_t addr, size_t size, void* buffer) {
  File* f = self(file);
  auto* out = static_cast<unsigned char*>(buffer);
  const std::vector<unsigned char>& image = f->state->image;
  if (addr + size <= image.size()) {
    std::memcpy(out, image.data() + addr, size);
    return 0;
  }
  // What is on the disk; past its end, zeros (as sec2 reads).
  for (size_t done = 0; done < size;) {
    const ssize_t n = ::pread(f->fd, out + done, size - done, static_cast<off_t>(addr + done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      pushSystemError("file read failed", errno);
      return -1;
    }
    if (n == 0) {
      std::memset(out + done, 0, size - done);
      break;
    }
    done += static_cast<size_t>(n);
  }
  // Then what was kept in memory over it, and the image, which holds every byte it covers.
  for (const Kept& k : f->state->kept) {
    const haddr_t from = std::max(addr, k.addr);
    const haddr_t to = std::min<haddr_t>(addr + size, k.addr + k.bytes.size());
    if (from < to) std::memcpy(out + (from - addr), k.bytes.data() + (from - k.addr), to - from);
  }
  if (addr < image.size())
    std::memcpy(out, image.data() + addr, std::min<haddr_t>(size, image.size() - addr));
  return 0;
}

herr_t write(H5FD_t* file, H5FD_mem_t, hid_t, haddr_t addr, size_t size, const void* buffer) {
  File* f = self(file);
  const auto* in = static_cast<const unsigned char*>(buffer);
  State& s = *f->state;
  // Bulk data (a chunk of a long series) is written best as it comes, and imaging it would only
  // copy it once more through fresh memory: its first write past the image ends the image.
  if (!s.frozen && size >= kBulkBytes && addr >= s.image.size()) s.frozen = true;
  const std::size_t limit = s.frozen ? s.image.size() : kImageBytes;
  if (addr < limit) {
    const std::size_t part = std::min<haddr_t>(size, limit - addr);
    if (s.image.size() < addr + part) {
      try {
        s.image.resize(addr + part);
      } catch (const std::bad_alloc&) {
        s.frozen = true;  // no more room: from here on, past the image, straight to the file
        return write(file, H5FD_MEM_DEFAULT, H5P_DEFAULT, addr, size, buffer);
      }
    }
    std::memcpy(s.image.data() + addr, in, part);
    s.dirty_from = s.dirty_from < s.dirty_to ? std::min<std::size_t>(s.dirty_from, addr) : addr;
    s.dirty_to = std::max<std::size_t>(s.dirty_to, addr + part);
    f->eof = std::max<haddr_t>(f->eof, addr + part);
    if (part == size) return 0;
    addr += part;
    in += part;
    size -= part;
  }
  return writeOut(f, addr, size, in);
}

herr_t writeOut(File* f, haddr_t addr, size_t size, const unsigned char* in) {
  for (size_t done = 0; f->error == 0 && done < size;) {
    const ssize_t n = ::pwrite(f->fd, in + done, size - done, static_cast<off_t>(addr + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      f->error = n < 0 ? errno : ENOSPC;
      break;
    }
    done += static_cast<size_t>(n);
    if (done == size) {
      f->eof = std::max<haddr_t>(f->eof, addr + size);
      f->state->unflushed += size;
      if (f->state->unflushed >= kFlushStep) {
        // Only a hint: where it fails (a file system without it), the fsync does the work.
        ::sync_file_range(f->fd, 0, 0, SYNC_FILE_RANGE_WRITE);
        f->state->unflushed = 0;
      }
      return 0;
    }
  }
  f->eof = std::max<haddr_t>(f->eof, addr + size);
  // Failed now or before: what the image holds stays there for reads; the rest is kept, so
  // that libhdf5 reads back what it wrote.
  if (addr + size <= f->state->image.size()) return 0;
  try {
    f->state->kept.push_back({addr, std::vector<unsigned char>(in, in + size)});
  } catch (const std::bad_alloc&) {
    return -1;  // nothing left to keep it in: libhdf5's own error path, the last resort
  }
  return 0;
}

herr_t truncate(H5FD_t* file, hid_t, hbool_t closing) {
  File* f = self(file);
  if (f->eoa == f->eof) return 0;
  if (f->error == 0 && ::ftruncate(f->fd, static_cast<off_t>(f->eoa)) != 0) f->error = errno;
  f->eof = f->eoa;
  if (closing) g_closing_error = f->error;
  return 0;
}

H5FD_class_t makeClass() {
  H5FD_class_t c{};
  c.name = "formsim_guarded";
  c.maxaddr = kMaxAddr;
  c.fc_degree = H5F_CLOSE_WEAK;
  c.open = open;
  c.close = close;
  c.cmp = compare;
  c.query = query;
  c.get_eoa = getEoa;
  c.set_eoa = setEoa;
  c.get_eof = getEof;
  c.get_handle = getHandle;
  c.read = read;
  c.write = write;
  c.truncate = truncate;
  // One free list per kind of data, as sec2 (H5FD_FLMAP_DICHOTOMY).
  const H5FD_mem_t map[H5FD_MEM_NTYPES] = H5FD_FLMAP_DICHOTOMY;
  std::copy(std::begin(map), std::end(map), std::begin(c.fl_map));
  return c;
}

const H5FD_class_t kClass = makeClass();

}  // namespace

hid_t guardedDriver() {
  static const hid_t id = H5FDregister(&kClass);
  return id;
}

namespace {
// Calls use(f) with the File behind `obj` (any object of a file) when this driver opened it.
template <class Use>
void withOwnFile(hid_t obj, Use use) {
  const hid_t file = H5Iget_file_id(obj);
  if (file < 0) return;
  // The access list is only read by the family and multi drivers; this one ignores it.
  void* handle = nullptr;
  File* own = nullptr;
  if (H5Fget_vfd_handle(file, H5P_DEFAULT, &handle) >= 0 && handle != nullptr) {
    const std::lock_guard<std::mutex> lock(g_open_mutex);
    for (const File* f : g_open)
      if (static_cast<const void*>(f) == handle) own = const_cast<File*>(f);
  }
  if (own != nullptr) use(own);
  H5Fclose(file);
}
}  // namespace

int writeError(hid_t obj) {
  int error = 0;
  withOwnFile(obj, [&](const File* f) { error = f->error; });
  return error;
}

void writeImage(hid_t file_object) { withOwnFile(file_object, writeImagePart); }

int takeClosingError() {
  const int error = g_closing_error;
  g_closing_error = 0;
  return error;
}

}  // namespace formsim::h5
