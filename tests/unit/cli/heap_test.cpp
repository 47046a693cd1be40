// The command line's heap: blocks of a run come from a heap that transparent huge pages back.
#include "cli/heap.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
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

TEST(Heap, ARunsBlocksComeFromAHeapBackedByHugePages) {
  std::ifstream thp("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(thp, modes);
  if (modes.empty() || modes.find("[never]") != std::string::npos)
    GTEST_SKIP() << "this kernel offers no transparent huge pages";
  if (kSanitizerAllocator) GTEST_SKIP() << "a sanitizer's allocator does not use the heap";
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

}  // namespace
}  // namespace formsim::cli
