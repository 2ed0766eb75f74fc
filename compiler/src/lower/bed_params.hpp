#pragma once
// The bed's parameters as typed values, each declared once (bed_params.cpp): its key,
// range, default and description give the reading here, the schema's fragment and so the
// reference. bed.cpp lowers these and names no key.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "reef/compiler/lower/spec_params.hpp"

namespace reef::compiler {

// One `vary` entry of a species: a value of its template and how each instance draws it.
struct BedVary {
  std::string field;  // a JSON pointer into the template
  std::optional<double> min, max;
  std::vector<const Value*> choose;  // one of these, instead of a range
  const Value* source = nullptr;
  std::string pointer;
  Origins origins;
};

enum class BedOrient { normal, upright };

struct BedSpecies {
  const Value* templ = nullptr;  // the node each instance copies: a creature or raw nodes
  std::string name;              // empty: the template's name, else its kind
  std::optional<double> count, density;
  std::array<double, 2> scale{};
  BedOrient orient{};
  double clearance{}, max_slope{}, press{}, seed{}, variants{};
  std::vector<BedVary> vary;
  const Value* source = nullptr;
  std::string pointer;
  Origins origins;
};

struct BedSpec {
  std::string onto;
  double seed{};
  std::vector<BedSpecies> species;
  Origins origins;
};

BedSpec read_bed(const Value& v, const std::string& ptr);

template <class S, class T>
const Origins::Written& bed_origin(const S& spec, const T& member) {
  return spec.origins.of(spec, member);
}

}  // namespace reef::compiler
