#pragma once
// What reefc lsp answers about one spec's text, as LSP JSON: its diagnostics (the pipeline
// `reefc validate` runs), hover text and completions from the schema, and where a name
// used in `contact` is defined. Positions are LSP's: lines and UTF-16 units from 0.
#include <string>

#include <nlohmann/json.hpp>

namespace reef::compiler::lsp {

struct TextPosition {
  int line = 0;
  int character = 0;
};

// `name` is the file's path, as diagnostics name it (a .json name reads the text as strict JSON).
nlohmann::json diagnostics_of(const std::string& text, const std::string& name);
// A Hover, or null where the cursor is on no key or value the schema describes.
nlohmann::json hover_at(const std::string& text, const std::string& name, TextPosition at);
// A CompletionList: the keys the schema allows at the cursor's pointer (less those present),
// or the values it allows there (enum values, kinds, the scene items' names in a contact).
nlohmann::json completion_at(const std::string& text, const std::string& name, TextPosition at);
// A Location in `uri`, or null.
nlohmann::json definition_at(const std::string& text, const std::string& name, const std::string& uri, TextPosition at);

}  // namespace reef::compiler::lsp
