#include "reef/compiler/lsp/locate.hpp"

#include <functional>

#include "reef/compiler/check/schema.hpp"

namespace reef::compiler::lsp {

using nlohmann::json;

namespace {

// Calls `f` with every value's path, its member (null for a list item or the document) and
// the value, parents first; stops at the first `f` that returns true.
using Visitor = std::function<bool(const std::vector<std::string>&, const Member*, const Value&)>;
bool visit(const Value& v, std::vector<std::string>& path, const Member* member, const Visitor& f) {
  if (f(path, member, v)) return true;
  if (v.type == Value::Type::mapping)
    for (const Member& m : v.members) {
      path.push_back(m.key);
      const bool done = visit(m.value, path, &m, f);
      path.pop_back();
      if (done) return true;
    }
  if (v.type == Value::Type::sequence)
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      path.push_back(std::to_string(i));
      const bool done = visit(v.items[i], path, nullptr, f);
      path.pop_back();
      if (done) return true;
    }
  return false;
}

bool visit(const Value& doc, const Visitor& f) {
  std::vector<std::string> path;
  return visit(doc, path, nullptr, f);
}

// The token that starts at `start`, if `at` is on it.
std::optional<int> token_under(const SourceLines& lines, Position start, Position at) {
  if (start.line != at.line || start.line < 1 || at.column < start.column) return std::nullopt;
  const std::optional<std::string_view> line = lines.line(start.line);
  if (!line) return std::nullopt;
  const int end = token_end_column(*line, start.column);
  if (end == start.column || at.column > end) return std::nullopt;
  return end;
}

const Value& null_value() {
  static const Value v;
  return v;
}

void take_paper(const json& s, std::string& paper) {
  if (s.contains("x-paper")) paper = s["x-paper"].get<std::string>();
}

}  // namespace

std::string pointer_of(const std::vector<std::string>& path) {
  std::string out;
  for (const std::string& seg : path) out = pointer_append(out, seg);
  return out;
}

std::optional<Spot> spot_at(const Value& doc, const SourceLines& lines, Position at) {
  std::optional<Spot> out;
  visit(doc, [&](const std::vector<std::string>& path, const Member* m, const Value& v) {
    if (m)
      if (const auto end = token_under(lines, m->key_position, at)) {
        out = Spot{path, true, &v, m->key_position, *end};
        return true;
      }
    if (!v.is_written_scalar()) return false;
    if (m && v.type == Value::Type::null && v.position.line == m->key_position.line &&
        v.position.column == m->key_position.column)
      return false;  // "key:" with nothing after it: the null has the key's place
    if (const auto end = token_under(lines, v.position, at)) {
      out = Spot{path, false, &v, v.position, *end};
      return true;
    }
    return false;
  });
  return out;
}

std::optional<std::vector<std::string>> mapping_with_key(const Value& doc, const std::string& key) {
  std::optional<std::vector<std::string>> out;
  visit(doc, [&](const std::vector<std::string>& path, const Member*, const Value& v) {
    if (v.type != Value::Type::mapping || !v.find(key)) return false;
    out = path;
    return true;
  });
  return out;
}

std::optional<std::vector<std::string>> scalar_path(const Value& doc, const std::string& text) {
  std::optional<std::vector<std::string>> out;
  visit(doc, [&](const std::vector<std::string>& path, const Member*, const Value& v) {
    if (v.type != Value::Type::string || v.text != text) return false;
    out = path;
    return true;
  });
  return out;
}

const Value* value_at(const Value& doc, const std::vector<std::string>& path) {
  const Value* v = &doc;
  for (const std::string& seg : path) {
    if (v->type == Value::Type::mapping) {
      v = v->find(seg);
    } else if (v->type == Value::Type::sequence) {
      std::size_t i = 0;
      for (char c : seg) i = c >= '0' && c <= '9' ? i * 10 + static_cast<std::size_t>(c - '0') : v->items.size();
      v = seg.empty() || i >= v->items.size() ? nullptr : &v->items[i];
    } else {
      v = nullptr;
    }
    if (!v) return nullptr;
  }
  return v;
}

SchemaAt schema_at(const Value& doc, const std::vector<std::string>& path) {
  SchemaAt out;
  const Value* v = &doc;
  const json* s = &schema_json();
  for (const std::string& seg : path) {
    const json* child = nullptr;
    for (const json* x : applicable_schemas(*s, v ? *v : null_value())) {
      take_paper(*x, out.paper);
      if (x->contains("properties") && (*x)["properties"].contains(seg)) child = &(*x)["properties"][seg];
      else if (!child && x->contains("items") && (*x)["items"].is_object() && !seg.empty() &&
               seg.find_first_not_of("0123456789") == std::string::npos)
        child = &(*x)["items"];
    }
    if (!child) return out;
    take_paper(*child, out.paper);
    if (v) {
      std::vector<std::string> one{seg};
      v = value_at(*v, one);
    }
    s = child;
    out.property = child;
  }
  out.found = true;
  out.schemas = applicable_schemas(*s, v ? *v : null_value());
  for (const json* x : out.schemas) take_paper(*x, out.paper);
  return out;
}

}  // namespace reef::compiler::lsp
