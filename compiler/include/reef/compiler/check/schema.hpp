#pragma once
// The JSON Schema the code builds from its own fragments (compiler/src/schema/spec_schema.cpp)
// is the one description of the spec's shape: this validator reads it, so the checks cannot
// drift from it. schema/reef.schema.json is its printout for editors and ajv; a test
// fails when the two differ.
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "reef/compiler/source/diagnostic.hpp"
#include "reef/compiler/source/document.hpp"

namespace reef::compiler {

// The schema's text, as `reefc schema` prints it and schema/reef.schema.json holds it;
// built once (thread-safe) on first use.
std::string_view schema_text();
const nlohmann::json& schema_json();

// Checks `doc` against the schema: reports every violation, and fills in the schema's
// defaults for absent keys (marked is_default). True when valid.
bool validate_against_schema(Value& doc, Diagnostics& diagnostics);

// The walk over the schema that the validator, the timeline's pointers and the defaults
// share: the schema a `$ref` names (the schema itself when it has none), whether a value
// is of a JSON Schema type ("object", "integer", ...), and a default as a document value
// at `pos` (marked is_default).
const nlohmann::json& resolve_ref(const nlohmann::json& schema);
bool type_matches(const Value& v, std::string_view type);
Value default_value(const nlohmann::json& value, Position pos);
// The schemas that apply to `v` under `schema`: it ($ref resolved) and the `then` of every
// `if` on the node's kind that holds, with `oneOf` narrowed to the first branch whose type
// fits (the timeline's pointers and the editor's hover and completion walk with it).
std::vector<const nlohmann::json*> applicable_schemas(const nlohmann::json& schema, const Value& v);

// Keywords the validator implements; a test checks the schema uses no others.
bool is_supported_keyword(std::string_view keyword);

}  // namespace reef::compiler
