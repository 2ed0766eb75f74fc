#include "reef/mesh/heap.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

namespace reef {
namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizerAllocator = true;  // it owns malloc: there is no glibc heap to tune
#else
constexpr bool kSanitizerAllocator = false;
#endif

// The flags of every [heap] mapping in /proc/self/smaps ("hg": huge pages advised), one
// line each; advice on part of the heap splits it into several mappings.
std::string heap_flags() {
  std::ifstream smaps("/proc/self/smaps");
  std::string out;
  bool in_heap = false;
  for (std::string line; std::getline(smaps, line);) {
    const std::string first = line.substr(0, line.find(' '));
    const bool header = first.find('-') != std::string::npos && first.find(':') == std::string::npos;  // "lo-hi perms ..."
    if (header) in_heap = line.find("[heap]") != std::string::npos;
    else if (in_heap && line.rfind("VmFlags:", 0) == 0)
      out += line + "\n";
  }
  return out;
}

// After it, the heap is one large region with huge pages advised, and memory still works.
TEST(Heap, PreparedHeapAsksForHugePages) {
#if !(defined(__GLIBC__) && defined(__linux__))
  GTEST_SKIP() << "glibc on Linux only";
#endif
  if (kSanitizerAllocator) GTEST_SKIP() << "a sanitizer's allocator";
  prepare_heap_for_meshing();
  const std::string flags = heap_flags();
  ASSERT_FALSE(flags.empty()) << "no [heap] mapping";
  EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
  // Blocks from small to larger than the old mmap threshold, written and freed.
  for (std::size_t size = 16; size <= (std::size_t(8) << 20); size *= 4) {
    auto* p = static_cast<unsigned char*>(std::malloc(size));
    ASSERT_NE(p, nullptr);
    p[0] = 1;
    p[size - 1] = 2;
    EXPECT_EQ(p[0] + p[size - 1], 3);
    std::free(p);
  }
}

}  // namespace
}  // namespace reef
