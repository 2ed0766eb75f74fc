#pragma once
// What a node kind says about itself, beside its code: every type in the tree's kind list
// carries `static constexpr KindInfo info`, and the concepts below are checked for each
// (reef/tree.hpp), so a kind that lacks a piece does not compile.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "reef/math.hpp"

namespace reef {

enum class KindRole : std::uint8_t {
  primitive,  // a leaf: a field of its own
  combiner,   // combines its children's fields (blends, CSG, contact)
  warp,       // one child, seen through a map of space
};

struct KindInfo {
  std::string_view name;  // the spec's and the dump's name
  std::uint16_t id;       // fixed, so saved trees keep their meaning: never renumber
  KindRole role;
};

// A combiner's support from its children's: where any, every or the first is non-zero.
inline Box union_of(std::span<const Box> children) {
  Box b;
  for (const Box& c : children) b.expand(c);
  return b;
}
inline Box common_of(std::span<const Box> children) {
  if (children.empty()) return {};
  Box b = children[0];
  for (const Box& c : children) b = b.intersected(c);
  return b;
}
inline Box first_of(std::span<const Box> children) { return children.empty() ? Box{} : children[0]; }

// Whose attributes (colour, material) hold under a combiner: the child its combine
// selects, every child weighted by attribute_weight, or the members of the winning group
// weighted by their fields.
enum class AttributeRule : std::uint8_t { winner, weighted, winning_group };

// Where a primitive needs fine triangles: a box in the primitive's own space and the
// surface radius there. A primitive gives one or more.
struct SizingPiece {
  Box box;
  double radius;
};

// How the mesher's sizing treats a combiner's child i.
enum class ChildSizing : std::uint8_t {
  whole,     // all of the child's pieces count
  cut,       // taken away: its rim is a crease
  pressing,  // a partner: only its pieces that reach the pressed child count
};

// The dump's per-kind parameters, written through this so the runtime says what they are
// and the dump's writer (in the compiler) only says how each type is written.
class ParamWriter {
 public:
  virtual ~ParamWriter() = default;
  virtual void number(std::string_view key, double v) = 0;
  virtual void flag(std::string_view key, bool v) = 0;
  virtual void vector(std::string_view key, vec3 v) = 0;
  virtual void numbers(std::string_view key, std::span<const double> v) = 0;
  virtual void name(std::string_view key, std::string_view v) = 0;
  virtual void matrix_rows(std::string_view key, const mat4& m) = 0;  // the top three rows
  virtual void index_pairs(std::string_view key, std::span<const std::pair<std::uint32_t, std::uint32_t>> v) = 0;
  virtual void index_lists(std::string_view key, std::span<const std::vector<std::uint32_t>> v) = 0;
  // A nested object: its fields are written by the calls up to end_object.
  virtual void begin_object(std::string_view key) = 0;
  virtual void end_object() = 0;
};

}  // namespace reef
