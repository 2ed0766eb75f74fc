#include "reef/compiler/dump/reference.hpp"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "reef/compiler/check/describe.hpp"
#include "reef/compiler/check/schema.hpp"

namespace reef::compiler {

namespace {

// The schema in its written order: schema_json() sorts keys, and the reference reads best
// in the order the fragments write them.
using Json = nlohmann::ordered_json;

std::string join(const std::vector<std::string>& parts, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) out += sep;
    out += parts[i];
  }
  return out;
}

// Whether a string must be quoted to read back as the same string in YAML flow style.
bool needs_quotes(const std::string& s) {
  if (s.empty() || s.front() == ' ' || s.back() == ' ') return true;
  if (std::string_view("#&*!|>'\"%@`{}[],:?-~").find(s.front()) != std::string_view::npos) return true;
  if (s.find(": ") != std::string::npos || s.find(" #") != std::string::npos) return true;
  if (s.find_first_of(",[]{}") != std::string::npos) return true;
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  static const std::set<std::string> words = {"true", "false", "yes", "no", "on", "off", "null", "y", "n"};
  if (words.count(lower)) return true;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end != nullptr && *end == '\0';
}

// A value as a spec would write it, in YAML flow style: [0, 0, 0], {}, wyvill, "#f5c9a6".
std::string flow(const Json& v) {
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    return needs_quotes(s) ? v.dump() : s;
  }
  if (v.is_number()) return schema_number(v);
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_null()) return "null";
  std::vector<std::string> parts;
  if (v.is_array()) {
    for (const Json& e : v) parts.push_back(flow(e));
    return "[" + join(parts, ", ") + "]";
  }
  for (const auto& [k, e] : v.items()) parts.push_back(k + ": " + flow(e));
  return "{" + join(parts, ", ") + "}";
}

std::string code(const std::string& s) {
  if (s.find('`') != std::string::npos) return "`` " + s + " ``";
  return "`" + s + "`";
}

// A '<' that could open an HTML tag ("<b", "</", "<!"), which Markdown would swallow.
bool opens_tag(const std::string& s, std::size_t i) {
  if (s[i] != '<' || i + 1 >= s.size()) return false;
  const char next = s[i + 1];
  return std::isalpha(static_cast<unsigned char>(next)) || next == '/' || next == '!' || next == '?';
}

// Text that reads as itself in Markdown: no raw HTML.
std::string paragraph(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) out += opens_tag(s, i) ? std::string("&lt;") : std::string(1, s[i]);
  return out;
}

// Text safe inside a table cell: no pipes (GitHub unescapes \| inside code spans too),
// no line breaks, no raw HTML.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : paragraph(s)) {
    if (c == '|') out += "\\|";
    else if (c == '\n' || c == '\r') out += ' ';
    else out += c;
  }
  return out;
}

// GitHub's heading anchors: lower case, punctuation dropped, spaces to hyphens.
std::string slug(const std::string& heading) {
  std::string out;
  for (char c : heading) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '_' || c == '-') out += static_cast<char>(std::tolower(u));
    else if (c == ' ') out += '-';
  }
  return out;
}

bool has_properties(const Json& s) { return s.is_object() && s.contains("properties") && s["properties"].is_object(); }

// An object whose fields the reference still has to list, under a heading of its path.
struct Pending {
  std::string path;
  const Json* schema;
};

std::string link_to(const std::map<std::string, std::string>& anchors, const std::string& text, const std::string& key) {
  const auto it = anchors.find(key);
  return "[" + text + "](#" + (it == anchors.end() ? std::string() : it->second) + ")";
}

// The describer's words with the reference's markup: values in code spans, definitions and
// sub-objects linked to their sections (and the sub-objects queued for a table of their own).
class Markdown : public SchemaDescriber<Json> {
 public:
  Markdown(const Json& root, const std::map<std::string, std::string>& anchors, std::vector<Pending>& pending)
      : SchemaDescriber<Json>(root), anchors_(anchors), pending_(pending) {}

