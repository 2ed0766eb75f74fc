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

TEST(Reader, UnknownAliasNamesTheAliasAndTheAnchor) {
  Diagnostics d;
  EXPECT_FALSE(read("version: 1\ncolour: *ring_colour\n", d));
  ASSERT_EQ(d.list().size(), 1u);
  const Diagnostic& x = d.list()[0];
  EXPECT_EQ(x.code, DiagnosticCode::unknown_alias);
  EXPECT_EQ(x.position.line, 2);
  EXPECT_EQ(x.position.column, 9);
  EXPECT_EQ(x.pointer, "/colour");
  EXPECT_NE(x.message.find("'*ring_colour'"), std::string::npos) << x.message;
  EXPECT_NE(x.message.find("'&ring_colour' must come before it"), std::string::npos) << x.message;

  // Used before its anchor: the message says where the anchor is.
  Diagnostics later;
  EXPECT_FALSE(read("a: [*r]\nb: &r 1\n", later));
  ASSERT_EQ(later.list().size(), 1u);
  EXPECT_EQ(later.list()[0].code, DiagnosticCode::unknown_alias);
  EXPECT_EQ(later.list()[0].pointer, "/a/0");
  EXPECT_NE(later.list()[0].message.find("comes only later, at line 2"), std::string::npos) << later.list()[0].message;

  // A misspelt alias: did you mean the anchor that exists?
  Diagnostics slip;
  EXPECT_FALSE(read("base: &ring_color '#ff8800'\ncolour: *ring_colour\n", slip));
  ASSERT_EQ(slip.list().size(), 1u);
  EXPECT_EQ(slip.list()[0].hint, "did you mean '*ring_color'?");
}

TEST(Reader, SecondDocumentIsReportedAtItsStart) {
  Diagnostics d;
  read("a: 1\n---\nb: 2\n", d);
  ASSERT_EQ(d.list().size(), 1u);
  EXPECT_EQ(d.list()[0].code, DiagnosticCode::syntax_error);
  EXPECT_EQ(d.list()[0].position.line, 2);
  EXPECT_EQ(d.list()[0].position.column, 1);
  // After an end marker, the second document starts at its first token.
  Diagnostics ended;
  read("a: 1\n...\nb: 2\n", ended);
  ASSERT_EQ(ended.list().size(), 1u);
  EXPECT_EQ(ended.list()[0].position.line, 3);
  // A syntax error inside the second document does not hide that it is one.
  Diagnostics broken;
  read("a: 1\n---\nb: [1\n", broken);
  ASSERT_EQ(broken.list().size(), 2u);
  EXPECT_EQ(broken.list()[0].position.line, 2);
}

TEST(Reader, NullValuesTakeThePositionOfTheirKey) {
  Diagnostics d;
  // '#' starts a comment: colour is null, and the next token is past the end of the file.
  const auto v = read("item:\n  radius: 1\n  colour: #ff8800\n", d);
  ASSERT_TRUE(v);
  const Value& colour = *v->find("item")->find("colour");
  EXPECT_EQ(colour.type, Value::Type::null);
  EXPECT_EQ(colour.position.line, 3);
  EXPECT_EQ(colour.position.column, 3);
  for (const char* text : {"version: 1\nscene:\n", "version: 1\nscene:", "version: 1\nscene:\n\n# end\n"}) {
    Diagnostics e;
    const auto w = read(text, e);
    ASSERT_TRUE(w) << text;
    EXPECT_EQ(w->find("scene")->position.line, 2) << text;
    EXPECT_EQ(w->find("scene")->position.column, 1) << text;
  }
  // A list item left empty sits just after its '-', not on the next item's line.
  Diagnostics s;
  const auto list = read("- \n- a\n-\n", s);
  ASSERT_TRUE(list);
  ASSERT_EQ(list->items.size(), 3u);
  EXPECT_EQ(list->items[0].position.line, 1);
  EXPECT_EQ(list->items[0].position.column, 2);
  EXPECT_EQ(list->items[2].position.line, 3);
  EXPECT_EQ(list->items[2].position.column, 2);
}

