#include "reef/mesh/heap.hpp"

#include <cstddef>  // defines __GLIBC__ where it is glibc

#if defined(__GLIBC__) && defined(__linux__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#endif

namespace reef {

#if defined(__GLIBC__) && defined(__linux__)
void prepare_heap_for_meshing() {
  constexpr int kPad = 256 << 20;      // address space only: pages count once touched
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest: big blocks come from the heap and are reused
  mallopt(M_TRIM_THRESHOLD, 2 * kPad);
  mallopt(M_TOP_PAD, kPad);
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  void* volatile probe = std::malloc(1 << 20);  // grows the heap by the pad now (volatile: kept)
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  std::free(probe);
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  const std::uintptr_t lo = (before + kHuge - 1) & ~(kHuge - 1), hi = after & ~(kHuge - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);  // a hint: failure is harmless
}
#else
void prepare_heap_for_meshing() {}
#endif

}  // namespace reef
