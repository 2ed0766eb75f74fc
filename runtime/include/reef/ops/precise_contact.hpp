#pragma once
#include <span>

#include "reef/kind.hpp"
#include "reef/ops/combined.hpp"

namespace reef {

// Precise contact after Cani-Gascuel (1993): each child deforms as f_i' = f_i + sum over
// the others of g(f_j), and the deformed children join as a union. Inside another object
// (f_j >= T) g = T - f_j, so both surfaces meet on f_i = f_j with no gap and no overlap;
// in the band T - w < f_j < T around it g is a bulge w x (1 - x)^2, x = (T - f_j) / w,
// which meets the compression with the same slope (C1) and fades to 0 with zero slope.
struct PreciseContact {
  static constexpr KindInfo info{"precise_contact", 38, KindRole::combiner};
  static constexpr std::string_view description =
      "Precise contact (Cani-Gascuel): the children press together along a contact surface, with no gap and no overlap, and bulge around it.";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "band", .type = ParamType::number, .description = "Width of the bulging propagation band, in field units.", .low = ParamLimit{0, true}, .high = ParamLimit{0.5}, .fallback = ParamDefault::of(0.2)},
  });
  static constexpr std::size_t min_children = 2;
  static constexpr AttributeRule attributes = AttributeRule::winner;
  double band = 0.2;  // w: the propagation band's width, in field units (0 < w <= T)
  // Only child 0, deformed by the others: one scene item pressed by its partners, so
  // that each item keeps its own mesh (a spec's top-level `contact`).
  bool deform_first = false;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
PreciseContact build(std::type_identity<PreciseContact>, ParamReader& in);

// g and dg/df_j for the other object's field value a.
struct ContactTerm {
  double value;
  double derivative;
};
ContactTerm contact_term(const PreciseContact& op, double a);

// The winner is the deformed child that holds the point. For double and FieldSample.
template <FieldValue S>
Combined<S> combine(const PreciseContact& op, std::span<const S> children);

Box combined_bounds(const PreciseContact& op, std::span<const Box> children);
// Not claimed: a pressed child (deform_first) is deformed by its partners even where it is zero.
constexpr bool ignores_zero_children(const PreciseContact&) { return false; }
ChildSizing child_sizing(const PreciseContact& op, std::size_t child);
void write_params(const PreciseContact& op, ParamWriter& out);

}  // namespace reef
