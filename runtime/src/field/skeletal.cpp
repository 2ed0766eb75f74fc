#include "reef/field/skeletal.hpp"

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

}  // namespace reef
