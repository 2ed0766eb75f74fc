#include "reef/compiler/source/reader.hpp"

#include <gtest/gtest.h>

namespace reef::compiler {
namespace {

std::optional<Value> read(const std::string& text, Diagnostics& d, ReaderLimits limits = {}) {
  return read_document(text, "t.yaml", d, limits);
}

TEST(Reader, KeepsLineAndColumnOfEveryValue) {
  Diagnostics d;
  const auto v = read("version: 1\nscene:\n  - kind: point\n    radius: 0.5\n", d);
  ASSERT_TRUE(v);
  EXPECT_TRUE(d.empty());
  const Value& radius = v->find("scene")->items[0].members[1].value;
  EXPECT_EQ(radius.position.line, 4);
  EXPECT_EQ(radius.position.column, 13);
  EXPECT_EQ(v->find("scene")->items[0].members[1].key_position.column, 5);
}

TEST(Reader, ResolvesScalarsLikeJson) {
  Diagnostics d;
  const auto v = read("a: 1\nb: 1.5\nc: '1'\nd: true\ne: null\nf: hello\ng: -2e3\n", d);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->find("a")->type, Value::Type::integer);
  EXPECT_EQ(v->find("b")->type, Value::Type::number);
  EXPECT_EQ(v->find("c")->type, Value::Type::string);
  EXPECT_EQ(v->find("d")->type, Value::Type::boolean);
  EXPECT_EQ(v->find("e")->type, Value::Type::null);
  EXPECT_EQ(v->find("f")->type, Value::Type::string);
  EXPECT_DOUBLE_EQ(v->find("g")->number, -2000.0);
}

TEST(Reader, ReadsJsonThroughTheSameParser) {
  Diagnostics d;
  const auto v = read("{\n  \"version\": 1,\n  \"scene\": [{\"kind\": \"point\", \"radius\": 2}]\n}\n", d);
  ASSERT_TRUE(v);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(v->find("scene")->items[0].find("kind")->text, "point");
  EXPECT_EQ(v->find("scene")->position.line, 3);
}

TEST(Reader, ReportsSyntaxErrorsWithPosition) {
  Diagnostics d;
  EXPECT_FALSE(read("a: [1, 2\nb: 3\n", d));
  ASSERT_FALSE(d.list().empty());
  EXPECT_EQ(d.list()[0].code, DiagnosticCode::syntax_error);
  EXPECT_GT(d.list()[0].position.line, 0);
  EXPECT_EQ(d.list()[0].file, "t.yaml");
}

TEST(Reader, DuplicateKeysAreErrors) {
  Diagnostics d;
  read("a: 1\nb: 2\na: 3\n", d);
  ASSERT_EQ(d.list().size(), 1u);
  EXPECT_EQ(d.list()[0].code, DiagnosticCode::duplicate_key);
  EXPECT_EQ(d.list()[0].position.line, 3);
  EXPECT_EQ(d.list()[0].pointer, "/a");
}

TEST(Reader, NanAndInfinityAreErrors) {
  Diagnostics d;
  read("a: .nan\nb: -.inf\nc: 1e999\n", d);
  ASSERT_EQ(d.list().size(), 3u);
  for (const Diagnostic& x : d.list()) EXPECT_EQ(x.code, DiagnosticCode::not_finite);
  EXPECT_EQ(d.list()[1].pointer, "/b");
}

TEST(Reader, AliasesExpandWithinTheLimit) {
  Diagnostics d;
  const auto v = read("base: &r [1, 2, 3]\ncopy: *r\n", d);
  ASSERT_TRUE(v);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(v->find("copy")->items.size(), 3u);
  EXPECT_EQ(v->find("copy")->position.line, 2);
}

TEST(Reader, AliasBombsStopAtTheLimit) {
  std::string bomb = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'j'; ++c) {
    bomb += std::string(1, c) + ": &" + c + " [";
    for (int i = 0; i < 10; ++i) bomb += std::string(i ? ", *" : "*") + char(c - 1);
    bomb += "]\n";
  }
  Diagnostics d;
  ReaderLimits limits;
  limits.max_alias_nodes = 10000;
  EXPECT_FALSE(read(bomb, d, limits));
  ASSERT_FALSE(d.list().empty());
  EXPECT_EQ(d.list()[0].code, DiagnosticCode::alias_limit);
}

TEST(Reader, DeepNestingIsRefusedBeforeParsing) {
  Diagnostics d;
  const std::string deep = "a: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_FALSE(read(deep, d));
  ASSERT_EQ(d.list().size(), 1u);
  EXPECT_EQ(d.list()[0].code, DiagnosticCode::too_deep);
  std::string block;
  for (int i = 0; i < 300; ++i) block += std::string(2 * i, ' ') + "k" + std::to_string(i) + ":\n";
  Diagnostics d2;
  EXPECT_FALSE(read(block, d2));
  ASSERT_FALSE(d2.list().empty());
  EXPECT_EQ(d2.list()[0].code, DiagnosticCode::too_deep);
}

TEST(Reader, LargeFilesAreRefused) {
  Diagnostics d;
  ReaderLimits limits;
  limits.max_bytes = 100;
  EXPECT_FALSE(read(std::string(200, '#'), d, limits));
  ASSERT_EQ(d.list().size(), 1u);
  EXPECT_EQ(d.list()[0].code, DiagnosticCode::file_too_large);
}

TEST(Reader, EmptyFileIsAnError) {
  Diagnostics d;
  EXPECT_FALSE(read("", d));
  ASSERT_EQ(d.list().size(), 1u);
  EXPECT_EQ(d.list()[0].code, DiagnosticCode::empty_document);
}

TEST(Diagnostic, PrintsTextJsonAndGithub) {
  Diagnostic d{DiagnosticCode::unknown_key, Severity::error, "s.yaml", {3, 5}, "/scene/0/radus", "unknown key 'radus'",
               "did you mean 'radius'?"};
  EXPECT_EQ(format_diagnostic(d, DiagnosticFormat::text),
            "s.yaml:3:5: error: /scene/0/radus: unknown key 'radus' (did you mean 'radius'?) [unknown-key]");
  EXPECT_EQ(format_diagnostic(d, DiagnosticFormat::json),
            "{\"file\":\"s.yaml\",\"line\":3,\"column\":5,\"pointer\":\"/scene/0/radus\",\"code\":\"unknown-key\","
            "\"severity\":\"error\",\"message\":\"unknown key 'radus'\",\"hint\":\"did you mean 'radius'?\"}");
  EXPECT_EQ(format_diagnostic(d, DiagnosticFormat::github),
            "::error file=s.yaml,line=3,col=5,title=unknown-key::/scene/0/radus: unknown key 'radus' (did you mean 'radius'?)");
}

TEST(Diagnostic, ClosestMatchFindsSlips) {
  EXPECT_EQ(closest_match("radus", {"radius", "centre", "kernel"}), "radius");
  EXPECT_EQ(closest_match("cnetre", {"radius", "centre", "kernel"}), "centre");
  EXPECT_EQ(closest_match("zzzzzz", {"radius", "centre"}), "");
}

}  // namespace
}  // namespace reef::compiler
