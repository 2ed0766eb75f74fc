#pragma once
// The mesh report of `reefc compile`: one JSON object per meshed item (--json prints them
// in the summary), and the same as one text line per item (--report).
#include <nlohmann/json.hpp>
#include <ostream>

#include "reef/compiler/compile.hpp"

namespace reef::compiler {

// The item's mesh, its fidelity and timings, and how many of its features it keeps.
nlohmann::ordered_json item_report(const ItemMesh& mesh, const CompiledSpec& spec);
// A line per item of the summary's "items".
void print_text_report(const nlohmann::ordered_json& summary, std::ostream& err);

}  // namespace reef::compiler
