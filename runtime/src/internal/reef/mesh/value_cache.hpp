#pragma once
// Mesh_3 asks for the same points again and again: each circumcentre ends four dual
// segments, and a facet is searched again whenever its cells change. About 40% of its
// queries repeat, and a direct-mapped cache of recent values answers them.
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "reef/math.hpp"

namespace reef {

class ValueCache {
 public:
  // 2^bits slots; 0 turns the cache off.
  explicit ValueCache(int bits) : mask_(bits > 0 ? (std::size_t(1) << bits) - 1 : 0), slots_(bits > 0 ? mask_ + 1 : 0) {}

  // The value stored for exactly p, or compute(p), remembered.
  template <typename F>
  double get(vec3 p, F&& compute) {
    if (slots_.empty()) return compute(p);
    Slot& s = slots_[slot_of(p)];
    if (s.x == p.x && s.y == p.y && s.z == p.z) return s.value;
    s = {p.x, p.y, p.z, compute(p)};
    return s.value;
  }

 private:
  // 32 bytes, two to a cache line. An empty slot's x is NaN, which equals no point.
  struct Slot {
    double x = std::numeric_limits<double>::quiet_NaN(), y = 0, z = 0, value = 0;
  };
  std::size_t slot_of(vec3 p) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (double c : {p.x, p.y, p.z}) {
      std::uint64_t bits;
      std::memcpy(&bits, &c, sizeof bits);
      h = (h ^ bits) * 0xff51afd7ed558ccdull;
      h ^= h >> 29;
    }
    return static_cast<std::size_t>(h) & mask_;
  }
  std::size_t mask_;
  std::vector<Slot> slots_;
};

}  // namespace reef