 protected:
  std::string literal(const Json& v) const override { return code(v.is_string() ? v.get<std::string>() : flow(v)); }
  std::string name(const std::string& text, const std::string& definition) const override {
    return link_to(anchors_, text, "def:" + definition);
  }
  std::string object(const Json& s, const std::string& path, const std::string& words) const override {
    pending_.push_back({path, &s});
    return words + ", see " + link_to(anchors_, code(path), "obj:" + path);
  }

 private:
  const std::map<std::string, std::string>& anchors_;
  std::vector<Pending>& pending_;
};

class Reference {
 public:
  // `anchors` are the heading anchors a previous pass found, so that links can point
  // forward to headings not written yet.
  Reference(const Json& root, std::map<std::string, std::string> anchors)
      : root_(root), defs_(root.at("definitions")), anchors_(std::move(anchors)) {}

  std::string render();
  const std::map<std::string, std::string>& anchors() const { return found_; }

 private:
  using Keep = std::function<bool(const std::string&)>;

  void heading(int level, const std::string& text, const std::string& key);
  std::string link(const std::string& text, const std::string& key) const;
  std::string describe(const Json& s, const std::string& path, std::vector<Pending>& pending) const {
    return Markdown(root_, anchors_, pending).describe(s, false, path);
  }
  std::string description_of(const Json& s) const;
  std::string default_of(const Json& s, bool required) const;
  void fields_table(const Json& object, const std::string& path, const Keep& keep, std::vector<Pending>& pending);
  void sub_objects(const std::vector<Pending>& pending, int level);
  void top_level();
  void nodes();
  void common_types();

  const Json& root_;
  const Json& defs_;
  std::map<std::string, std::string> anchors_;  // key -> anchor, from the previous pass
  std::map<std::string, std::string> found_;    // key -> anchor, this pass
  std::map<std::string, int> slug_uses_;
  std::vector<std::string> kinds_;
  std::ostringstream out_;
};

void Reference::heading(int level, const std::string& text, const std::string& key) {
  std::string s = slug(text);
  // GitHub numbers repeated anchors in document order.
  if (const int n = slug_uses_[s]++; n > 0) s += "-" + std::to_string(n);
  found_[key] = s;
  out_ << std::string(static_cast<std::size_t>(level < 6 ? level : 6), '#') << " " << text << "\n\n";
}

std::string Reference::link(const std::string& text, const std::string& key) const {
  return link_to(anchors_, text, key);
}

std::string Reference::description_of(const Json& s) const {
  if (s.contains("description")) return s["description"].get<std::string>();
  if (s.contains("$ref")) {
    const std::string ref = s["$ref"].get<std::string>();
    const std::string name = ref.substr(ref.rfind('/') + 1);
    if (defs_.contains(name)) return description_of(defs_[name]);
  }
  return "";
}

// The paper's section a creature's parameter or group models (its "x-paper" annotation).
std::string paper_of(const Json& s) {
  return s.contains("x-paper") ? " Paper: section " + s["x-paper"].get<std::string>() + "." : "";
}

std::string Reference::default_of(const Json& s, bool required) const {
  if (s.contains("default")) return code(flow(s["default"]));
  return required ? "*required*" : "—";
}

void Reference::fields_table(const Json& object, const std::string& path, const Keep& keep,
                             std::vector<Pending>& pending) {
  std::set<std::string> required;
  if (object.contains("required"))
    for (const Json& r : object["required"]) required.insert(r.get<std::string>());
  out_ << "| Field | Type | Default | Description |\n|---|---|---|---|\n";
  for (const auto& [name, prop] : object["properties"].items()) {
    if (!keep(name)) continue;
    out_ << "| " << code(name) << " | " << cell(describe(prop, path + "." + name, pending)) << " | "
         << cell(default_of(prop, required.count(name) > 0)) << " | " << cell(description_of(prop) + paper_of(prop)) << " |\n";
  }
  out_ << "\n";
}

