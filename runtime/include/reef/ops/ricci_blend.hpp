#pragma once
#include <cmath>

#include "reef/kind.hpp"
#include "reef/ops/combined.hpp"

namespace reef {

// Ricci's super-elliptic blend F = (sum f_i^n)^(1/n): n = 1 is the sum, large n tends
// to the union. A negative n is a smooth intersection (n -> -inf tends to the min): F is
// 0 wherever a child is 0, and the bounds are the children's common box.
struct RicciBlend {
  static constexpr KindInfo info{"ricci_blend", 33, KindRole::combiner};
  static constexpr std::string_view description =
      "Ricci's super-elliptic blend (sum f^n)^(1/n): 1 is the sum, large n the union.";
  static constexpr auto params = std::to_array<Param>({
      Param{.key = "exponent", .type = ParamType::number, .description = "Blend exponent n.", .low = ParamLimit{1}, .high = ParamLimit{64}, .fallback = ParamDefault::of(2.0)},
  });
  static constexpr AttributeRule attributes = AttributeRule::weighted;
  double exponent = 2.0;
};
// Built from a spec node (the checks its schema cannot make report through `in`).
RicciBlend build(std::type_identity<RicciBlend>, ParamReader& in);

template <FieldValue S, ChildStream<S> Children>
Combined<S> combine(const RicciBlend& op, Children&& children) {
  const double n = op.exponent;
  double total = 0.0;
  S weighted{};  // its gradient: sum f_i^(n-1) grad f_i
  bool empty = false;  // a smooth intersection is empty outside any child
  children([&](const S& c, std::size_t) {
    const double v = value_of(c);
    if (v <= 0.0) {
      empty = empty || n < 0.0;
      return;
    }
    const double pow_nm1 = std::pow(v, n - 1.0);
    total += pow_nm1 * v;
    add_gradient(weighted, pow_nm1, c);
  });
  if (empty || total <= 0.0) return {};
  const double f = std::pow(total, 1.0 / n);
  // grad F = F^(1-n) sum f_i^(n-1) grad f_i
  if constexpr (kWithGradient<S>) return {{f, (f / total) * weighted.gradient}, 0};
  else return {f, 0};
}
template <FieldValue S>
Combined<S> combine(const RicciBlend& op, std::span<const S> children) { return combine<S>(op, each_of(children)); }

double attribute_weight(const RicciBlend& op, const FieldSample& child);
// A zero child adds nothing, except to a smooth intersection, which it empties.
inline bool ignores_zero_children(const RicciBlend& op) { return op.exponent >= 0.0; }

Box combined_bounds(const RicciBlend& op, std::span<const Box> children);
ChildSizing child_sizing(const RicciBlend& op, std::size_t child);
void write_params(const RicciBlend& op, ParamWriter& out);

}  // namespace reef
