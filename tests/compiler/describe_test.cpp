// The validator's "expected ..." and the reference's Type cell word a schema node alike: both
// come from one describer, and only the reference's markup (links, code spans) differs.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "reef/compiler/compile.hpp"
#include "reef/compiler/dump/reference.hpp"

namespace reef::compiler {
namespace {

// What the first diagnostic of a spec says was expected.
std::string expected_by_validator(const std::string& spec) {
  const LoadedSpec s = load_spec_text(spec, "t.yaml");
  if (s.diagnostics.list().empty()) return "(no diagnostic)";
  const std::string& m = s.diagnostics.list()[0].message;
  const std::size_t at = m.find(", expected ");
  return at == std::string::npos ? m : m.substr(at + 11);
}

// The Type cell of `field` in the first table after `heading`, its markup taken off: links
// read as their text and code spans as the validator quotes a word.
std::string cell_in_reference(const std::string& heading, const std::string& field) {
  static const std::string md = schema_reference_markdown();
  const std::size_t section = md.find("\n" + heading + "\n");
  if (section == std::string::npos) return "(no section " + heading + ")";
  const std::string row = "\n| `" + field + "` | ";
  const std::size_t start = md.find(row, section);
  if (start == std::string::npos) return "(no row " + field + ")";
  const std::size_t from = start + row.size();
  std::string cell = md.substr(from, md.find(" | ", from) - from);
  cell = std::regex_replace(cell, std::regex(R"(\[([^\]]*)\]\(#[^)]*\))"), "$1");
  return std::regex_replace(cell, std::regex("`([^`]*)`"), "'$1'");
}

struct Case {
  const char* what;
  std::string spec;          // a spec whose first diagnostic is about the node
  std::string heading, field;  // where the reference words the same node
  std::string words;         // what both say
};

const std::string point = "version: 1\nscene:\n  - kind: point\n    radius: 1\n";

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"a number with an exclusive minimum", "version: 1\nscene:\n  - kind: point\n    radius: '1.5'\n", "### `point`",
       "radius", "a number more than 0 and at most 1000"},
      {"an integer range", point + "mesh: {max_triangles: lots}\n", "### `mesh`", "max_triangles",
       "an integer from 100 to 50000000"},
      {"an enum", point + "    kernel: wyvil\n", "### `point`", "kernel", "one of 'wyvill', 'soft_objects'"},
      {"a vec3 $ref", point + "    transform: {translate: 5}\n", "### `transform`", "translate",
       "an array of 3 numbers from -1000000 to 1000000 (vec3)"},
      {"an array with minItems and maxItems", "version: 1\nscene:\n  - {kind: union, children: 5}\n", "### `union`",
       "children", "an array of 1 to 10000 nodes"},
      {"a oneOf", "version: 1\nscene:\n  - kind: stomphia_coccinea\n    tentacles: {divergence_angle: [1]}\n",
       "#### `stomphia_coccinea.tentacles`", "divergence_angle", "a number more than 0 and less than 360 or 'golden'"},
      {"a oneOf behind a $ref, named after its definition", "version: 1\nscene:\n  - {kind: point, radius: 1, pieces: all}\n",
       "### `point`", "pieces", "an integer from 1 to 10000 or 'any' (pieces)"},
  };
  return all;
}

TEST(Describe, TheValidatorAndTheReferenceSayTheSame) {
  for (const Case& c : cases()) {
    EXPECT_EQ(expected_by_validator(c.spec), c.words) << c.what;
    EXPECT_EQ(cell_in_reference(c.heading, c.field), c.words) << c.what;
  }
}

}  // namespace
}  // namespace reef::compiler
