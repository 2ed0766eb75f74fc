#include "reef/compiler/lsp/language.hpp"

#include <set>

#include "reef/compiler/check/describe.hpp"
#include "reef/compiler/check/schema.hpp"
#include "reef/compiler/compile.hpp"
#include "reef/compiler/lsp/locate.hpp"
#include "reef/compiler/source/excerpt.hpp"
#include "reef/compiler/source/reader.hpp"

namespace reef::compiler::lsp {

using nlohmann::json;

namespace {

// LSP's CompletionItemKind.
enum ItemKind : int { kClass = 7, kProperty = 10, kValue = 12, kReference = 18, kEnumMember = 20 };

// Stands for the word at the cursor while the text is read for completion.
constexpr const char* kPlaceholder = "reef_lsp_cursor_";

json position_json(const SourceLines& lines, int line, int column) {
  const std::string_view text = lines.line(line).value_or("");
  return {{"line", std::max(line - 1, 0)}, {"character", utf16_offset(text, column)}};
}

json range_json(const SourceLines& lines, Position start, int end_column) {
  return {{"start", position_json(lines, start.line, start.column)}, {"end", position_json(lines, start.line, end_column)}};
}

// What the caret of `reefc validate` marks: the key or scalar of a token diagnostic, else
// the one character at the column (none past the end of the line).
int end_column_of(const Diagnostic& d, std::string_view line) {
  if (d.token) return std::max(token_end_column(line, d.position.column), d.position.column);
  std::size_t end = static_cast<std::size_t>(d.position.column);  // the byte after the first, from 1
  if (end > line.size()) return d.position.column;
  while (end < line.size() && (static_cast<unsigned char>(line[end]) & 0xc0) == 0x80) ++end;
  return static_cast<int>(end) + 1;
}

json diagnostic_json(const Diagnostic& d, const SourceLines& lines) {
  json range = {{"start", {{"line", 0}, {"character", 0}}}, {"end", {{"line", 0}, {"character", 0}}}};
  if (d.position.line > 0 && d.position.column > 0) {
    const std::string_view line = lines.line(d.position.line).value_or("");
    range = range_json(lines, d.position, end_column_of(d, line));
  }
  return {{"range", range},
          {"severity", d.severity == Severity::error ? 1 : 2},
          {"code", std::string(code_text(d.code))},
          {"source", "reef"},
          {"message", diagnostic_body(d)}};
}

std::optional<Value> parse(const std::string& text, const std::string& name) {
  Diagnostics ignored;
  return read_document(text, name, ignored);
}

// The byte position of an LSP position, and the line's text; nullopt past the last line.
struct Cursor {
  Position at;
  std::string_view line;
};
std::optional<Cursor> cursor(const SourceLines& lines, TextPosition p) {
  if (p.line < 0 || p.line > lines.count()) return std::nullopt;
  // The line after the last: where a text that ends in a line break goes on.
  const std::string_view line = p.line == lines.count() ? std::string_view() : *lines.line(p.line + 1);
  return Cursor{{p.line + 1, byte_column_at_utf16(line, std::max(p.character, 0))}, line};
}

std::string text_of(const json& s, const char* key) {
  return s.contains(key) && s[key].is_string() ? s[key].get<std::string>() : std::string();
}

std::string shown_value(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string describe(const json& s) { return SchemaDescriber<json>(schema_json()).describe(s); }

// The words of a schema as its parent names it, else as its definition does.
std::string description(const json& property) {
  const std::string own = text_of(property, "description");
  return own.empty() ? text_of(resolve_ref(property), "description") : own;
}

std::string key_hover(const Value& doc, const std::vector<std::string>& path) {
  const SchemaAt at = schema_at(doc, path);
  if (!at.found || !at.property) return {};
  const json& prop = *at.property;
  std::string md = "**" + path.back() + "** (`" + pointer_of(path) + "`): " + describe(prop);
  if (const std::string d = description(prop); !d.empty()) md += "\n\n" + d;
  const json& resolved = resolve_ref(prop);
  const json* def = prop.contains("default") ? &prop["default"] : resolved.contains("default") ? &resolved["default"] : nullptr;
  if (def) md += "\n\nDefault: `" + shown_value(*def) + "`";
  if (!at.paper.empty()) md += "\n\nPaper: section " + at.paper;
  return md;
}

std::string kind_hover(const std::string& kind) {
  const json& defs = schema_json()["definitions"];
  if (!defs.contains(kind) || !defs[kind].contains("properties") || !defs[kind]["properties"].contains("kind")) return {};
  return "**" + kind + "**: a node kind\n\n" + text_of(defs[kind], "description");
}

// Where a spec names a scene item: a contact's two items and its firm one, and a bed's
// substrate (a scene item's `onto` that is a name; a scatter's is a node written inline).
bool names_an_item(const std::vector<std::string>& path) {
  if (path.size() == 3 && path[0] == "scene" && path[2] == "onto") return true;
  if (path.empty() || path[0] != "contact") return false;
  return (path.size() == 4 && path[2] == "between") || (path.size() == 3 && path[2] == "firm");
}

std::vector<const Value*> scene_names(const Value& doc) {
  std::vector<const Value*> out;
  if (const Value* scene = doc.find("scene"); scene && scene->type == Value::Type::sequence)
    for (const Value& item : scene->items)
      if (const Value* name = item.type == Value::Type::mapping ? item.find("name") : nullptr;
          name && name->type == Value::Type::string)
        out.push_back(name);
  return out;
}

struct Completions {
  json items = json::array();
  json range;
  std::set<std::string> seen;
  void add(const std::string& label, int kind, const std::string& detail, const std::string& doc, const std::string& text) {
    if (!seen.insert(label).second) return;
    json item = {{"label", label}, {"kind", kind}, {"textEdit", {{"range", range}, {"newText", text}}}};
    if (!detail.empty()) item["detail"] = detail;
    if (!doc.empty()) item["documentation"] = {{"kind", "markdown"}, {"value", doc}};
    items.push_back(std::move(item));
  }
};

// The keys the schemas allow in `mapping` that it does not have yet.
void add_keys(const std::vector<const json*>& schemas, const Value* mapping, bool colon_follows, Completions& out) {
  for (const json* s : schemas) {
    if (!s->contains("properties")) continue;
    for (const auto& [key, prop] : (*s)["properties"].items()) {
      if (key == kPlaceholder || (mapping && mapping->find(key))) continue;
      out.add(key, kProperty, describe(prop), description(prop), colon_follows ? key : key + ": ");
    }
  }
}

void add_values(const Value& doc, const std::vector<std::string>& path, const SchemaAt& at, Completions& out) {
  const json& defs = schema_json()["definitions"];
  for (const json* s : at.schemas) {
    if (s->contains("enum"))
      for (const json& v : (*s)["enum"]) {
        const std::string word = shown_value(v);
        const bool kind = !path.empty() && path.back() == "kind" && defs.contains(word);
        out.add(word, kind ? kClass : kEnumMember, "", kind ? text_of(defs[word], "description") : "", word);
      }
    if (s->contains("const") && !(path.size() > 0 && path.back() == "kind")) {
      const std::string word = shown_value((*s)["const"]);
      out.add(word, kEnumMember, "", "", word);
    }
    if (text_of(*s, "type") == "boolean")
      for (const char* word : {"true", "false"}) out.add(word, kValue, "", "", word);
    if (s->contains("properties")) add_keys({s}, nullptr, false, out);  // "- |" where an object goes
  }
  if (names_an_item(path))
    for (const Value* name : scene_names(doc))
      if (name->text != kPlaceholder) out.add(name->text, kReference, "a scene item", "", name->text);
}

bool word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// The text with line `line` (from 1) replaced.
std::string with_line(const std::string& text, int line, const std::string& replacement) {
  std::size_t begin = 0;
  for (int n = 1; n < line && begin != std::string::npos; ++n) {
    begin = text.find('\n', begin);
    if (begin != std::string::npos) ++begin;
  }
  if (begin == std::string::npos) return text + "\n" + replacement;
  std::size_t end = text.find('\n', begin);
  if (end == std::string::npos) end = text.size();
  if (end > begin && text[end - 1] == '\r') --end;
  return text.substr(0, begin) + replacement + text.substr(end);
}

}  // namespace

json diagnostics_of(const std::string& text, const std::string& name) {
  LoadedSpec loaded = load_spec_text(text, name);
  loaded.diagnostics.sort();
  const SourceLines lines(loaded.source);
  json out = json::array();
  for (const Diagnostic& d : loaded.diagnostics.list()) out.push_back(diagnostic_json(d, lines));
  return out;
}

json hover_at(const std::string& text, const std::string& name, TextPosition p) {
  const SourceLines lines(text);
  const std::optional<Cursor> c = cursor(lines, p);
  const std::optional<Value> doc = c ? parse(text, name) : std::nullopt;
  if (!doc) return nullptr;
  const std::optional<Spot> spot = spot_at(*doc, lines, c->at);
  if (!spot || spot->path.empty()) return nullptr;
  std::string md;
  if (!spot->key && spot->path.back() == "kind" && spot->value->type == Value::Type::string) md = kind_hover(spot->value->text);
  if (md.empty()) md = key_hover(*doc, spot->path);
  if (md.empty()) return nullptr;
  return {{"contents", {{"kind", "markdown"}, {"value", md}}}, {"range", range_json(lines, spot->start, spot->end_column)}};
}

json completion_at(const std::string& text, const std::string& /*name*/, TextPosition p) {
  const SourceLines lines(text);
  const std::optional<Cursor> c = cursor(lines, p);
  json none = {{"isIncomplete", false}, {"items", json::array()}};
  if (!c) return none;
  const std::string_view line = c->line;
  const std::size_t at = std::min(static_cast<std::size_t>(c->at.column - 1), line.size());
  std::size_t from = at, to = at;
  while (from > 0 && word_char(line[from - 1])) --from;
  while (to < line.size() && word_char(line[to])) ++to;
  const std::string before(line.substr(0, from)), after(line.substr(to));
  Completions out;
  out.range = range_json(lines, {c->at.line, static_cast<int>(from) + 1}, static_cast<int>(to) + 1);
  // The word read as a key, then as a value: the reader says where it lands, and the
  // schema there what may be written. Read as YAML whatever the file: a placeholder key
  // is no JSON.
  const std::string yaml_name = "completion.yaml";
  const bool colon_follows = !after.empty() && after.front() == ':';
  const std::string as_key = before + kPlaceholder + (colon_follows ? "" : ": 0") + after;
  if (const std::optional<Value> doc = parse(with_line(text, c->at.line, as_key), yaml_name))
    if (const auto parent = mapping_with_key(*doc, kPlaceholder))
      add_keys(schema_at(*doc, *parent).schemas, value_at(*doc, *parent), colon_follows, out);
  if (out.items.empty())
    if (const std::optional<Value> doc = parse(with_line(text, c->at.line, before + kPlaceholder + after), yaml_name))
      if (const auto path = scalar_path(*doc, kPlaceholder)) add_values(*doc, *path, schema_at(*doc, *path), out);
  return {{"isIncomplete", false}, {"items", out.items}};
}

json definition_at(const std::string& text, const std::string& name, const std::string& uri, TextPosition p) {
  const SourceLines lines(text);
  const std::optional<Cursor> c = cursor(lines, p);
  const std::optional<Value> doc = c ? parse(text, name) : std::nullopt;
  if (!doc) return nullptr;
  const std::optional<Spot> spot = spot_at(*doc, lines, c->at);
  if (!spot || spot->key || spot->value->type != Value::Type::string || !names_an_item(spot->path)) return nullptr;
  for (const Value* item_name : scene_names(*doc))
    if (item_name->text == spot->value->text) {
      const std::string_view line = lines.line(item_name->position.line).value_or("");
      return {{"uri", uri},
              {"range", range_json(lines, item_name->position, token_end_column(line, item_name->position.column))}};
    }
  return nullptr;
}

}  // namespace reef::compiler::lsp