TEST(Reader, PositionsNeverLiePastTheLastLine) {
  for (const char* text : {"a: [1, 2", "a: 1\nb: [1, 2\n\n\n", "a: *\n", "{\"a\": 1\n", "a: 1\n---\n"}) {
    Diagnostics d;
    read(text, d);
    ASSERT_FALSE(d.list().empty()) << text;
    int lines = 0;
    for (const char* c = text; *c; ++c) lines += *c == '\n' && c[1] != '\0' ? 1 : 0;
    ++lines;
    for (const Diagnostic& x : d.list()) {
      EXPECT_GE(x.position.line, 1) << text;
      EXPECT_LE(x.position.line, lines) << text << ": " << x.message;
    }
  }
}

TEST(Reader, UnclosedBracketPointsAtTheOpener) {
  Diagnostics d;
  EXPECT_FALSE(read("a:\n  b: [1, 2\n", d));
  ASSERT_EQ(d.list().size(), 1u);
  EXPECT_EQ(d.list()[0].code, DiagnosticCode::syntax_error);
  EXPECT_EQ(d.list()[0].position.line, 2);
  EXPECT_EQ(d.list()[0].position.column, 6);
  EXPECT_EQ(d.list()[0].pointer, "/a/b");
  EXPECT_NE(d.list()[0].message.find("the '[' opened here is never closed"), std::string::npos) << d.list()[0].message;
  EXPECT_NE(d.list()[0].message.find("(end of sequence flow not found)"), std::string::npos) << d.list()[0].message;

  // The innermost bracket left open, of the kind yaml-cpp was closing.
  Diagnostics j;
  EXPECT_FALSE(read("{\n  \"a\": [1, 2],\n  \"b\": {\"c\": [3]}\n", j));
  ASSERT_EQ(j.list().size(), 1u);
  EXPECT_EQ(j.list()[0].position.line, 1);
  EXPECT_EQ(j.list()[0].position.column, 1);
  EXPECT_NE(j.list()[0].message.find("the '{' opened here"), std::string::npos) << j.list()[0].message;

  // Brackets inside quotes, comments and plain words are not openers.
  Diagnostics q;
  EXPECT_FALSE(read("n: a[1\ns: \"[\"  # [\nt: [1, 2\n", q));
  ASSERT_EQ(q.list().size(), 1u);
  EXPECT_EQ(q.list()[0].position.line, 3);
  EXPECT_EQ(q.list()[0].position.column, 4);
}

TEST(Reader, SyntaxErrorsSayWhatWasFoundAndWhatWasExpected) {
  struct Case {
    const char* text;
    int line, column;
    const char* says;
    const char* original;
  };
  const Case cases[] = {
      {"a: 1\nb: c: 2\n", 2, 5, "a second 'key: value' on one line; expected one mapping entry per line", "(illegal map value)"},
      {"{\"a\": \"x\" \"b\": 2}\n", 1, 11, "found '\"b\"' inside a '{...}' mapping: expected ','", "(end of map flow not found)"},
      {"a: [\"x\" 2]\n", 1, 9, "found '2' inside a '[...]' list: expected ','", "(end of sequence flow not found)"},
      {"a: - 1\n", 1, 4, "found a '- ' list item where no list may start", "(illegal block entry)"},
      {"a: [1]]\n", 1, 7, "found ']' with no '[' or '{' open before it", "(illegal flow end)"},
      {"- a: 1\n\tb: 1\n", 2, 1, "found a tab in the indentation: expected spaces", "(illegal tab when looking for indentation)"},
      {"a:\n\tb: 1\n", 2, 1, "found a tab in the indentation: expected spaces", "(illegal map value)"},
      {"a: \"\\q\"\n", 1, 7, "found an unknown escape", "(unknown escape character: q)"},
      {"a:\n  - 1\n b: 2\n", 3, 2, "found 'b' at an indentation that matches no mapping above", "(end of map not found)"},
  };
  for (const Case& c : cases) {
    Diagnostics d;
    EXPECT_FALSE(read(c.text, d)) << c.text;
    ASSERT_EQ(d.list().size(), 1u) << c.text;
    const Diagnostic& x = d.list()[0];
    EXPECT_EQ(x.code, DiagnosticCode::syntax_error) << c.text;
    EXPECT_EQ(x.position.line, c.line) << c.text << ": " << x.message;
    EXPECT_EQ(x.position.column, c.column) << c.text << ": " << x.message;
    EXPECT_NE(x.message.find(c.says), std::string::npos) << c.text << ": " << x.message;
    EXPECT_NE(x.message.find(c.original), std::string::npos) << c.text << ": " << x.message;
  }
}

