#pragma once
// The spec's top-level settings and a part's material as typed values, each parameter
// declared once (settings.cpp): its key, range, default and description give the reading
// here and the schema's fragment.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "reef/attr/material.hpp"
#include "reef/compiler/lower/spec_params.hpp"
#include "reef/compiler/source/diagnostic.hpp"
#include "reef/math.hpp"
#include "reef/mesh/mesh_tree.hpp"

namespace reef::compiler {

struct MeshSettings {
  QualityPreset quality{};
  std::optional<double> surface_error, facet_size, facet_angle;  // unset: the preset's
  std::size_t max_triangles{};
  std::optional<Box> bounds;
};

struct OutputSettings {
  bool transmission{};
  double roughness{};
};

struct Settings {
  std::string units;
  std::uint32_t seed{};
  MeshSettings mesh;
  OutputSettings output;
  Origins origins;  // where each member was written
};

// From a schema-filled spec; a bounds box empty on an axis is reported (and left unset).
Settings read_settings(const Value& spec, Diagnostics& diagnostics);
Material read_material(const Value& material);

// The schema's top-level properties declared here, in order (units, seed, mesh, output),
// and a material's.
schema::Json settings_properties();
schema::Json material_properties();

}  // namespace reef::compiler
