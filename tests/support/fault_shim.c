// An LD_PRELOAD library that makes the k-th write, sync or rename of a process fail, so that a
// test can check what formsim does when the disk fails midway (docs/testing.md, "Faults").
//
//   FORMSIM_FAULT_AT=k        fail the k-th counted call (1-based); unset or 0: fail none
//   FORMSIM_FAULT_ERRNO=EIO   the error it fails with: EIO (default), EACCES or ENOSPC
//   FORMSIM_FAULT_COUNT=path  at exit, write the number of counted calls there (to learn the k
//                             a command makes)
//
// Counted: write, pwrite, writev on regular files (not the terminal, pipes or /dev/null), fsync
// and fdatasync, rename, renameat2 and link. Only the main process counts at exit: children end
// with _exit, and a fork starts from the parent's count.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

static atomic_long g_calls;
static long g_fail_at = -1;  // -1: not read yet
static int g_errno = EIO;

static void configure(void) {
  if (g_fail_at >= 0) return;
  const char* at = getenv("FORMSIM_FAULT_AT");
  const char* e = getenv("FORMSIM_FAULT_ERRNO");
  if (e && strcmp(e, "EACCES") == 0) g_errno = EACCES;
  if (e && strcmp(e, "ENOSPC") == 0) g_errno = ENOSPC;
  g_fail_at = at ? atol(at) : 0;
}

// True when this call is the one to fail (errno is then set).
static int failsNow(void) {
  configure();
  const long n = atomic_fetch_add(&g_calls, 1) + 1;
  if (g_fail_at > 0 && n == g_fail_at) {
    errno = g_errno;
    return 1;
  }
  return 0;
}

static int regular(int fd) {
  struct stat st;
  return fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
}

#define NEXT(name) ((__typeof__(&name))dlsym(RTLD_NEXT, #name))

ssize_t write(int fd, const void* buf, size_t n) {
  if (regular(fd) && failsNow()) return -1;
  return NEXT(write)(fd, buf, n);
}

ssize_t pwrite(int fd, const void* buf, size_t n, off_t off) {
  if (regular(fd) && failsNow()) return -1;
  return NEXT(pwrite)(fd, buf, n, off);
}

ssize_t pwrite64(int fd, const void* buf, size_t n, off_t off) {
  if (regular(fd) && failsNow()) return -1;
  return NEXT(pwrite64)(fd, buf, n, off);
}

ssize_t writev(int fd, const struct iovec* iov, int count) {
  if (regular(fd) && failsNow()) return -1;
  return NEXT(writev)(fd, iov, count);
}

int fsync(int fd) {
  if (failsNow()) return -1;
  return NEXT(fsync)(fd);
}

int fdatasync(int fd) {
  if (failsNow()) return -1;
  return NEXT(fdatasync)(fd);
}

int rename(const char* from, const char* to) {
  if (failsNow()) return -1;
  return NEXT(rename)(from, to);
}

int renameat2(int from_dir, const char* from, int to_dir, const char* to, unsigned flags) {
  if (failsNow()) return -1;
  return NEXT(renameat2)(from_dir, from, to_dir, to, flags);
}

int link(const char* from, const char* to) {
  if (failsNow()) return -1;
  return NEXT(link)(from, to);
}

__attribute__((destructor)) static void report(void) {
  const char* path = getenv("FORMSIM_FAULT_COUNT");
  if (!path) return;
  FILE* f = fopen(path, "w");
  if (!f) return;
  fprintf(f, "%ld\n", (long)atomic_load(&g_calls));
  fclose(f);
}
