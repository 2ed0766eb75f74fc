#include "reef/compiler/check/describe.hpp"

#include <charconv>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "reef/compiler/source/diagnostic.hpp"

namespace reef::compiler {

namespace {

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

// "a", "a or b", "a, b or c".
std::string join_or(const std::vector<std::string>& parts) {
  if (parts.size() <= 1) return join(parts, "");
  return join(std::vector<std::string>(parts.begin(), parts.end() - 1), ", ") + " or " + parts.back();
}

std::string article(const std::string& noun) {
  return !noun.empty() && std::string("aeio").find(noun.front()) != std::string::npos ? "an " : "a ";
}

// "a number" or "numbers".
std::string noun(const std::string& type, bool plural) { return plural ? type + "s" : article(type) + type; }

// The words without their article, after a count: "3 numbers", "1 integer".
std::string bare(const std::string& words) {
  if (words.rfind("a ", 0) == 0) return words.substr(2);
  if (words.rfind("an ", 0) == 0) return words.substr(3);
  return words;
}

template <class Json>
bool has_properties(const Json& s) {
  return s.is_object() && s.contains("properties") && s["properties"].is_object();
}

}  // namespace

template <class Json>
std::string schema_number(const Json& v) {
  if (v.is_number_unsigned()) return std::to_string(v.template get<std::uint64_t>());
  if (v.is_number_integer()) return std::to_string(v.template get<std::int64_t>());
  char buf[512];
  const auto r = std::to_chars(buf, buf + sizeof buf, v.template get<double>(), std::chars_format::fixed);
  if (r.ec != std::errc()) return v.dump();
  return std::string(buf, r.ptr);
}

template <class Json>
std::string SchemaDescriber<Json>::bound(const std::string& keyword, const Json& limit) {
  const char* words = keyword == "minimum"            ? "at least "
                      : keyword == "exclusiveMinimum" ? "more than "
                      : keyword == "maximum"          ? "at most "
                                                      : "less than ";
  return words + schema_number(limit);
}

template <class Json>
std::string SchemaDescriber<Json>::literal(const Json& v) const {
  if (v.is_string()) return "'" + v.template get<std::string>() + "'";
  if (v.is_number()) return schema_number(v);
  return v.dump();
}

template <class Json>
std::string SchemaDescriber<Json>::name(const std::string& text, const std::string&) const {
  return text;
}

template <class Json>
std::string SchemaDescriber<Json>::object(const Json&, const std::string&, const std::string& words) const {
  return words;
}

template <class Json>
std::string SchemaDescriber<Json>::describe(const Json& s, bool plural, const std::string& path) const {
  if (!s.is_object()) return plural ? "values" : "any value";
  if (s.contains("$ref")) return describe_ref(s, plural, path);
  if (s.contains("const")) return literal(s["const"]);
  if (s.contains("oneOf")) return describe_alternatives(s["oneOf"], plural, path);
  if (s.contains("anyOf")) return describe_alternatives(s["anyOf"], plural, path);
  if (s.contains("enum")) {
    std::vector<std::string> values;
    for (const Json& v : s["enum"]) values.push_back(literal(v));
    return "one of " + join(values, ", ");
  }
  if (has_properties(s) && (!s.contains("type") || s["type"] == "object"))
    return object(s, path, noun("object", plural));
  if (!s.contains("type")) return plural ? "values" : "any value";
  if (s["type"].is_array()) {
    std::vector<std::string> types;
    for (const Json& t : s["type"]) types.push_back(noun(t.template get<std::string>(), plural));
    return join_or(types);
  }
  return describe_typed(s, s["type"].template get<std::string>(), plural, path);
}

template <class Json>
std::string SchemaDescriber<Json>::describe_ref(const Json& s, bool plural, const std::string& path) const {
  const std::string ref = s["$ref"].template get<std::string>();
  const std::string def_name = ref.substr(ref.rfind('/') + 1);
  const Json& defs = root_["definitions"];
  if (!defs.contains(def_name)) return literal(s["$ref"]);
  const Json& def = defs[def_name];
  // An object is named (the reference links its section); a simple shape is spelt out, then named.
  if (has_properties(def) || def.contains("allOf") || def.value("type", "") == "object")
    return (plural ? "" : article(def_name)) + name(plural ? def_name + "s" : def_name, def_name);
  return describe(def, plural, path) + " (" + name(def_name, def_name) + ")";
}

template <class Json>
std::string SchemaDescriber<Json>::describe_typed(const Json& s, const std::string& type, bool plural,
                                                  const std::string& path) const {
  if (type == "number" || type == "integer") {
    // Both limits included reads best as a span; otherwise each limit says whether it is included.
    if (s.contains("minimum") && s.contains("maximum") && !s.contains("exclusiveMinimum") &&
        !s.contains("exclusiveMaximum"))
      return noun(type, plural) + " from " + schema_number(s["minimum"]) + " to " + schema_number(s["maximum"]);
    std::vector<std::string> bounds;
    for (const char* k : {"minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"})
      if (s.contains(k)) bounds.push_back(bound(k, s[k]));
    return noun(type, plural) + (bounds.empty() ? "" : " " + join(bounds, " and "));
  }
  if (type == "string") {
    std::vector<std::string> parts;
    const bool has_min = s.contains("minLength"), has_max = s.contains("maxLength");
    if (has_min && has_max)
      parts.push_back("of " + schema_number(s["minLength"]) + " to " + schema_number(s["maxLength"]) + " characters");
    else if (has_max) parts.push_back("of up to " + schema_number(s["maxLength"]) + " characters");
    else if (has_min) parts.push_back("of at least " + schema_number(s["minLength"]) + " characters");
    if (s.contains("pattern")) parts.push_back("matching " + literal(s["pattern"]));
    return noun(type, plural) + (parts.empty() ? "" : " " + join(parts, ", "));
  }
  if (type == "boolean") return literal(Json(true)) + " or " + literal(Json(false));
  if (type == "array") return describe_array(s, plural, path);
  if (type == "null") return "null";
  return noun(type, plural);
}

template <class Json>
std::string SchemaDescriber<Json>::describe_array(const Json& s, bool plural, const std::string& path) const {
  const bool has_min = s.contains("minItems"), has_max = s.contains("maxItems");
  const std::uint64_t lo = has_min ? s["minItems"].template get<std::uint64_t>() : 0;
  const std::uint64_t hi = has_max ? s["maxItems"].template get<std::uint64_t>() : 0;
  std::string count;
  if (has_max && lo == hi) count = std::to_string(hi);
  else if (has_max && lo > 0) count = std::to_string(lo) + " to " + std::to_string(hi);
  else if (has_max) count = "up to " + std::to_string(hi);
  else if (lo > 0) count = "at least " + std::to_string(lo);
  const bool one = has_max ? hi == 1 : lo == 1;
  const std::string items =
      s.contains("items") ? bare(describe(s["items"], !one, path + "[]")) : (one ? "value" : "values");
  return std::string(plural ? "arrays of " : "an array of ") + (count.empty() ? "" : count + " ") + items;
}

template <class Json>
std::string SchemaDescriber<Json>::describe_alternatives(const Json& alternatives, bool plural,
                                                         const std::string& path) const {
  // The forms compared in plain words, so that no markup hook runs twice.
  const SchemaDescriber<Json> plain(root_);
  std::vector<std::pair<std::string, std::string>> simple;  // (words, type) of the forms that are not objects
  for (const Json& alt : alternatives)
    if (!has_properties(alt)) simple.emplace_back(plain.describe(alt), alt.value("type", "value"));
  std::vector<std::string> parts;
  for (const Json& alt : alternatives) {
    if (!has_properties(alt)) {
      parts.push_back(describe(alt, plural, path));
      continue;
    }
    std::vector<std::string> keys;
    std::set<std::string> forms;
    for (const auto& [k, prop] : alt["properties"].items()) {
      keys.push_back(k);
      forms.insert(plain.describe(prop));
    }
    const std::string object_words = "{" + join(keys, ", ") + "}";
    // {min, max} of the very numbers the plain form takes: say so rather than repeat them.
    const std::pair<std::string, std::string>* same = nullptr;
    if (forms.size() == 1)
      for (const auto& sim : simple)
        if (sim.first == *forms.begin()) same = &sim;
    parts.push_back(same ? object_words + " of such " + same->second + "s" : object(alt, path, object_words));
  }
  return join_or(parts);
}

template <class Json>
std::string SchemaDescriber<Json>::item_count(const Json& s, std::size_t n) const {
  std::string type = "item";
  if (s.contains("items") && s["items"].is_object() && s["items"].contains("type") && s["items"]["type"].is_string())
    type = s["items"]["type"].template get<std::string>();
  if (type != "number" && type != "integer" && type != "string") type = "item";
  return count_of(n, type, type + "s");
}

template class SchemaDescriber<nlohmann::json>;
template class SchemaDescriber<nlohmann::ordered_json>;
template std::string schema_number(const nlohmann::json&);
template std::string schema_number(const nlohmann::ordered_json&);

}  // namespace reef::compiler
