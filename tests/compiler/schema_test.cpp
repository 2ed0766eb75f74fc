#include "reef/compiler/check/schema.hpp"

#include <gtest/gtest.h>

#include "reef/compiler/lower/creatures.hpp"
#include "reef/compiler/compile.hpp"
#include "reef/compiler/schema/spec_schema.hpp"
#include "reef/compiler/source/reader.hpp"

namespace reef::compiler {
namespace {

void collect_keywords(const nlohmann::json& s, bool in_properties, std::vector<std::string>& bad) {
  if (!s.is_object()) return;
  for (auto it = s.begin(); it != s.end(); ++it) {
    // Under properties and definitions the keys are names, not keywords.
    const bool names = it.key() == "properties" || it.key() == "definitions";
    if (!in_properties && !is_supported_keyword(it.key())) bad.push_back(it.key());
    if (it.key() == "default" || it.key() == "enum" || it.key() == "const" || it.key() == "required") continue;
    if (it.value().is_array())
      for (const auto& e : it.value()) collect_keywords(e, false, bad);
    else if (names)
      for (auto p = it.value().begin(); p != it.value().end(); ++p) collect_keywords(p.value(), false, bad);
    else
      collect_keywords(it.value(), false, bad);
  }
  (void)in_properties;
}

// The assembler wraps a kind's own keys as every node is written: the shared keys first,
// then the kind's in its order, pieces last; "kind" leads the required keys.
void expect_wrapped(const nlohmann::ordered_json& def, const KindSchema& k) {
  std::vector<std::string> keys;
  for (const auto& [key, value] : def["properties"].items()) keys.push_back(key);
  std::vector<std::string> expected{"kind", "name", "transform", "colour", "material", "mottle", "bands"};
  for (const auto& [key, value] : k.properties.items()) expected.push_back(key);
  expected.push_back("pieces");
  EXPECT_EQ(keys, expected);
  for (const auto& [key, value] : k.properties.items()) EXPECT_EQ(def["properties"][key], value) << key;
  std::vector<std::string> required{"kind"};
  required.insert(required.end(), k.required.begin(), k.required.end());
  EXPECT_EQ(def["required"], required);
  EXPECT_EQ(def["description"], k.description);
}

// The one creature table feeds the schema: each creature is a kind of node, with its keys.
TEST(Schema, EveryFragmentIsWrappedIntoItsKind) {
  const nlohmann::ordered_json schema = spec_schema();
  const auto& defs = schema["definitions"];
  std::vector<std::string> kinds;
  std::vector<std::pair<std::string, KindSchema>> raw = spec_kind_schemas();
  for (auto& p : pattern_schemas()) raw.push_back(std::move(p));
  for (const auto& [kind, k] : raw) {
    kinds.push_back(kind);
    expect_wrapped(defs[kind], k);
    EXPECT_EQ(defs[kind]["properties"]["pieces"]["$ref"], "#/definitions/pieces") << kind;
  }
  for (const CreatureEntry& c : creatures()) {
    const std::string kind(c.kind);
    kinds.push_back(kind);
    expect_wrapped(defs[kind], c.schema());
    EXPECT_EQ(defs[kind]["properties"]["pieces"]["const"], 1) << kind << " is always one piece";
  }
  EXPECT_EQ(defs["node"]["properties"]["kind"]["enum"], kinds);
  // The validator reads this very schema.
  EXPECT_EQ(nlohmann::json::parse(schema.dump()), schema_json());
}

TEST(Schema, UsesOnlyKeywordsTheValidatorImplements) {
  std::vector<std::string> bad;
  collect_keywords(schema_json(), false, bad);
  EXPECT_TRUE(bad.empty()) << bad.front();
}

TEST(Schema, EveryPropertyHasADescription) {
  std::vector<std::string> missing;
  std::function<void(const nlohmann::json&, const std::string&)> walk = [&](const nlohmann::json& s, const std::string& at) {
    if (!s.is_object()) return;
    if (s.contains("properties"))
      for (auto p = s["properties"].begin(); p != s["properties"].end(); ++p) {
        if (!p.value().contains("description")) missing.push_back(at + "/" + p.key());
        walk(p.value(), at + "/" + p.key());
      }
    if (s.contains("definitions"))
      for (auto d = s["definitions"].begin(); d != s["definitions"].end(); ++d) walk(d.value(), "#" + d.key());
  };
  walk(schema_json(), "");
  EXPECT_TRUE(missing.empty()) << missing.front();
}

LoadedSpec load(const std::string& text) { return load_spec_text(text, "t.yaml"); }

TEST(Schema, AcceptsAMinimalSpecAndFillsDefaults) {
  Diagnostics d;
  auto doc = read_document("version: 1\nscene:\n  - kind: point\n    radius: 1\n", "t.yaml", d);
  ASSERT_TRUE(doc);
  ASSERT_TRUE(validate_against_schema(*doc, d)) << format_diagnostic(d.list()[0], DiagnosticFormat::text);
  EXPECT_EQ(doc->find("units")->text, "cm");
  EXPECT_TRUE(doc->find("units")->is_default);
  EXPECT_EQ(doc->find("mesh")->find("quality")->text, "preview");
  EXPECT_EQ(doc->find("scene")->items[0].find("kernel")->text, "wyvill");
}

TEST(Schema, ReportsEveryErrorWithPointerAndHint) {
  const LoadedSpec s = load(
      "version: 1\n"
      "unts: cm\n"
      "scene:\n"
      "  - kind: piont\n"
      "  - kind: point\n"
      "    radius: -1\n"
      "    centre: [1, 2]\n");
  EXPECT_FALSE(s.spec);
  const auto& list = s.diagnostics.list();
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[0].code, DiagnosticCode::unknown_key);
  EXPECT_EQ(list[0].pointer, "/unts");
  EXPECT_EQ(list[0].hint, "did you mean 'units'?");
  EXPECT_EQ(list[0].position.line, 2);
  EXPECT_EQ(list[1].code, DiagnosticCode::enum_mismatch);
  EXPECT_EQ(list[1].pointer, "/scene/0/kind");
  EXPECT_EQ(list[1].hint, "did you mean 'point'?");
  EXPECT_EQ(list[2].code, DiagnosticCode::out_of_range);
  EXPECT_EQ(list[2].pointer, "/scene/1/radius");
  EXPECT_EQ(list[2].position.line, 6);
  EXPECT_EQ(list[2].position.column, 13);
  EXPECT_EQ(list[3].code, DiagnosticCode::bad_length);
  EXPECT_EQ(list[3].pointer, "/scene/1/centre");
}

TEST(Schema, MissingKeysAndWrongTypes) {
  const LoadedSpec s = load("version: 1\nscene:\n  - kind: segment\n    a: [0, 0, 0]\n    radius: big\n");
  ASSERT_EQ(s.diagnostics.list().size(), 2u);
  EXPECT_EQ(s.diagnostics.list()[0].code, DiagnosticCode::missing_key);
  EXPECT_NE(s.diagnostics.list()[0].message.find("'b'"), std::string::npos);
  EXPECT_EQ(s.diagnostics.list()[1].code, DiagnosticCode::type_mismatch);
  EXPECT_EQ(s.diagnostics.list()[1].pointer, "/scene/0/radius");
}

TEST(Schema, SemanticRulesPastTheSchema) {
  const LoadedSpec s = load(
      "version: 1\nscene:\n  - kind: cylinder\n    height: 1\n    radius: 0.5\n    rounding: 0.6\n"
      "  - kind: stomphia_coccinea\n    body: {column_radius: 3}\n");
  EXPECT_FALSE(s.spec);
  std::vector<std::string> pointers;
  for (const auto& d : s.diagnostics.list()) {
    EXPECT_EQ(d.code, DiagnosticCode::semantic);
    pointers.push_back(d.pointer);
  }
  EXPECT_NE(std::find(pointers.begin(), pointers.end(), "/scene/0/rounding"), pointers.end());
  EXPECT_NE(std::find(pointers.begin(), pointers.end(), "/scene/1/body/column_radius"), pointers.end());
}

TEST(Schema, MisspeltWordInAOneOfGetsDidYouMean) {
  const LoadedSpec s = load("version: 1\nscene:\n  - kind: stomphia_coccinea\n    tentacles: {divergence_angle: gold}\n");
  ASSERT_EQ(s.diagnostics.list().size(), 1u);
  const Diagnostic& d = s.diagnostics.list()[0];
  EXPECT_EQ(d.code, DiagnosticCode::enum_mismatch);
  EXPECT_EQ(d.pointer, "/scene/0/tentacles/divergence_angle");
  EXPECT_EQ(d.hint, "did you mean 'golden'?");
  EXPECT_NE(d.message.find("'golden'"), std::string::npos) << d.message;
  // A number out of range still gets the number's own message, and another type a type-mismatch.
  const LoadedSpec range = load("version: 1\nscene:\n  - kind: stomphia_coccinea\n    tentacles: {divergence_angle: 400}\n");
  ASSERT_FALSE(range.diagnostics.list().empty());
  EXPECT_EQ(range.diagnostics.list()[0].code, DiagnosticCode::out_of_range);
  const LoadedSpec type = load("version: 1\nscene:\n  - kind: stomphia_coccinea\n    tentacles: {divergence_angle: [1]}\n");
  ASSERT_FALSE(type.diagnostics.list().empty());
  EXPECT_EQ(type.diagnostics.list()[0].code, DiagnosticCode::type_mismatch);
  EXPECT_TRUE(type.diagnostics.list()[0].hint.empty());
}

// The first message of a spec, for the wording tests below.
std::string first_message(const std::string& text) {
  const LoadedSpec s = load(text);
  return s.diagnostics.list().empty() ? "" : s.diagnostics.list()[0].message;
}

TEST(Schema, MessagesCountAndNameThingsProperly) {
  const std::string item = "version: 1\nscene:\n  - kind: point\n    radius: 1\n";
  EXPECT_EQ(first_message("version: 1\nscene:\n  - {kind: difference, children: [{kind: point, radius: 1}]}\n"),
            "found an array of 1 item, expected at least 2 items");
  EXPECT_EQ(first_message(item + "    transform: {rotate: [0, 45]}\n"), "found an array of 2 items, expected exactly 3 numbers");
  EXPECT_EQ(first_message(item + "    transform: {rotate: [0, 45, 0, 1]}\n"),
            "found an array of 4 items, expected exactly 3 numbers");
  EXPECT_EQ(first_message(item + "    name: ''\n"), "found an empty string, expected at least 1 character");
  EXPECT_EQ(first_message("version: 1\nscene: {}\n"), "found an object, expected an array of 1 to 64 items");
  EXPECT_EQ(first_message(item + "output: {transmission: 'yes'}\n"), "found the string 'yes', expected true or false");
  EXPECT_EQ(first_message(item + "    transform: {translate: 5}\n"), "found 5, expected an array of 3 numbers from -1000000 to 1000000 (vec3)");
  EXPECT_EQ(first_message("version: 1\nscene:\n  - kind: point\n    radius: 0x7d0\n"), "found 0x7d0, expected at most 1000");
}

TEST(Schema, SemanticMessagesNameTheValues) {
  const std::string cylinder = "version: 1\nscene:\n  - kind: cylinder\n    radius: 0.5\n";
  EXPECT_EQ(first_message(cylinder + "    height: 4\n    rounding: 0.75\n"),
            "found rounding 0.75, expected less than the radius 0.5");
  EXPECT_EQ(first_message("version: 1\nscene:\n  - kind: cylinder\n    radius: 2\n    height: 1.5\n    rounding: 1\n"),
            "found rounding 1, expected at most half the height 1.5 (0.75)");
  // The cone's support: the value needed, rounded up so that it is itself enough.
  const std::string cone =
      "version: 1\nscene:\n  - kind: cone\n    a: [0, 0, 0]\n    b: [0, 3, 0]\n    radius_a: 1\n    radius_b: 0.5\n"
      "    support: 0.5\n";
  const std::string m = first_message(cone);
  EXPECT_EQ(m.find("found support 0.5"), 0u) << m;
  const std::size_t at = m.find("expected at least ");
  ASSERT_NE(at, std::string::npos) << m;
  const double needed = std::stod(m.substr(at + 18));
  EXPECT_EQ(m.find("000000"), std::string::npos) << m;
  const LoadedSpec enough = load(cone.substr(0, cone.size() - 4) + std::to_string(needed) + "\n");
  EXPECT_TRUE(enough.spec) << (enough.diagnostics.empty() ? "" : enough.diagnostics.list()[0].message);
  const LoadedSpec short_of = load(cone.substr(0, cone.size() - 4) + std::to_string(needed * 0.99) + "\n");
  EXPECT_FALSE(short_of.spec);
}

}  // namespace
}  // namespace reef::compiler
