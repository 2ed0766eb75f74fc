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

}  // namespace reef
