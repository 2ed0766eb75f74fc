#pragma once
// Where an editor's cursor is in a spec: the key or scalar under it with its JSON pointer,
// and what the schema says is there (reefc lsp's hover, completion and definition).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reef/compiler/source/document.hpp"
#include "reef/compiler/source/excerpt.hpp"

namespace reef::compiler::lsp {

struct Spot {
  std::vector<std::string> path;  // the pointer's segments
  bool key = false;               // a key (else a scalar value)
  const Value* value = nullptr;   // the value there (a key's value)
  Position start;                 // the token under the cursor, byte columns from 1
  int end_column = 0;             // just past it
};
std::string pointer_of(const std::vector<std::string>& path);

// The key or scalar written at `at` (byte line and column from 1; the column just past a
// token still counts as on it); nullopt between tokens.
std::optional<Spot> spot_at(const Value& doc, const SourceLines& lines, Position at);
// The path of the mapping that has the key `key`, or of the string scalar `text`.
std::optional<std::vector<std::string>> mapping_with_key(const Value& doc, const std::string& key);
std::optional<std::vector<std::string>> scalar_path(const Value& doc, const std::string& text);
// The value at a path, null when the document has none there.
const Value* value_at(const Value& doc, const std::vector<std::string>& path);

struct SchemaAt {
  bool found = false;                          // the schema describes the path
  const nlohmann::json* property = nullptr;    // the schema as its parent names it (with its own words)
  std::vector<const nlohmann::json*> schemas;  // the schemas that apply there, for the value written
  std::string paper;                           // the paper's section: its own, or its nearest group's
};
// The schema at a path of `doc` (each node's kind chooses its definition on the way).
SchemaAt schema_at(const Value& doc, const std::vector<std::string>& path);

}  // namespace reef::compiler::lsp