void Reference::sub_objects(const std::vector<Pending>& pending, int level) {
  for (const Pending& p : pending) {
    heading(level, code(p.path), "obj:" + p.path);
    if (const std::string d = description_of(*p.schema); !d.empty()) out_ << paragraph(d) << "\n\n";
    std::vector<Pending> deeper;
    fields_table(*p.schema, p.path, [](const std::string&) { return true; }, deeper);
    sub_objects(deeper, level + 1);
  }
}

void Reference::top_level() {
  heading(2, "Top-level keys", "sec:top");
  const Json& props = root_.at("properties");
  std::set<std::string> required;
  if (root_.contains("required"))
    for (const Json& r : root_["required"]) required.insert(r.get<std::string>());
  out_ << "A spec is an object with these keys.\n\n";
  out_ << "| Key | Type | Default | Description |\n|---|---|---|---|\n";
  for (const auto& [key, prop] : props.items()) {
    std::vector<Pending> ignored;
    const std::string type = has_properties(prop) ? "an object" : describe(prop, key, ignored);
    out_ << "| " << link(code(key), "top:" + key) << " | " << cell(type) << " | "
         << cell(default_of(prop, required.count(key) > 0)) << " | " << cell(description_of(prop)) << " |\n";
  }
  out_ << "\n";
  for (const auto& [key, prop] : props.items()) {
    heading(3, code(key), "top:" + key);
    if (const std::string d = description_of(prop); !d.empty()) out_ << paragraph(d) << "\n\n";
    std::vector<Pending> pending;
    if (has_properties(prop)) {
      out_ << "- **Default:** " << default_of(prop, required.count(key) > 0) << "\n\n";
      fields_table(prop, key, [](const std::string&) { return true; }, pending);
    } else {
      out_ << "- **Type:** " << describe(prop, key, pending) << "\n";
      out_ << "- **Default:** " << default_of(prop, required.count(key) > 0) << "\n\n";
    }
    sub_objects(pending, 4);
  }
}

void Reference::nodes() {
  const Json& node = defs_.at("node");
  heading(2, "Nodes", "def:node");
  if (const std::string d = description_of(node); !d.empty()) out_ << paragraph(d) << "\n\n";
  std::vector<std::string> kind_links;
  for (const std::string& k : kinds_) kind_links.push_back(link(code(k), "def:" + k));
  out_ << "Scene items, the `children` of operators and the `child` of warps are nodes; `kind` is one of "
       << join(kind_links, ", ") << ".\n\n";

  // Fields that every kind takes alike are listed once.
  std::vector<std::string> common;
  if (!kinds_.empty())
    for (const auto& [name, prop] : defs_[kinds_.front()]["properties"].items()) {
      if (name == "kind") continue;
      bool everywhere = true;
      for (const std::string& k : kinds_) {
        const Json& props = defs_[k]["properties"];
        if (!props.contains(name) || props[name] != prop) everywhere = false;
      }
      if (everywhere) common.push_back(name);
    }
  const std::set<std::string> common_set(common.begin(), common.end());
  std::vector<std::string> common_codes;
  for (const std::string& c : common) common_codes.push_back(code(c));
  if (!common.empty()) {
    heading(3, "Fields every node takes", "sec:common-fields");
    std::vector<Pending> pending;
    fields_table(defs_[kinds_.front()], "node", [&](const std::string& n) { return common_set.count(n) > 0; }, pending);
    sub_objects(pending, 4);
  }

  // Kinds grouped by their shape: operators have children, warps a child, creatures
  // nested settings; the rest are primitives.
  const auto group_of = [](const Json& def) {
    const Json& props = def["properties"];
    if (props.contains("children")) return 1;
    if (props.contains("child")) return 2;
    for (const auto& [name, prop] : props.items())
      if (has_properties(prop)) return 3;
    return 0;
  };
  const char* const group_names[] = {"Primitives", "Operators", "Warps", "Creatures"};
  const char* const group_intros[] = {
      "The leaves of the BlobTree: each is a field around a skeleton.",
      "Combine the fields of their `children`.",
      "Deform the space of their one `child`.",
      "Generators that lower into a whole BlobTree of primitives, operators and warps.",
  };
  for (int g = 0; g < 4; ++g) {
    std::vector<std::string> members;
    for (const std::string& k : kinds_)
      if (group_of(defs_[k]) == g) members.push_back(k);
    if (members.empty()) continue;
    heading(2, group_names[g], std::string("sec:") + group_names[g]);
    out_ << group_intros[g] << "\n\n";
    for (const std::string& k : members) {
      const Json& def = defs_[k];
      heading(3, code(k), "def:" + k);
      if (const std::string d = description_of(def); !d.empty()) out_ << paragraph(d) << "\n\n";
      std::vector<Pending> pending;
      fields_table(def, k, [&](const std::string& n) { return common_set.count(n) == 0; }, pending);
      std::vector<std::string> also;
      for (const std::string& c : common)
        if (def["properties"].contains(c)) also.push_back(code(c));
      if (!also.empty())
        out_ << "Also takes " << link("the fields every node takes", "sec:common-fields") << ": " << join(also, ", ")
             << ".\n\n";
      sub_objects(pending, 4);
    }
  }
}

