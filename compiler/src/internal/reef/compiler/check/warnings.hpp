#pragma once
// Warnings: a valid spec that says something it does not mean. A value that changes
// nothing where it is written, and a scene item that cannot lie inside mesh.bounds.
#include "reef/compiler/lower/lower.hpp"
#include "reef/compiler/source/diagnostic.hpp"
#include "reef/compiler/source/document.hpp"

namespace reef::compiler {

// `doc` is the checked document (defaults filled), `spec` what it lowered to.
void warn_about(const Value& doc, const CompiledSpec& spec, Diagnostics& diagnostics);

}  // namespace reef::compiler
