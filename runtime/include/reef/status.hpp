#pragma once
// Errors as values: a code and a message, never a stray exception across the API.
#include <cstdint>
#include <string>
#include <utility>

namespace reef {

enum class StatusCode : std::uint8_t {
  ok = 0,
  nothing_to_mesh,     // the field never reaches the iso value
  mesh_not_manifold,   // Mesh_3 produced facets that are not a closed 2-manifold
  mesh_not_oriented,
  mesh_self_intersecting,
  mesh_components,     // not the number of separate pieces the model expects
  triangle_budget,     // more triangles than allowed
  time_limit,          // the wall-clock budget ran out
  io_error,
  invalid_argument,
  outside_bounds,      // the surface reaches outside the box the spec declared
  cancelled,           // the caller's cancel flag was set: a newer input supersedes this work
};

struct Status {
  StatusCode code = StatusCode::ok;
  std::string message;
  bool ok() const { return code == StatusCode::ok; }
  static Status success() { return {}; }
  static Status error(StatusCode c, std::string m) { return {c, std::move(m)}; }
};

}  // namespace reef
