#include "reef/field/skeletal.hpp"

#include <algorithm>

namespace reef {

FieldSample skeletal_sample(Kernel kernel, double support, vec3 p, vec3 q) {
  const vec3 d = p - q;
  const double inv_r2 = 1.0 / (support * support);
  const KernelValue k = kernel_at(kernel, glm::dot(d, d) * inv_r2);
  return {k.value, (2.0 * k.derivative * inv_r2) * d};
}

double skeletal_value(Kernel kernel, double support, vec3 p, vec3 q) {
  const vec3 d = p - q;
  const double inv_r2 = 1.0 / (support * support);
  return kernel_value(kernel, glm::dot(d, d) * inv_r2);
}

void write_shape(const SkeletalShape& shape, ParamWriter& out) {
  out.begin_object("shape");
  out.name("kernel", kernel_name(shape.kernel));
  out.number("radius", shape.radius);
  out.number("support", shape.support());
  out.end_object();
}

void skeletal_sizing(const Box& skeleton, const SkeletalShape& shape, std::vector<SizingPiece>& out) {
  out.push_back({skeleton.grown(shape.radius), shape.radius});
}

double along_axis(vec3 a, vec3 b, vec3 p) {
  const vec3 ab = b - a;
  const double l2 = glm::dot(ab, ab);
  return l2 > 0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
}

}  // namespace reef
