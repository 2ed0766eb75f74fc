#pragma once
// What every operator's combine works on and returns. A child's field is either its value
// alone (double: what the mesher asks) or its value with its gradient (FieldSample): each
// operator's arithmetic is written once, for both.
#include <concepts>
#include <cstddef>
#include <span>
#include <type_traits>

#include "reef/math.hpp"

namespace reef {

template <typename S>
concept FieldValue = std::same_as<S, double> || std::same_as<S, FieldSample>;

template <FieldValue S>
inline constexpr bool kWithGradient = std::is_same_v<S, FieldSample>;

// The combined field and the child that gives it (its attributes hold there): for the CSG
// operators and precise contact the selected child, for controlled blending the winning
// group, for the blends that mix every child 0.
template <FieldValue S>
struct Combined {
  S field{};
  std::size_t winner = 0;
};

inline double value_of(const double& v) { return v; }
inline double value_of(const FieldSample& s) { return s.value; }
inline double& value_of(double& v) { return v; }
inline double& value_of(FieldSample& s) { return s.value; }

// acc += c, value and gradient.
inline void add_to(double& acc, double c) { acc += c; }
inline void add_to(FieldSample& acc, const FieldSample& c) {
  acc.value += c.value;
  acc.gradient += c.gradient;
}

// acc's gradient += k grad c; nothing without gradients.
inline void add_gradient(double&, double, double) {}
inline void add_gradient(FieldSample& acc, double k, const FieldSample& c) { acc.gradient += k * c.gradient; }

// The streaming form's children: called with visit, it calls visit(child, index) for each
// child in order.
template <typename C, typename S>
concept ChildStream = FieldValue<S> && std::invocable<C&, void (*)(const S&, std::size_t)>;

// The streaming form's children: a callable that calls visit(child, index) for each child
// in order. This one walks a span, the form for children already evaluated.
template <FieldValue S>
auto each_of(std::span<const S> children) {
  return [children](auto&& visit) {
    for (std::size_t i = 0; i < children.size(); ++i) visit(children[i], i);
  };
}

}  // namespace reef
