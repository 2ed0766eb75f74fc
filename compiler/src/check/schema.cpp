#include "reef/compiler/check/schema.hpp"

#include "reef/compiler/check/describe.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string>

#include "reef/compiler/schema/spec_schema.hpp"

namespace reef::compiler {

using nlohmann::json;

// As Python's json.dumps(indent=2) wrote the committed file, so the two compare byte for byte.
std::string_view schema_text() {
  static const std::string text = spec_schema().dump(2, ' ', true) + "\n";
  return text;
}

const json& schema_json() {
  static const json schema = json::parse(schema_text());
  return schema;
}

bool is_supported_keyword(std::string_view k) {
  static const std::set<std::string, std::less<>> keywords{
      "$schema", "$id", "$ref", "title", "description", "default", "definitions", "type", "const", "enum",
      "minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum", "minLength", "maxLength", "pattern",
      "items", "minItems", "maxItems", "properties", "required", "additionalProperties", "allOf", "oneOf",
      "if", "then",
      // An annotation the validator does not read: the paper's section a creature parameter
      // models, which editors show (reefc lsp's hover).
      "x-paper"};
  return keywords.count(k) > 0;
}

namespace {

bool is_integral(const Value& v) {
  return v.type == Value::Type::integer || (v.type == Value::Type::number && std::floor(v.number) == v.number);
}

}  // namespace

const json& resolve_ref(const json& s) {
  if (s.contains("$ref")) {
    const std::string ref = s["$ref"].get<std::string>();
    const std::string prefix = "#/definitions/";
    return schema_json()["definitions"][ref.substr(prefix.size())];
  }
  return s;
}

std::vector<const json*> applicable_schemas(const json& raw, const Value& v) {
  std::vector<const json*> out;
  const json& s = resolve_ref(raw);
  out.push_back(&s);
  if (s.contains("allOf"))
    for (const json& sub : s["allOf"]) {
      if (!sub.contains("if") || !sub.contains("then")) continue;
      const json& cond = sub["if"];
      if (!cond.contains("properties") || !cond["properties"].contains("kind")) continue;
      const Value* kind = v.find("kind");
      if (!kind || kind->type != Value::Type::string) continue;
      // A node's case names its kind; a scene item's, the kinds that are nodes.
      const json& want = cond["properties"]["kind"];
      const bool holds = want.contains("const") ? kind->text == want["const"].get<std::string>()
                                                : want.contains("enum") && std::find(want["enum"].begin(), want["enum"].end(),
                                                                                     kind->text) != want["enum"].end();
      if (holds)
        for (const json* x : applicable_schemas(sub["then"], v)) out.push_back(x);
    }
  if (s.contains("oneOf"))
    for (const json& branch : s["oneOf"]) {
      const json& b = resolve_ref(branch);
      if (!b.contains("type") || type_matches(v, b["type"].get<std::string>())) {
        for (const json* x : applicable_schemas(b, v)) out.push_back(x);
        break;
      }
    }
  return out;
}

bool type_matches(const Value& v, std::string_view t) {
  if (t == "object") return v.type == Value::Type::mapping;
  if (t == "array") return v.type == Value::Type::sequence;
  if (t == "string") return v.type == Value::Type::string;
  if (t == "number") return v.is_number();
  if (t == "integer") return is_integral(v);
  if (t == "boolean") return v.type == Value::Type::boolean;
  if (t == "null") return v.type == Value::Type::null;
  return false;
}

Value default_value(const json& j, Position pos) {
  Value v;
  v.position = pos;
  v.is_default = true;
  if (j.is_null()) v.type = Value::Type::null;
  else if (j.is_boolean()) {
    v.type = Value::Type::boolean;
    v.boolean = j.get<bool>();
  } else if (j.is_number_integer() || j.is_number_unsigned()) {
    v.type = Value::Type::integer;
    v.integer = j.get<std::int64_t>();
    v.number = static_cast<double>(v.integer);
    v.text = j.dump();
  } else if (j.is_number()) {
    v.type = Value::Type::number;
    v.number = j.get<double>();
    v.text = j.dump();
  } else if (j.is_string()) {
    v.type = Value::Type::string;
    v.text = j.get<std::string>();
  } else if (j.is_array()) {
    v.type = Value::Type::sequence;
    for (const json& e : j) v.items.push_back(default_value(e, pos));
  } else {
    v.type = Value::Type::mapping;
    for (auto it = j.begin(); it != j.end(); ++it) v.members.push_back({it.key(), pos, default_value(it.value(), pos)});
  }
  return v;
}

namespace {

// An `if` that asks only which kind an object is, {properties: {kind: {const or enum}},
// required: [kind]} (every node's and scene item's case): answered by comparing the kind,
// where a quiet walk would take it through the whole checker. Any other condition: nullopt.
std::optional<bool> kind_is(const json& cond, const Value& v) {
  if (v.type != Value::Type::mapping || !cond.is_object() || cond.size() != 2) return std::nullopt;
  const auto props = cond.find("properties");
  const auto required = cond.find("required");
  if (props == cond.end() || required == cond.end() || !props->is_object() || props->size() != 1 ||
      !required->is_array() || required->size() != 1 || (*required)[0] != "kind")
    return std::nullopt;
  const auto want = props->find("kind");
  if (want == props->end() || !want->is_object() || want->size() != 1) return std::nullopt;
  const Value* kind = v.find("kind");
  if (!kind) return false;
  const auto is_kind = [&](const json& word) {
    return word.is_string() && kind->type == Value::Type::string && kind->text == word.get_ref<const std::string&>();
  };
  if (const auto c = want->find("const"); c != want->end()) return is_kind(*c);
  if (const auto e = want->find("enum"); e != want->end() && e->is_array())
    return std::any_of(e->begin(), e->end(), is_kind);
  return std::nullopt;
}

std::string describe(const Value& v) {
  switch (v.type) {
    case Value::Type::null: return "null";
    case Value::Type::boolean: return v.boolean ? "true" : "false";
    case Value::Type::integer:
    case Value::Type::number: return v.text.empty() ? format_number(v.number) : v.text;
    case Value::Type::string: return "the string '" + v.text + "'";
    case Value::Type::sequence: return "an array of " + count_of(v.items.size(), "item", "items");
    case Value::Type::mapping: return "an object";
  }
  return "a value";
}

bool equals(const Value& v, const json& j) {
  if (j.is_string()) return v.type == Value::Type::string && v.text == j.get<std::string>();
  if (j.is_number()) return v.is_number() && v.number == j.get<double>();
  if (j.is_boolean()) return v.type == Value::Type::boolean && v.boolean == j.get<bool>();
  if (j.is_null()) return v.type == Value::Type::null;
  return false;
}

// What a schema expects, in a few words, for messages: the reference's words, without markup.
std::string expectation(const json& schema) { return SchemaDescriber<json>(schema_json()).describe(schema); }

std::string bound(const char* keyword, const json& s) { return SchemaDescriber<json>::bound(keyword, s[keyword]); }

// An array schema of one length only (vec3: exactly 3 numbers).
bool fixed_length(const json& s) {
  return s.contains("minItems") && s.contains("maxItems") && s["minItems"] == s["maxItems"];
}

// "3 numbers", "2 items": n items of an array schema, named by their type.
std::string item_count(const json& s, std::size_t n) { return SchemaDescriber<json>(schema_json()).item_count(s, n); }

class Checker {
 public:
  Checker(Diagnostics* out, bool fill) : out_(out), fill_(fill) {}

