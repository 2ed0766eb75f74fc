#pragma once
#include <algorithm>

#include "reef/kind.hpp"
#include "reef/ops/combined.hpp"

namespace reef {

// CSG on fields: union = max, intersection = min, difference A \ B = min(f_A, 2T - f_B).
// Each selects one child, whose attributes hold where it wins.
struct Union {
  static constexpr KindInfo info{"union", 34, KindRole::combiner};
  static constexpr std::string_view description =
      "CSG union: the largest field.";
  static constexpr auto params = no_params;
  static constexpr AttributeRule attributes = AttributeRule::winner;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Union build(std::type_identity<Union>, ParamReader& in);
struct Intersection {
  static constexpr KindInfo info{"intersection", 35, KindRole::combiner};
  static constexpr std::string_view description =
      "CSG intersection: the smallest field.";
  static constexpr auto params = no_params;
  static constexpr AttributeRule attributes = AttributeRule::winner;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Intersection build(std::type_identity<Intersection>, ParamReader& in);
struct Difference {
  static constexpr KindInfo info{"difference", 36, KindRole::combiner};
  static constexpr std::string_view description =
      "CSG difference: the first child minus all the others.";
  static constexpr auto params = no_params;
  static constexpr std::size_t min_children = 2;
  static constexpr AttributeRule attributes = AttributeRule::winner;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
Difference build(std::type_identity<Difference>, ParamReader& in);

// `children` calls its argument with each child's field and index (see each_of).
template <FieldValue S, ChildStream<S> Children>
Combined<S> combine(const Union&, Children&& children) {
  Combined<S> best;  // every field is >= 0: no child, or only zeros, is 0
  children([&](const S& c, std::size_t i) {
    if (value_of(c) > value_of(best.field)) best = {c, i};
  });
  return best;
}

template <FieldValue S, ChildStream<S> Children>
Combined<S> combine(const Intersection&, Children&& children) {
  Combined<S> best;
  children([&](const S& c, std::size_t i) {
    if (i == 0 || value_of(c) < value_of(best.field)) best = {c, i};
  });
  return best;
}

// children[0] minus the union of the others; the subtrahend is clamped to [0, 2T] so
// that a sum above 1 cannot push the result below 0.
template <FieldValue S, ChildStream<S> Children>
Combined<S> combine(const Difference&, Children&& children) {
  Combined<S> best;
  children([&](const S& c, std::size_t i) {
    if (i == 0) {
      best = {c, 0};
      return;
    }
    S cut{};
    value_of(cut) = 2.0 * kIso - std::min(value_of(c), 2.0 * kIso);
    if constexpr (kWithGradient<S>)
      if (c.value < 2.0 * kIso) cut.gradient = -c.gradient;
    if (value_of(cut) < value_of(best.field)) best = {cut, i};
  });
  return best;
}

template <FieldValue S, typename Op>
  requires std::same_as<Op, Union> || std::same_as<Op, Intersection> || std::same_as<Op, Difference>
Combined<S> combine(const Op& op, std::span<const S> children) {
  return combine<S>(op, each_of(children));
}

// Whether a child's zero leaves the value as it is, so a grid may leave it out: the
// union's maximum, yes; an intersection's zero is its minimum; a difference's zero
// subtrahend still caps the result at 2T.
constexpr bool ignores_zero_children(const Union&) { return true; }
constexpr bool ignores_zero_children(const Intersection&) { return false; }
constexpr bool ignores_zero_children(const Difference&) { return false; }

Box combined_bounds(const Union& op, std::span<const Box> children);
ChildSizing child_sizing(const Union& op, std::size_t child);
void write_params(const Union& op, ParamWriter& out);
Box combined_bounds(const Intersection& op, std::span<const Box> children);
ChildSizing child_sizing(const Intersection& op, std::size_t child);
void write_params(const Intersection& op, ParamWriter& out);
Box combined_bounds(const Difference& op, std::span<const Box> children);
ChildSizing child_sizing(const Difference& op, std::size_t child);
void write_params(const Difference& op, ParamWriter& out);

}  // namespace reef
