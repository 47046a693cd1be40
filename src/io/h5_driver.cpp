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

// What a file needs beyond HDF5's part; behind a pointer, so that File is standard-layout and
// HDF5's H5FD_t is at its start.
struct State {
  std::vector<Kept> kept;     // in write order: a later one wins where they overlap
  std::size_t unflushed = 0;  // bytes written since the disk was last asked to take them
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

// The first write error of `handle` when it is one of this driver's open files, else 0.
int errorOf(const void* handle) {
  const std::lock_guard<std::mutex> lock(g_open_mutex);
  for (const File* f : g_open)
    if (static_cast<const void*>(f) == handle) return f->error;
  return 0;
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
  // Then what was kept in memory over it.
  for (const Kept& k : f->state->kept) {
    const haddr_t from = std::max(addr, k.addr);
    const haddr_t to = std::min<haddr_t>(addr + size, k.addr + k.bytes.size());
    if (from < to) std::memcpy(out + (from - addr), k.bytes.data() + (from - k.addr), to - from);
  }
  return 0;
}

herr_t write(H5FD_t* file, H5FD_mem_t, hid_t, haddr_t addr, size_t size, const void* buffer) {
  File* f = self(file);
  const auto* in = static_cast<const unsigned char*>(buffer);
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
  // Failed now or before: keep it, so that libhdf5 reads back what it wrote.
  try {
    f->state->kept.push_back({addr, std::vector<unsigned char>(in, in + size)});
  } catch (const std::bad_alloc&) {
    return -1;  // nothing left to keep it in: libhdf5's own error path, the last resort
  }
  f->eof = std::max<haddr_t>(f->eof, addr + size);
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

int writeError(hid_t obj) {
  const hid_t file = H5Iget_file_id(obj);
  if (file < 0) return 0;
  // The access list is only read by the family and multi drivers; this one ignores it.
  void* handle = nullptr;
  const int error =
      H5Fget_vfd_handle(file, H5P_DEFAULT, &handle) >= 0 && handle != nullptr ? errorOf(handle) : 0;
  H5Fclose(file);
  return error;
}

int takeClosingError() {
  const int error = g_closing_error;
  g_closing_error = 0;
  return error;
}

}  // namespace formsim::h5
