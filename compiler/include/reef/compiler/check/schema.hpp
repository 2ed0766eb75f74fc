#pragma once
// The JSON Schema in schema/reef.schema.json is the one description of the spec's shape:
// this validator reads it (embedded at build time), so the checks cannot drift from it.
#include <string_view>

#include <nlohmann/json.hpp>

#include "reef/compiler/source/diagnostic.hpp"
#include "reef/compiler/source/document.hpp"

namespace reef::compiler {

// The schema's text, as committed in schema/reef.schema.json.
std::string_view schema_text();
const nlohmann::json& schema_json();

// Checks `doc` against the schema: reports every violation, and fills in the schema's
// defaults for absent keys (marked is_default). True when valid.
bool validate_against_schema(Value& doc, Diagnostics& diagnostics);

// A JSON value (a schema default) as a document value at `pos`, marked is_default.
Value value_from_json(const nlohmann::json& j, Position pos);

// Keywords the validator implements; a test checks the schema uses no others.
bool is_supported_keyword(std::string_view keyword);

}  // namespace reef::compiler
