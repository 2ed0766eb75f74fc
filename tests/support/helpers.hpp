#pragma once
// Shared test helpers: random points, finite differences, and mesh checks that do not
// trust the mesher.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "reef/attr/random.hpp"
#include "reef/math.hpp"
#include "reef/mesh/mesh.hpp"
#include "reef/mesh/mesh_check.hpp"
#include "reef/tree.hpp"
#include "support/paths.hpp"

namespace reef::test {

inline vec3 random_point(Pcg32& rng, const Box& box) {
  return {rng.uniform(box.lo.x, box.hi.x), rng.uniform(box.lo.y, box.hi.y), rng.uniform(box.lo.z, box.hi.z)};
}

// Central differences of a scalar field.
inline vec3 numeric_gradient(const std::function<double(vec3)>& f, vec3 p, double h = 1e-6) {
  return {(f(p + vec3(h, 0, 0)) - f(p - vec3(h, 0, 0))) / (2 * h), (f(p + vec3(0, h, 0)) - f(p - vec3(0, h, 0))) / (2 * h),
          (f(p + vec3(0, 0, h)) - f(p - vec3(0, 0, h))) / (2 * h)};
}

// Every edge once in each direction, no non-manifold vertex, one piece, outward.
inline ::testing::AssertionResult is_closed_manifold(const Mesh& mesh, std::size_t components = 1) {
  const TopologyCheck c = check_topology(mesh.positions.size(), mesh.triangles, true);
  if (!c.manifold() || !c.oriented()) return ::testing::AssertionFailure() << c.describe();
  if (c.components != components)
    return ::testing::AssertionFailure() << c.components << " components, expected " << components;
  if (signed_volume(mesh) <= 0) return ::testing::AssertionFailure() << "faces wind inward";
  return ::testing::AssertionSuccess();
}

// A tree of one node, the root.
inline Tree single(NodeData data) {
  Tree t;
  Node n;
  n.data = std::move(data);
  t.set_root(t.add(std::move(n)));
  t.finalise();
  return t;
}

inline std::string source_dir() { return REEF_SOURCE_DIR; }
inline std::string binary_dir() { return REEF_BINARY_DIR; }

}  // namespace reef::test
