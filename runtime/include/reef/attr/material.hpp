#pragma once
// A part's surface material: set on a subtree root, it covers the whole subtree (like a
// colour). Untagged parts take the export's own material (the wet skin).
#include <optional>
#include <string>

#include "reef/attr/colour.hpp"

namespace reef {

struct Material {
  std::string name;                      // the glTF material's name
  double transmission = 0.0;             // KHR_materials_transmission: 0 opaque, 1 all light passes through
  double thickness = 0.0;                // KHR_materials_volume, model units; 0: thin-walled (no volume)
  double ior = 1.5;                      // KHR_materials_ior; 1.5 is glTF's default and is not written
  std::optional<double> roughness;       // PBR roughness; unset: the export's roughness
  std::optional<Colour> attenuation_colour;     // sRGB, the colour white light turns to deep inside
  std::optional<double> attenuation_distance;   // model units; unset: no attenuation
  bool translucent() const { return transmission > 0.0; }
  bool operator==(const Material&) const = default;
};

}  // namespace reef