  bool check(const json& raw, Value& v, const std::string& ptr) {
    const json& s = resolve_ref(raw);
    if (s.contains("const") && !equals(v, s["const"]))
      return fail(DiagnosticCode::enum_mismatch, v, ptr, "found " + describe(v) + ", expected " + expectation(raw));
    if (s.contains("enum")) {
      bool any = false;
      for (const json& e : s["enum"]) any = any || equals(v, e);
      if (!any) {
        std::vector<std::string> names;
        for (const json& e : s["enum"]) if (e.is_string()) names.push_back(e.get<std::string>());
        const std::string guess = v.type == Value::Type::string ? closest_match(v.text, names) : "";
        return fail(DiagnosticCode::enum_mismatch, v, ptr, "found " + describe(v) + ", expected " + expectation(raw),
                    guess.empty() ? "" : "did you mean '" + guess + "'?");
      }
    }
    if (s.contains("type") && !type_matches(v, s["type"].get<std::string>()))
      return fail(DiagnosticCode::type_mismatch, v, ptr, "found " + describe(v) + ", expected " + expectation(raw));
    bool ok = true;
    if (v.is_number()) ok = check_number(s, v, ptr) && ok;
    if (v.type == Value::Type::string) ok = check_string(s, raw, v, ptr) && ok;
    if (v.type == Value::Type::sequence) ok = check_array(s, v, ptr) && ok;
    if (v.type == Value::Type::mapping) ok = check_object(s, v, ptr) && ok;
    if (s.contains("allOf"))
      for (const json& sub : s["allOf"]) ok = check(sub, v, ptr) && ok;
    if (s.contains("if")) {
      const std::optional<bool> asked = kind_is(s["if"], v);
      Checker quiet(nullptr, false);
      if ((asked ? *asked : quiet.check(s["if"], v, ptr)) && s.contains("then")) ok = check(s["then"], v, ptr) && ok;
    }
    if (s.contains("oneOf")) ok = check_one_of(s, raw, v, ptr) && ok;
    return ok;
  }