void Reference::common_types() {
  const std::set<std::string> kinds(kinds_.begin(), kinds_.end());
  std::vector<std::string> types;
  for (const auto& [name, def] : defs_.items())
    if (name != "node" && !kinds.count(name)) types.push_back(name);
  if (types.empty()) return;
  heading(2, "Common types", "sec:types");
  out_ << "Shapes that the fields above refer to.\n\n";
  for (const std::string& name : types) {
    const Json& def = defs_[name];
    heading(3, code(name), "def:" + name);
    if (const std::string d = description_of(def); !d.empty()) out_ << paragraph(d) << "\n\n";
    std::vector<Pending> pending;
    if (has_properties(def)) fields_table(def, name, [](const std::string&) { return true; }, pending);
    else out_ << "- **Type:** " << describe(def, name, pending) << "\n\n";
    sub_objects(pending, 4);
  }
}

std::string Reference::render() {
  // The node kinds, in the schema's order.
  const Json& node = defs_.contains("node") ? defs_["node"] : Json::object();
  if (node.contains("properties") && node["properties"].contains("kind") && node["properties"]["kind"].contains("enum"))
    for (const Json& k : node["properties"]["kind"]["enum"])
      if (defs_.contains(k.get<std::string>())) kinds_.push_back(k.get<std::string>());

  heading(1, root_.value("title", std::string("Reef spec")) + " reference", "title");
  if (const std::string d = description_of(root_); !d.empty()) out_ << paragraph(d) << "\n\n";
  out_ << "Generated from [`reef.schema.json`](reef.schema.json), the schema the validator enforces, by "
          "`reefc schema --markdown`. Do not edit it by hand; refresh it with "
          "`./build/reefc schema --markdown > schema/REFERENCE.md`.\n\n"
          "Every object takes only the keys listed: an unknown key is an error. In the tables, "
          "*required* marks a field that has no default and must be given, and — an optional field "
          "without a default. A Type is worded as the validator's messages word what they expected; "
          "\"from a to b\" includes both limits.\n\n";

  out_ << "- " << link("Top-level keys", "sec:top") << "\n";
  if (defs_.contains("node")) {
    out_ << "- " << link("Nodes", "def:node") << "\n";
    for (const char* g : {"Primitives", "Operators", "Warps", "Creatures"})
      if (anchors_.count(std::string("sec:") + g) || anchors_.empty())
        out_ << "  - " << link(g, std::string("sec:") + g) << "\n";
  }
  out_ << "- " << link("Common types", "sec:types") << "\n\n";

  top_level();
  if (defs_.contains("node")) nodes();
  common_types();

  std::string text = out_.str();
  while (text.size() > 1 && text[text.size() - 1] == '\n' && text[text.size() - 2] == '\n') text.pop_back();
  return text;
}

}  // namespace

std::string schema_reference_markdown() {
  const Json root = Json::parse(schema_text());
  // Two passes: the first finds every heading's anchor, the second links to them.
  Reference first(root, {});
  first.render();
  Reference second(root, first.anchors());
  return second.render();
}

}  // namespace reef::compiler
