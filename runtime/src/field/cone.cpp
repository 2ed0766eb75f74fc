#include "reef/field/cone.hpp"

#include <cmath>
#include "reef/field/skeletal.hpp"
#include "reef/format.hpp"

namespace reef {

double Cone::effective_support() const {
  if (support > 0.0) return support;
  return std::max(radius_a, radius_b) / kernel_iso_fraction(kernel);
}

namespace {
vec3 unit_or(vec3 v, vec3 fallback) {
  const double len = glm::length(v);
  return len > 1e-300 ? v / len : fallback;
}
vec3 any_perpendicular(vec3 u) {
  const vec3 t = std::abs(u.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0);
  return glm::normalize(glm::cross(u, t));
}

// Regions follow the well-known round-cone distance (end sphere b, end sphere a, side).
// Without Gradient the direction is left zero: the mesher asks for values only.
template <bool Gradient>
Distance cone_distance(const Cone& prim, vec3 p) {
  const vec3 ba = prim.b - prim.a;
  const double l2 = glm::dot(ba, ba);
  const double rr = prim.radius_a - prim.radius_b;
  const double a2 = l2 - rr * rr;
  const vec3 pa = p - prim.a;
  auto direction = [](auto&& f) { return Gradient ? f() : vec3(0.0); };
  if (a2 <= 0.0) {
    // One end sphere holds the other: the hull is the larger sphere.
    const bool use_a = prim.radius_a >= prim.radius_b;
    const vec3 c = use_a ? prim.a : prim.b;
    const double r = use_a ? prim.radius_a : prim.radius_b;
    return {glm::length(p - c) - r, direction([&] { return unit_or(p - c, vec3(0, 1, 0)); })};
  }
  const double y = glm::dot(pa, ba);
  const double z = y - l2;
  const vec3 radial = pa * l2 - ba * y;
  const double x2 = glm::dot(radial, radial);
  const double y2 = y * y * l2;
  const double z2 = z * z * l2;
  const double k = (rr > 0 ? 1.0 : rr < 0 ? -1.0 : 0.0) * rr * rr * x2;
  const double sz = z > 0 ? 1.0 : z < 0 ? -1.0 : 0.0;
  const double sy = y > 0 ? 1.0 : y < 0 ? -1.0 : 0.0;
  if (sz * a2 * z2 > k)
    return {glm::length(p - prim.b) - prim.radius_b, direction([&] { return unit_or(p - prim.b, ba / std::sqrt(l2)); })};
  if (sy * a2 * y2 < k)
    return {glm::length(p - prim.a) - prim.radius_a, direction([&] { return unit_or(p - prim.a, -ba / std::sqrt(l2)); })};
  const double len = std::sqrt(l2);
  const double cos_a = std::sqrt(a2) / len;
  const double sin_a = rr / len;
  const double rho = std::sqrt(x2) / l2;
  const double t = y / len;
  return {rho * cos_a + t * sin_a - prim.radius_a, direction([&] {
            const vec3 axis = ba / len;
            return cos_a * unit_or(radial, any_perpendicular(axis)) + sin_a * axis;
          })};
}

}  // namespace

Distance round_cone_distance(const Cone& prim, vec3 p) { return cone_distance<true>(prim, p); }

FieldSample sample(const Cone& prim, vec3 p) {
  const double support = prim.effective_support();
  const Distance dist = round_cone_distance(prim, p);
  const double offset = dist.value + kernel_iso_fraction(prim.kernel) * support;
  if (offset <= 0.0) return {1.0, vec3(0.0)};
  const double inv_r2 = 1.0 / (support * support);
  const KernelValue k = kernel_at(prim.kernel, offset * offset * inv_r2);
  return {k.value, (2.0 * k.derivative * offset * inv_r2) * dist.gradient};
}

double value(const Cone& prim, vec3 p) {
  const double support = prim.effective_support();
  const double offset = cone_distance<false>(prim, p).value + kernel_iso_fraction(prim.kernel) * support;
  if (offset <= 0.0) return 1.0;
  const double inv_r2 = 1.0 / (support * support);
  return kernel_value(prim.kernel, offset * offset * inv_r2);
}

double axis_parameter(const Cone& prim, vec3 p) { return along_axis(prim.a, prim.b, p); }

Box bounds(const Cone& prim) {
  const double reach = (1.0 - kernel_iso_fraction(prim.kernel)) * prim.effective_support();
  Box box = Box::around(prim.a, prim.radius_a + reach);
  box.expand(Box::around(prim.b, prim.radius_b + reach));
  return box;
}

// Pieces along the cone, each with its own radius, so a tip is fine and a base coarse.
void sizing_hint(const Cone& prim, std::vector<SizingPiece>& out) {
  const int pieces = 4;
  for (int i = 0; i < pieces; ++i) {
    const double t0 = double(i) / pieces, t1 = double(i + 1) / pieces;
    const vec3 a = prim.a + t0 * (prim.b - prim.a), b = prim.a + t1 * (prim.b - prim.a);
    const double ra = prim.radius_a + t0 * (prim.radius_b - prim.radius_a);
    const double rb = prim.radius_a + t1 * (prim.radius_b - prim.radius_a);
    Box box = Box::around(a, ra);
    box.expand(Box::around(b, rb));
    out.push_back({box, std::min(ra, rb)});
  }
}

void write_params(const Cone& prim, ParamWriter& out) {
  out.vector("a", prim.a);
  out.vector("b", prim.b);
  out.number("radius_a", prim.radius_a);
  out.number("radius_b", prim.radius_b);
  out.name("kernel", kernel_name(prim.kernel));
  out.number("support", prim.effective_support());
}

Cone build(std::type_identity<Cone>, ParamReader& in) {
  Cone c{in.vector("a"), in.vector("b"), in.number("radius_a"), in.number("radius_b"), read_kernel(in), in.number("support")};
  if (glm::length(c.b - c.a) <= std::abs(c.radius_a - c.radius_b))
    in.error("b", ParamError::semantic,
             "the cone's end spheres lie one inside the other: its length must exceed the difference of its radii");
  if (c.support > 0 && c.support * kernel_iso_fraction(c.kernel) < std::max(c.radius_a, c.radius_b)) {
    // Rounded up, so that the number printed is itself enough.
    const double needed = std::max(c.radius_a, c.radius_b) / kernel_iso_fraction(c.kernel);
    const double step = std::pow(10.0, std::floor(std::log10(needed)) - 3);
    in.error("support", ParamError::semantic,
             "found support " + format_number(c.support) + ", too small for the cone's radii: expected at least " +
                 format_number(std::ceil(needed / step) * step) + " (the larger radius " +
                 format_number(std::max(c.radius_a, c.radius_b)) + " / " + format_number(kernel_iso_fraction(c.kernel)) + ")");
  }
  return c;
}

}  // namespace reef
