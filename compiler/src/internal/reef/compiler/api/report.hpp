#pragma once
// The mesh report of `reefc compile`: one JSON object per meshed item (--json prints them
// in the summary), and the same as one text line per item (--report).
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "reef/compiler/compile.hpp"

namespace reef::compiler {

// The item's mesh (`mesh`: where the item is), its fidelity and timings, and how many of its
// features it keeps.
nlohmann::ordered_json item_report(const ItemMesh& m, const Mesh& mesh, const CompiledSpec& spec);
// What a run wrote and at which quality: the keys that `reefc compile --json` and the
// timeline's --json share, added to `summary` in that order.
void add_output(nlohmann::ordered_json& summary, const std::string& output, QualityPreset preset);
// A line per item of the summary's "items".
void print_text_report(const nlohmann::ordered_json& summary, std::ostream& err);

}  // namespace reef::compiler