 private:
  bool fail(DiagnosticCode code, const Value& v, const std::string& ptr, std::string message, std::string hint = {}) {
    if (out_)
      out_->error(code, v.position, ptr, std::move(message), std::move(hint)).token = v.is_written_scalar();
    return false;
  }

  bool check_number(const json& s, const Value& v, const std::string& ptr) {
    const double x = v.number;
    auto range_fail = [&](const std::string& what) {
      return fail(DiagnosticCode::out_of_range, v, ptr, "found " + describe(v) + ", expected " + what);
    };
    if (s.contains("minimum") && x < s["minimum"].get<double>()) return range_fail(bound("minimum", s));
    if (s.contains("maximum") && x > s["maximum"].get<double>()) return range_fail(bound("maximum", s));
    if (s.contains("exclusiveMinimum") && x <= s["exclusiveMinimum"].get<double>())
      return range_fail(bound("exclusiveMinimum", s));
    if (s.contains("exclusiveMaximum") && x >= s["exclusiveMaximum"].get<double>())
      return range_fail(bound("exclusiveMaximum", s));
    return true;
  }

  bool check_string(const json& s, const json& raw, const Value& v, const std::string& ptr) {
    // Lengths count code points, as JSON Schema does.
    std::size_t length = 0;
    for (unsigned char c : v.text) length += (c & 0xc0) != 0x80 ? 1 : 0;
    const auto characters = [](std::size_t n) { return count_of(n, "character", "characters"); };
    const std::string found = length == 0 ? "an empty string" : "a string of " + characters(length);
    if (s.contains("minLength") && length < s["minLength"].get<std::size_t>())
      return fail(DiagnosticCode::bad_length, v, ptr,
                  "found " + found + ", expected at least " + characters(s["minLength"].get<std::size_t>()));
    if (s.contains("maxLength") && length > s["maxLength"].get<std::size_t>())
      return fail(DiagnosticCode::bad_length, v, ptr,
                  "found " + found + ", expected at most " + characters(s["maxLength"].get<std::size_t>()));
    if (s.contains("pattern")) {
      thread_local std::map<std::string, std::regex> cache;  // specs may be validated on several threads at once
      const std::string pattern = s["pattern"].get<std::string>();
      auto it = cache.find(pattern);
      if (it == cache.end()) it = cache.emplace(pattern, std::regex(pattern, std::regex::ECMAScript)).first;
      if (!std::regex_search(v.text, it->second))
        return fail(DiagnosticCode::bad_format, v, ptr, "found " + describe(v) + ", expected " + expectation(raw));
    }
    return true;
  }

  bool check_array(const json& s, Value& v, const std::string& ptr) {
    bool ok = true;
    const bool too_few = s.contains("minItems") && v.items.size() < s["minItems"].get<std::size_t>();
    const bool too_many = s.contains("maxItems") && v.items.size() > s["maxItems"].get<std::size_t>();
    if ((too_few || too_many) && fixed_length(s))
      ok = fail(DiagnosticCode::bad_length, v, ptr,
                "found " + describe(v) + ", expected exactly " + item_count(s, s["minItems"].get<std::size_t>()));
    else if (too_few)
      ok = fail(DiagnosticCode::bad_length, v, ptr,
                "found " + describe(v) + ", expected at least " + item_count(s, s["minItems"].get<std::size_t>()));
    else if (too_many)
      ok = fail(DiagnosticCode::bad_length, v, ptr,
                "found " + describe(v) + ", expected at most " + item_count(s, s["maxItems"].get<std::size_t>()));
    if (s.contains("items"))
      for (std::size_t i = 0; i < v.items.size(); ++i) ok = check(s["items"], v.items[i], pointer_append(ptr, i)) && ok;
    return ok;
  }

