// The command line's heap: blocks of a run come from a heap that transparent huge pages back.
#include "cli/heap.hpp"

#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

namespace formsim::cli {
namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizerAllocator = true;
#else
constexpr bool kSanitizerAllocator = false;
#endif

// The first line (address range, ..., name) and the VmFlags line of the mapping of
// /proc/self/smaps that holds `p`; empty if none does.
struct Mapping {
  std::string head, flags;
};
Mapping mappingHolding(const void* p) {
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream smaps("/proc/self/smaps");
  std::string line, head;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream fields(line);
    if (fields >> std::hex >> lo >> dash >> hi && dash == '-') {
      head = lo <= at && at < hi ? line : "";
      continue;
    }
    if (!head.empty() && line.rfind("VmFlags:", 0) == 0) return {head, line};
  }
  return {};
}

// Why this process's heap cannot be backed by huge pages, "" when it can.
std::string whyNoHugePageHeap() {
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(thp, modes);
  if (modes.empty() || modes.find("[never]") != std::string::npos)
    return "this kernel offers no transparent huge pages";
  if (kSanitizerAllocator) return "a sanitizer's allocator does not use the heap";
  return "";
}

TEST(Heap, ARunsBlocksComeFromAHeapBackedByHugePages) {
  if (const std::string why = whyNoHugePageHeap(); !why.empty()) GTEST_SKIP() << why;
  setUpHeap();
  // 4 MB: past glibc's default mmap threshold (128 KB), so without setUpHeap a mapping of its
  // own, which a free unmaps and the next block of that size faults in afresh.
  void* volatile block = std::malloc(4 << 20);
  ASSERT_NE(block, nullptr);
  const Mapping holder = mappingHolding(block);
  std::free(block);
  EXPECT_NE(holder.head.find("[heap]"), std::string::npos) << holder.head;
  // The heap's memory past the first 2 MB-aligned boundary is huge-page memory.
  const Mapping inner = mappingHolding(static_cast<char*>(block) + (3 << 20));
  EXPECT_NE(inner.flags.find(" hg"), std::string::npos) << inner.head << "\n" << inner.flags;
}

// The size of the huge pages backing the mapping that holds `p`, in kB ("AnonHugePages").
long hugePagesKbHolding(const void* p) {
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream fields(line);
    if (fields >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= at && at < hi;
      continue;
    }
    if (inside && line.rfind("AnonHugePages:", 0) == 0) return std::stol(line.substr(14));
  }
  return 0;
}

// Whether a huge page backs 2 MB of fresh memory asked for one: memory may be too fragmented.
bool kernelGivesHugePages() {
  constexpr std::size_t kHuge = 2 << 20;
  void* map = mmap(nullptr, 2 * kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (map == MAP_FAILED) return false;
  const auto aligned = (reinterpret_cast<std::uintptr_t>(map) + kHuge - 1) & ~(kHuge - 1);
  madvise(reinterpret_cast<void*>(aligned), kHuge, MADV_HUGEPAGE);
  std::memset(reinterpret_cast<void*>(aligned), 1, kHuge);
  const bool huge = hugePagesKbHolding(reinterpret_cast<void*>(aligned)) > 0;
  munmap(map, 2 * kHuge);
  return huge;
}

long minorFaults() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

TEST(Heap, FreshBlocksStartOnHugePagesWhereverTheKernelPutTheHeap) {
  if (const std::string why = whyNoHugePageHeap(); !why.empty()) GTEST_SKIP() << why;
  // The worst place for the heap to begin, which the kernel's randomisation picks as well as
  // any other: just past a 2 MB boundary, so that nearly 2 MB lie below the next one. The
  // heap's free top is used up first, so that its next blocks come from past that break.
  void* volatile rest = std::malloc(mallinfo2().keepcost - 64);
  const auto now = reinterpret_cast<std::uintptr_t>(sbrk(0));
  constexpr std::uintptr_t kHuge = 2 << 20;
  ASSERT_NE(sbrk(static_cast<intptr_t>(((now + kHuge - 1) & ~(kHuge - 1)) + 4096 - now)),
            reinterpret_cast<void*>(-1));
  setUpHeap();
  // 1 MB of fresh memory, first touched: 256 faults on small pages, one on a huge page.
  constexpr std::size_t kBytes = 1 << 20;
  char* block = static_cast<char*>(std::malloc(kBytes));
  ASSERT_NE(block, nullptr);
  const long before = minorFaults();
  std::memset(block, 1, kBytes);
  const long faults = minorFaults() - before;
  std::free(block);
  std::free(rest);
  if (faults > 8 && !kernelGivesHugePages()) GTEST_SKIP() << "the kernel has no huge page to give";
  EXPECT_LE(faults, 8) << "faults on touching 1 MB of fresh heap";
}

}  // namespace
}  // namespace formsim::cli