TEST(Reader, HexAndOctalAreIntegersAsInYamlCore) {
  Diagnostics d;
  const auto v = read("a: 0x10\nb: 0o17\nc: 0xFf\nd: 0X10\ne: 0o8\nf: -0x10\ng: 0x\nh: '0x10'\n", d);
  ASSERT_TRUE(v);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(v->find("a")->type, Value::Type::integer);
  EXPECT_EQ(v->find("a")->integer, 16);
  EXPECT_DOUBLE_EQ(v->find("a")->number, 16.0);
  EXPECT_EQ(v->find("b")->type, Value::Type::integer);
  EXPECT_EQ(v->find("b")->integer, 15);
  EXPECT_EQ(v->find("c")->integer, 255);
  // The core schema is exact: no capital X, no sign, digits of the base only.
  for (const char* key : {"d", "e", "f", "g", "h"}) EXPECT_EQ(v->find(key)->type, Value::Type::string) << key;
  Diagnostics big;
  const auto w = read("a: 0x10000000000000000\n", big);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->find("a")->type, Value::Type::number);
  EXPECT_DOUBLE_EQ(w->find("a")->number, 18446744073709551616.0);
}

TEST(Reader, MergeKeysAreRefusedAtTheKey) {
  Diagnostics d;
  const auto v = read("base: &b {x: 1}\ncopy:\n  <<: *b\n  y: 2\n", d);
  ASSERT_EQ(d.list().size(), 1u);
  const Diagnostic& x = d.list()[0];
  EXPECT_EQ(x.code, DiagnosticCode::unknown_key);
  EXPECT_EQ(x.position.line, 3);
  EXPECT_EQ(x.position.column, 3);
  EXPECT_EQ(x.pointer, "/copy/<<");
  EXPECT_EQ(x.message, "YAML merge keys (<<) are not supported; write the keys out");
  ASSERT_TRUE(v);
  EXPECT_EQ(v->find("copy")->find("<<"), nullptr);
  // In a flow mapping too; a quoted '<<' is an ordinary key.
  Diagnostics flow;
  read("base: &b {x: 1}\ncopy: {<<: *b}\n", flow);
  ASSERT_EQ(flow.list().size(), 1u);
  EXPECT_EQ(flow.list()[0].code, DiagnosticCode::unknown_key);
  Diagnostics quoted;
  const auto q = read("'<<': 1\n", quoted);
  EXPECT_TRUE(quoted.empty());
  ASSERT_TRUE(q);
  EXPECT_NE(q->find("<<"), nullptr);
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

TEST(Diagnostic, FormatsNumbersShort) {
  EXPECT_EQ(format_number(270.0), "270");
  EXPECT_EQ(format_number(-3.0), "-3");
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(1.5), "1.5");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(4294967295.0), "4294967295");
  EXPECT_EQ(format_number(0.21220659078919378), "0.212207");
  EXPECT_EQ(format_number(1234567.891234), "1234567.9");
  EXPECT_EQ(format_number(1e-7), "1e-07");
  EXPECT_EQ(count_of(1, "item", "items"), "1 item");
  EXPECT_EQ(count_of(0, "item", "items"), "0 items");
}

}  // namespace
}  // namespace reef::compiler
