#pragma once
// The readable spec reference, generated from the JSON Schema's own descriptions (the
// schema the code builds, which schema/reef.schema.json holds), so it cannot drift from
// what the validator enforces. Committed as schema/REFERENCE.md; a test fails when it is stale.
#include <string>

namespace reef::compiler {

// The reference as GitHub Markdown: a section per top-level key and per node kind
// (primitives, operators, warps, creatures) and per common type, each with a table of its
// fields (name, type with ranges and enums, default, description); nested objects get
// sub-tables. It depends on the schema alone: byte-identical on every run.
std::string schema_reference_markdown();

}  // namespace reef::compiler