  bool check_object(const json& s, Value& v, const std::string& ptr) {
    bool ok = true;
    const json* props = s.contains("properties") ? &s["properties"] : nullptr;
    std::vector<std::string> missing;  // the required keys absent, in the schema's order
    if (s.contains("required"))
      for (const json& r : s["required"])
        if (!v.find(r.get<std::string>())) missing.push_back(r.get<std::string>());
    const auto closed = [&] {
      return s.contains("additionalProperties") && s["additionalProperties"].is_boolean() &&
             !s["additionalProperties"].get<bool>();
    };
    std::vector<std::string> names;  // gathered at the first unknown key: a valid object pays nothing
    const auto guess_for = [&](const std::string& key) -> std::string {
      if (key == "on" && props && props->contains("onto")) return "onto";
      if (names.empty() && props)
        for (auto it = props->begin(); it != props->end(); ++it) names.push_back(it.key());
      return closest_match(key, names);
    };
    const auto among = [](const std::vector<std::string>& list, const std::string& key) {
      return std::find(list.begin(), list.end(), key) != list.end();
    };
    // A misspelt required key is one error (the unknown key, saying the key it stands for is
    // required), not a second for the absence; looked for only when a required key is missing.
    std::vector<std::string> misspelt;
    if (!missing.empty() && closed())
      for (const Member& m : v.members)
        if (!(props && props->contains(m.key)))
          if (std::string g = guess_for(m.key); among(missing, g)) misspelt.push_back(std::move(g));
    for (const std::string& key : missing)
      if (!among(misspelt, key)) ok = fail(DiagnosticCode::missing_key, v, ptr, "missing the required key '" + key + "'");
    for (Member& m : v.members) {
      if (props && props->contains(m.key)) {
        ok = check((*props)[m.key], m.value, pointer_append(ptr, m.key)) && ok;
      } else if (closed()) {
        const std::string guess = guess_for(m.key);
        std::string hint = guess.empty() ? "" : "did you mean '" + guess + "'?";
        if (among(misspelt, guess)) hint += " '" + guess + "' is required, and missing here";
        if (m.key == "on" && props && props->contains("onto"))  // renamed: YAML 1.1 reads the key on as true
          hint = "did you mean 'onto'? The key 'on' was renamed 'onto': YAML 1.1 loaders such as PyYAML read on as the "
                 "boolean true";
        Value at;
        at.position = m.key_position;
        ok = fail(DiagnosticCode::unknown_key, at, pointer_append(ptr, m.key), "unknown key '" + m.key + "'", hint) && ok;
      }
    }
    if (fill_ && props) {
      for (auto it = props->begin(); it != props->end(); ++it) {
        const json& ps = it.value();
        if (v.find(it.key()) || !ps.contains("default")) continue;
        v.members.push_back({it.key(), v.position, default_value(ps["default"], v.position)});
        check(ps, v.members.back().value, pointer_append(ptr, it.key()));
      }
    }
    return ok;
  }

  bool check_one_of(const json& s, const json& raw, Value& v, const std::string& ptr) {
    std::vector<std::size_t> matching;
    for (std::size_t i = 0; i < s["oneOf"].size(); ++i) {
      Checker quiet(nullptr, false);
      Value copy = v;
      if (quiet.check(s["oneOf"][i], copy, ptr)) matching.push_back(i);
    }
    if (matching.size() == 1) return check(s["oneOf"][matching[0]], v, ptr);
    if (matching.empty()) {
      // Report the branch whose type fits, so the message is specific.
      for (const json& branch : s["oneOf"]) {
        const json& b = resolve_ref(branch);
        if (b.contains("type") && type_matches(v, b["type"].get<std::string>())) return check(branch, v, ptr);
      }
      // A string where some forms are fixed words ('golden'): a misspelt word, most likely.
      if (v.type == Value::Type::string) {
        std::vector<std::string> words;
        for (const json& branch : s["oneOf"]) {
          const json& b = resolve_ref(branch);
          if (b.contains("const") && b["const"].is_string()) words.push_back(b["const"].get<std::string>());
          if (b.contains("enum"))
            for (const json& e : b["enum"])
              if (e.is_string()) words.push_back(e.get<std::string>());
        }
        if (!words.empty()) {
          const std::string guess = closest_match(v.text, words);
          return fail(DiagnosticCode::enum_mismatch, v, ptr, "found " + describe(v) + ", expected " + expectation(raw),
                      guess.empty() ? "" : "did you mean '" + guess + "'?");
        }
      }
      return fail(DiagnosticCode::type_mismatch, v, ptr, "found " + describe(v) + ", expected " + expectation(raw));
    }
    return fail(DiagnosticCode::type_mismatch, v, ptr, "found " + describe(v) + ", which fits more than one form of " + expectation(raw));
  }

  Diagnostics* out_;
  bool fill_;
};

}  // namespace

bool validate_against_schema(Value& doc, Diagnostics& diagnostics) {
  Checker checker(&diagnostics, true);
  return checker.check(schema_json(), doc, "");
}

}  // namespace reef::compiler
