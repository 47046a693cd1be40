#include "cli/heap.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace formsim::cli {

namespace {
// The heap grows by this much at a time, so that it can be backed by huge pages in one madvise
// before anything is allocated from it. Untouched pages cost nothing.
constexpr int kHeapStep = 64 << 20;
constexpr std::uintptr_t kHugePage = 2 << 20;

// Where the kernel puts the heap is no 2 MB boundary, so the stretch below the first boundary
// keeps small pages: there every 4 KB first touched is a page fault (300 a run on average, ~10
// us each on a VM), and fresh blocks are cut from it before any huge page. A block that spans
// it from the heap's top, held for the process's life and never touched, moves the top to the
// boundary. The stretch costs address space only.
void skipSmallPages(std::uintptr_t heap_end) {
  // keepcost is the size of the top chunk, which ends at the break of a contiguous heap.
  const std::uintptr_t top = heap_end - mallinfo2().keepcost;
  const std::uintptr_t boundary = (top + kHugePage - 1) & ~(kHugePage - 1);
  if (boundary - top < kHugePage / 64 || boundary >= heap_end) return;
  // A chunk is its request and a size field, in 16-byte steps: top and boundary are 16-byte
  // aligned, so this request's chunk ends exactly at the boundary.
  static void* held = nullptr;
  held = std::malloc(boundary - top - sizeof(std::size_t));
  // glibc may have served the request from a free block elsewhere: then it moved no top.
  if (heap_end - mallinfo2().keepcost != boundary) {
    std::free(held);
    held = nullptr;
  }
}

}  // namespace

void setUpHeap() {
  // Under a small address-space limit (ulimit -v, a sweep's --memory-limit) a 64 MB step would
  // make the first allocations fail outright, before a command could say "out of memory": keep
  // glibc's defaults there. The heap's layout changes no result.
  struct rlimit as {};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY &&
      as.rlim_cur < 8 * static_cast<rlim_t>(kHeapStep))
    return;
  // Blocks below 32 MB (glibc's largest threshold) come from the heap, not from a fresh mmap
  // each, which a free would unmap again; the heap is not trimmed below 256 MB of free space.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, kHeapStep);
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  // A block larger than the heap's free top makes it grow: by the block and the step.
  // (volatile: a compiler may drop a malloc whose block is only freed).
  void* volatile block = std::malloc(kHeapStep / 4);
  std::free(block);
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const std::uintptr_t from = (before + page - 1) & ~(page - 1), to = after & ~(page - 1);
  // Only the 2 MB-aligned stretches of the range can get huge pages; a heap grown later lies
  // past it and keeps small pages. An allocator that does not use brk (a sanitizer's) leaves
  // the range empty. Without THP, madvise fails and nothing is lost.
  if (to <= from) return;
  madvise(reinterpret_cast<void*>(from), to - from, MADV_HUGEPAGE);
  skipSmallPages(after);
}

}  // namespace formsim::cli
