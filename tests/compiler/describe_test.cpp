// The validator's "expected ..." and the reference's Type cell word a schema node alike: both
// come from one describer, and only the reference's markup (links, code spans) differs.
#include <gtest/gtest.h>

#include <regex>
#include <string>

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

const std::string point = "version: 1\nscene:\n  - kind: point\n    radius: 1\n";

TEST(Describe, NumberWithExclusiveMinimum) {
  const std::string words = expected_by_validator("version: 1\nscene:\n  - kind: point\n    radius: '1.5'\n");
  EXPECT_EQ(words, "a number more than 0 and at most 1000");
  EXPECT_EQ(words, cell_in_reference("### `point`", "radius"));
}

TEST(Describe, IntegerRange) {
  const std::string words = expected_by_validator(point + "mesh: {max_triangles: lots}\n");
  EXPECT_EQ(words, "an integer from 100 to 50000000");
  EXPECT_EQ(words, cell_in_reference("### `mesh`", "max_triangles"));
}

TEST(Describe, Enum) {
  const std::string words = expected_by_validator(point + "    kernel: wyvil\n");
  EXPECT_EQ(words, "one of 'wyvill', 'soft_objects'");
  EXPECT_EQ(words, cell_in_reference("### `point`", "kernel"));
}

TEST(Describe, Vec3Reference) {
  const std::string words = expected_by_validator(point + "    transform: {translate: 5}\n");
  EXPECT_EQ(words, "an array of 3 numbers from -1000000 to 1000000 (vec3)");
  EXPECT_EQ(words, cell_in_reference("### `transform`", "translate"));
}

TEST(Describe, ArrayWithMinAndMaxItems) {
  const std::string words = expected_by_validator("version: 1\nscene:\n  - {kind: union, children: 5}\n");
  EXPECT_EQ(words, "an array of 1 to 10000 nodes");
  EXPECT_EQ(words, cell_in_reference("### `union`", "children"));
}

TEST(Describe, OneOf) {
  const std::string angle = expected_by_validator(
      "version: 1\nscene:\n  - kind: stomphia_coccinea\n    tentacles: {divergence_angle: [1]}\n");
  EXPECT_EQ(angle, "a number more than 0 and less than 360 or 'golden'");
  EXPECT_EQ(angle, cell_in_reference("#### `stomphia_coccinea.tentacles`", "divergence_angle"));
  // A oneOf behind a $ref: named after its definition in both.
  const std::string pieces = expected_by_validator("version: 1\nscene:\n  - {kind: point, radius: 1, pieces: all}\n");
  EXPECT_EQ(pieces, "an integer from 1 to 10000 or 'any' (pieces)");
  EXPECT_EQ(pieces, cell_in_reference("### `point`", "pieces"));
}

}  // namespace
}  // namespace reef::compiler
