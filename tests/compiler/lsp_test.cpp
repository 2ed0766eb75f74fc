// reefc lsp spoken to as an editor does, over pipes to the server in this process: the
// protocol's errors for malformed input (never a crash), diagnostics with the codes and
// messages of `reefc validate` at UTF-16 ranges, incremental edits, hover from the schema
// (with the paper's section for a creature's parameters), completion and go-to-definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "reef/compiler/source/excerpt.hpp"
#include "support/lsp_session.hpp"

namespace reef {
namespace {

using nlohmann::json;
using test::LspSession;
using compiler::byte_column_at_utf16;
using compiler::utf16_offset;

const std::string kUri = "file:///tmp/reef%20lsp/spec.yaml";

json position(int line, int character) { return {{"line", line}, {"character", character}}; }
json at(int line, int character) { return {{"textDocument", {{"uri", kUri}}}, {"position", position(line, character)}}; }
json range(int l0, int c0, int l1, int c1) { return {{"start", position(l0, c0)}, {"end", position(l1, c1)}}; }

int error_code(const json& m) { return m.contains("error") ? m["error"]["code"].get<int>() : 0; }

const json* with_code(const json& diagnostics, const std::string& code, std::size_t nth = 0) {
  for (const json& d : diagnostics)
    if (d["code"] == code && nth-- == 0) return &d;
  return nullptr;
}

std::vector<std::string> labels(const json& completion) {
  std::vector<std::string> out;
  for (const json& item : completion["result"]["items"]) out.push_back(item["label"]);
  return out;
}

bool has(const std::vector<std::string>& list, const std::string& word) {
  return std::find(list.begin(), list.end(), word) != list.end();
}

std::string hover_text(const json& m) {
  return m["result"].is_null() ? std::string() : m["result"]["contents"]["value"].get<std::string>();
}

// --- Positions ------------------------------------------------------------------------

TEST(LspPositions, Utf16CountsAnAstralCharacterTwiceAndBytesNever) {
  const std::string line = "a\xc3\xa8\xf0\x9f\xa6\x80z";  // a, è (2 bytes), 🦀 (4 bytes), z
  EXPECT_EQ(utf16_offset(line, 1), 0);
  EXPECT_EQ(utf16_offset(line, 2), 1);  // è starts at byte column 2
  EXPECT_EQ(utf16_offset(line, 4), 2);  // 🦀
  EXPECT_EQ(utf16_offset(line, 8), 4);  // z: after a, è and the crab's two units
  EXPECT_EQ(utf16_offset(line, 9), 5);  // the end
  EXPECT_EQ(utf16_offset(line, 11), 7);  // past the end a byte is a unit
  EXPECT_EQ(utf16_offset(line, 6), 2);   // inside the crab: its start
  for (int c : {1, 2, 4, 8, 9, 11}) EXPECT_EQ(byte_column_at_utf16(line, utf16_offset(line, c)), c) << c;
  EXPECT_EQ(byte_column_at_utf16(line, 3), 4);  // between the crab's two units: its start
}

// --- The protocol ---------------------------------------------------------------------

TEST(LspProtocol, InitializeThenShutdownAndExitIsZero) {
  LspSession s;
  const json r = s.request("initialize", {{"processId", nullptr}, {"capabilities", json::object()}});
  ASSERT_TRUE(r.contains("result")) << r.dump();
  const json& caps = r["result"]["capabilities"];
  EXPECT_EQ(caps["textDocumentSync"]["change"], 2);
  EXPECT_EQ(caps["hoverProvider"], true);
  EXPECT_EQ(caps["definitionProvider"], true);
  EXPECT_TRUE(caps.contains("completionProvider"));
  const json shut = s.request("shutdown", nullptr);
  EXPECT_TRUE(shut.contains("result") && shut["result"].is_null()) << shut.dump();
  EXPECT_EQ(error_code(s.request("textDocument/hover", at(0, 0))), -32600) << "only exit may follow a shutdown";
  s.notify("exit", nullptr);
  EXPECT_EQ(s.finish(), 0);
}

TEST(LspProtocol, ExitWithoutShutdownOrTheInputEndingIsOne) {
  LspSession a;
  a.initialize();
  a.notify("exit", nullptr);
  EXPECT_EQ(a.finish(), 1);
  LspSession b;
  b.initialize();
  EXPECT_EQ(b.finish(), 1);
}

TEST(LspProtocol, ARequestBeforeInitializeIsServerNotInitialized) {
  LspSession s;
  const json r = s.request("textDocument/hover", at(0, 0));
  EXPECT_EQ(error_code(r), -32002) << r.dump();
  s.open(kUri, "version: 1\n");  // a notification before initialize is dropped
  s.initialize();
  EXPECT_EQ(error_code(s.request("textDocument/hover", at(0, 0))), -32602) << "the early didOpen opened nothing";
}

TEST(LspProtocol, MalformedJsonIsAParseErrorAndTheServerGoesOn) {
  LspSession s;
  s.send_raw(LspSession::frame("{\"jsonrpc\": \"2.0\", \"id\": 1, \"method\": "));
  json r = s.next();
  EXPECT_EQ(error_code(r), -32700) << r.dump();
  EXPECT_TRUE(r["id"].is_null());
  s.send_raw(LspSession::frame("[1, 2]"));
  EXPECT_EQ(error_code(s.next()), -32600) << "a batch is no LSP message";
  s.send_raw(LspSession::frame("{\"id\": 4, \"method\": \"initialize\"}"));
  r = s.next();
  EXPECT_EQ(error_code(r), -32600) << "no \"jsonrpc\": \"2.0\"";
  EXPECT_EQ(r["id"], 4);
  s.send_raw(LspSession::frame("{\"jsonrpc\": \"2.0\", \"id\": {\"a\": 1}, \"method\": \"initialize\"}"));
  EXPECT_EQ(error_code(s.next()), -32600) << "an id is a number or a string";
  s.initialize();  // answered: the stream is still in step
}

TEST(LspProtocol, AHeaderWithoutContentLengthIsAnErrorAndTheNextMessageIsRead) {
  LspSession s;
  // A header block without Content-Length, its body, then a whole message.
  s.send_raw("Content-Type: application/vscode-jsonrpc; charset=utf-8\r\n\r\n{\"jsonrpc\": \"2.0\"}");
  s.send_raw(LspSession::frame(json({{"jsonrpc", "2.0"}, {"id", 7}, {"method", "shutdown"}}).dump()));
  json r = s.next();
  EXPECT_EQ(error_code(r), -32700) << r.dump();
  EXPECT_NE(r["error"]["message"].get<std::string>().find("Content-Length"), std::string::npos) << r.dump();
  // The body left over is bytes before the next header: skipped with an error of its own.
  r = s.next();
  EXPECT_EQ(error_code(r), -32700) << r.dump();
  r = s.next();
  EXPECT_EQ(r["id"], 7) << r.dump();
  EXPECT_EQ(error_code(r), -32002) << "shutdown before initialize";
  s.send_raw("Content-Length: many\r\n\r\n");
  EXPECT_EQ(error_code(s.next()), -32700);
  s.send_raw("Content-Type: text/plain\r\n" + LspSession::frame(json({{"jsonrpc", "2.0"}, {"id", 8}, {"method", "initialize"}, {"params", json::object()}}).dump()));
  EXPECT_EQ(s.next()["id"], 8) << "a Content-Type before Content-Length is a header like any";
  s.send_raw("Content-Length: 100\r\n\r\n{\"jsonrpc\"");  // the input ends inside a body
  EXPECT_EQ(s.finish(), 1);
}

TEST(LspProtocol, AnUnknownRequestIsMethodNotFoundAndAnUnknownNotificationIsIgnored) {
  LspSession s;
  s.initialize();
  s.notify("reef/noSuchNotification", {{"x", 1}});
  s.notify("$/cancelRequest", {{"id", 99}});
  const int id = s.ask("reef/noSuchRequest", json::object());
  const json r = s.next();  // the very next message: the notifications had no answer
  EXPECT_EQ(r["id"], id) << r.dump();
  EXPECT_EQ(error_code(r), -32601);
}

TEST(LspProtocol, InvalidParamsAreAnsweredAndABadNotificationIsLogged) {
  LspSession s;
  s.initialize();
  s.open(kUri, "version: 1\n");
  EXPECT_EQ(error_code(s.request("textDocument/hover", {{"textDocument", {{"uri", kUri}}}, {"position", "top"}})), -32602);
  EXPECT_EQ(error_code(s.request("textDocument/hover", {{"textDocument", {{"uri", kUri}}}})), -32602);
  EXPECT_EQ(error_code(s.request("textDocument/hover", {{"textDocument", {{"uri", "file:///not/open.yaml"}}}, {"position", position(0, 0)}})),
            -32602);
  EXPECT_EQ(error_code(s.request("textDocument/completion", at(-1, 0))), -32602);
  EXPECT_EQ(error_code(s.request("textDocument/definition", json::array())), -32602);
  s.notify("textDocument/didOpen", {{"textDocument", {{"uri", "file:///x.yaml"}}}});  // no text
  json m;
  do m = s.next();
  while (!m.is_null() && m.value("method", "") != "window/logMessage");
  ASSERT_FALSE(m.is_null());
  EXPECT_NE(m["params"]["message"].get<std::string>().find("didOpen"), std::string::npos) << m.dump();
  EXPECT_EQ(error_code(s.request("initialize", json::object())), -32600) << "a second initialize";
}

// --- Diagnostics ----------------------------------------------------------------------

// Line 3 (2 from 0) holds two unknown keys after non-ASCII text: the quoted key "crème🦀"
// (9 UTF-16 units with its quotes, 14 bytes) and then centr, at UTF-16 43 (byte 46, code point 42).
const std::string kBroken =
    "version: 1\n"
    "scene:\n"
    "  - {kind: point, radius: 1, \"cr\xc3\xa8me\xf0\x9f\xa6\x80\": 1, centr: 2}\n";

TEST(LspDiagnostics, OnOpenTheyAreValidatesWithUtf16Ranges) {
  LspSession s;
  s.initialize();
  s.open(kUri, kBroken, 3);
  const json p = s.diagnostics(kUri);
  EXPECT_EQ(p["version"], 3);
  ASSERT_EQ(p["diagnostics"].size(), 2u) << p.dump(2);
  const json* quoted = with_code(p["diagnostics"], "unknown-key", 0);
  const json* centr = with_code(p["diagnostics"], "unknown-key", 1);
  ASSERT_TRUE(quoted && centr) << p.dump(2);
  EXPECT_EQ((*quoted)["range"], range(2, 29, 2, 38)) << quoted->dump();
  EXPECT_EQ((*centr)["range"], range(2, 43, 2, 48)) << centr->dump();
  EXPECT_EQ((*centr)["message"], "/scene/0/centr: unknown key 'centr' (did you mean 'centre'?)");
  EXPECT_EQ((*centr)["severity"], 1);
  EXPECT_EQ((*centr)["source"], "reef");
}

TEST(LspDiagnostics, SemanticOnesComeFromLoweringAndAFixClearsThem) {
  LspSession s;
  s.initialize();
  const std::string text =
      "version: 1\n"
      "scene:\n"
      "  - {kind: point, name: ball, radius: 1}\n"
      "  - {kind: point, name: cube, radius: 1, centre: [1.5, 0, 0]}\n"
      "contact:\n"
      "  - between: [ball, cueb]\n";
  s.open(kUri, text);
  const json p = s.diagnostics(kUri);
  const json* d = with_code(p["diagnostics"], "unknown-name");
  ASSERT_TRUE(d) << p.dump(2);
  EXPECT_EQ((*d)["range"], range(5, 20, 5, 24)) << "the whole name";
  EXPECT_EQ((*d)["message"], "/contact/0/between/1: no scene item is named 'cueb': expected one of 'ball', 'cube' (did you mean 'cube'?)");
  // The fix, as an editor sends a keystroke: the range of "cueb" replaced.
  s.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                                      {"contentChanges", {{{"range", range(5, 20, 5, 24)}, {"text", "cube"}}}}});
  const json fixed = s.diagnostics(kUri);
  EXPECT_EQ(fixed["version"], 2);
  EXPECT_EQ(fixed["diagnostics"], json::array()) << fixed.dump(2);
}

TEST(LspDiagnostics, AnIncrementalEditCountsUtf16UnitsAndAFullOneReplacesAll) {
  LspSession s;
  s.initialize();
  s.open(kUri, kBroken);
  EXPECT_EQ(s.diagnostics(kUri)["diagnostics"].size(), 2u);
  // Delete `"crème🦀": 1, ` (UTF-16 29 to 43): were the crab one unit, "c" of centr would go too.
  s.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                                      {"contentChanges", {{{"range", range(2, 29, 2, 43)}, {"text", ""}}}}});
  json p = s.diagnostics(kUri);
  ASSERT_EQ(p["diagnostics"].size(), 1u) << p.dump(2);
  EXPECT_EQ(p["diagnostics"][0]["range"], range(2, 29, 2, 34));
  EXPECT_EQ(p["diagnostics"][0]["message"], "/scene/0/centr: unknown key 'centr' (did you mean 'centre'?)");
  s.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 3}}},
                                      {"contentChanges", {{{"text", "version: 1\nscene: [{kind: point, radius: 1}]\n"}}}}});
  p = s.diagnostics(kUri);
  EXPECT_EQ(p["version"], 3);
  EXPECT_EQ(p["diagnostics"], json::array());
  s.notify("textDocument/didClose", {{"textDocument", {{"uri", kUri}}}});
  EXPECT_EQ(s.diagnostics(kUri)["diagnostics"], json::array()) << "closing clears them";
  EXPECT_EQ(error_code(s.request("textDocument/hover", at(0, 0))), -32602) << "closed";
}

TEST(LspDiagnostics, ABurstOfEditsPublishesTheLastTextOnly) {
  LspSession s;
  s.initialize();
  s.open(kUri, "version: 1\nscene: [{kind: point, radius: 1}]\n");
  EXPECT_EQ(s.diagnostics(kUri)["version"], 1);
  std::string burst;  // five keystrokes in one write: read to the end before any diagnostics
  for (int v = 2; v <= 6; ++v)
    burst += LspSession::frame(json({{"jsonrpc", "2.0"},
                                     {"method", "textDocument/didChange"},
                                     {"params", {{"textDocument", {{"uri", kUri}, {"version", v}}},
                                                 {"contentChanges", {{{"range", range(1, 30, 1, 31)}, {"text", std::to_string(v)}}}}}}})
                                         .dump());
  s.send_raw(burst);
  const json p = s.diagnostics(kUri);
  EXPECT_EQ(p["version"], 6);
  EXPECT_EQ(p["diagnostics"], json::array());
}

TEST(LspDiagnostics, AWarningIsAWarning) {
  LspSession s;
  s.initialize();
  s.open(kUri,
         "version: 1\n"
         "scene:\n"
         "  - {kind: grid, counts: [2, 1, 1], spacing: [1, 2, 1], child: {kind: point, radius: 0.4}}\n");
  const json p = s.diagnostics(kUri);
  ASSERT_EQ(p["diagnostics"].size(), 1u) << p.dump(2);
  EXPECT_EQ(p["diagnostics"][0]["code"], "has-no-effect");
  EXPECT_EQ(p["diagnostics"][0]["severity"], 2);
  EXPECT_EQ(p["diagnostics"][0]["range"], range(2, 49, 2, 50));
}

TEST(LspDiagnostics, AJsonFileIsReadAsStrictJson) {
  LspSession s;
  s.initialize();
  const std::string uri = "file:///tmp/spec.json";
  s.open(uri, "{\"version\": 1, \"scene\": [{\"kind\": point}]}");
  const json p = s.diagnostics(uri);
  ASSERT_EQ(p["diagnostics"].size(), 1u) << p.dump(2);
  EXPECT_EQ(p["diagnostics"][0]["code"], "syntax-error");
  EXPECT_EQ(p["diagnostics"][0]["range"]["start"], position(0, 34));
}

// --- Hover ----------------------------------------------------------------------------

const std::string kSpec =
    "version: 1\n"
    "mesh: {quality: draft}\n"
    "scene:\n"
    "  - kind: stomphia_coccinea\n"
    "    name: anemone\n"
    "    seed: 2\n"
    "    tentacles: {length: 1.2, margin_bend: 100}\n"
    "  - kind: dermasterias_imbricata\n"
    "    name: star\n"
    "    transform: {translate: [11, 1.5, 0.8]}\n"
    "    arms: {bend: 10}\n"
    "contact:\n"
    "  - between: [anemone, star]\n"
    "    firm: star\n";

TEST(LspHover, AKeyShowsItsDescriptionTypeRangeAndDefault) {
  LspSession s;
  s.initialize();
  s.open(kUri, kSpec);
  const json r = s.request("textDocument/hover", at(1, 9));  // on "quality"
  const std::string text = hover_text(r);
  EXPECT_NE(text.find("Preset: draft, preview or final."), std::string::npos) << text;
  EXPECT_NE(text.find("one of 'draft', 'preview', 'final'"), std::string::npos) << "the allowed values: " << text;
  EXPECT_NE(text.find("Default: `preview`"), std::string::npos) << text;
  EXPECT_NE(text.find("`/mesh/quality`"), std::string::npos) << text;
  EXPECT_EQ(r["result"]["range"], range(1, 7, 1, 14));
  // A number's range; the value under the cursor shows its key's words.
  const std::string length = hover_text(s.request("textDocument/hover", at(6, 25)));  // on 1.2
  EXPECT_NE(length.find("Length of the outermost cycle's tentacles"), std::string::npos) << length;
  EXPECT_NE(length.find("more than 0 and at most 10"), std::string::npos) << length;
  EXPECT_NE(length.find("Default: `1.1`"), std::string::npos) << length;
  EXPECT_TRUE(s.request("textDocument/hover", at(6, 3))["result"].is_null()) << "the blanks before a key";
}

TEST(LspHover, AKindShowsTheKindsDescription) {
  LspSession s;
  s.initialize();
  s.open(kUri, kSpec);
  const std::string text = hover_text(s.request("textDocument/hover", at(7, 14)));
  EXPECT_NE(text.find("The leather star Dermasterias imbricata"), std::string::npos) << text;
}

TEST(LspHover, ACreatureParameterNamesThePapersSection) {
  LspSession s;
  s.initialize();
  s.open(kUri, kSpec);
  // tentacles/length takes its group's section; margin_bend has its own; arms/bend its own.
  const std::string length = hover_text(s.request("textDocument/hover", at(6, 17)));
  EXPECT_NE(length.find("Paper: section 5.1, The Tentacles (figures 6 and 7)"), std::string::npos) << length;
  const std::string bend = hover_text(s.request("textDocument/hover", at(6, 30)));
  EXPECT_NE(bend.find("Paper: section 5.1, Anemone Deformations"), std::string::npos) << bend;
  const std::string arms = hover_text(s.request("textDocument/hover", at(10, 12)));
  EXPECT_NE(arms.find("Paper: section 5.2, the second leather star, its legs slightly bent (figure 13)"), std::string::npos)
      << arms;
  const std::string seed = hover_text(s.request("textDocument/hover", at(5, 5)));
  EXPECT_NE(seed.find("Seed of this creature's noise"), std::string::npos) << seed;
  EXPECT_EQ(seed.find("Paper:"), std::string::npos) << "the seed models no section: " << seed;
  const std::string translate = hover_text(s.request("textDocument/hover", at(9, 17)));
  EXPECT_NE(translate.find("Translation."), std::string::npos) << translate;
  EXPECT_EQ(translate.find("Paper:"), std::string::npos) << translate;
}

// --- Completion -----------------------------------------------------------------------

TEST(LspCompletion, KeysAllowedAtTheCursorLessThosePresent) {
  LspSession s;
  s.initialize();
  const std::string text =
      "version: 1\n"
      "scene:\n"
      "  - kind: point\n"
      "    radius: 1\n"
      "    ra\n";
  s.open(kUri, text);
  const std::vector<std::string> keys = labels(s.request("textDocument/completion", at(4, 6)));
  EXPECT_TRUE(has(keys, "centre") && has(keys, "kernel") && has(keys, "transform") && has(keys, "name")) << json(keys).dump();
  EXPECT_FALSE(has(keys, "radius") || has(keys, "kind")) << "present already: " << json(keys).dump();
  EXPECT_FALSE(has(keys, "ring_radius")) << "a circle's, not a point's: " << json(keys).dump();
  const json item = s.request("textDocument/completion", at(4, 6))["result"]["items"][0];
  EXPECT_EQ(item["textEdit"]["range"], range(4, 4, 4, 6)) << "replaces the word typed";
  const std::string other = "file:///tmp/other.yaml";
  s.open(other, "version: 1\nscene: [{kind: point, radius: 1}]\n\n");
  const std::vector<std::string> top =
      labels(s.request("textDocument/completion", {{"textDocument", {{"uri", other}}}, {"position", position(2, 0)}}));
  EXPECT_TRUE(has(top, "mesh") && has(top, "contact") && has(top, "units")) << json(top).dump();
  EXPECT_FALSE(has(top, "version") || has(top, "scene")) << json(top).dump();
}

TEST(LspCompletion, KindsAndEnumValues) {
  LspSession s;
  s.initialize();
  const std::string text =
      "version: 1\n"
      "mesh: {quality: }\n"
      "scene:\n"
      "  - kind: point\n"
      "    kernel: \n"
      "  - kind: stomphia_coccinea\n"
      "    body: {form: sm}\n"
      "  - kind: po\n"
      "  - \n";
  s.open(kUri, text);
  const std::vector<std::string> kinds = labels(s.request("textDocument/completion", at(7, 12)));
  EXPECT_TRUE(has(kinds, "point") && has(kinds, "stomphia_coccinea") && has(kinds, "phyllotaxis")) << json(kinds).dump();
  EXPECT_FALSE(has(kinds, "affine")) << "a spec writes transform instead";
  EXPECT_EQ(labels(s.request("textDocument/completion", at(1, 16))), (std::vector<std::string>{"draft", "preview", "final"}));
  EXPECT_EQ(labels(s.request("textDocument/completion", at(4, 12))), (std::vector<std::string>{"wyvill", "soft_objects"}));
  EXPECT_EQ(labels(s.request("textDocument/completion", at(6, 18))), (std::vector<std::string>{"smooth", "paper"}));
  EXPECT_EQ(labels(s.request("textDocument/completion", at(8, 4))), (std::vector<std::string>{"kind"}))
      << "a new item's first key";
}

TEST(LspCompletion, TheSceneItemsNamesInAContact) {
  LspSession s;
  s.initialize();
  std::string text = kSpec;
  text.replace(text.find("firm: star"), 10, "firm: ");
  s.open(kUri, text);
  EXPECT_EQ(labels(s.request("textDocument/completion", at(13, 10))), (std::vector<std::string>{"anemone", "star"}));
}

// --- Definition -----------------------------------------------------------------------

TEST(LspDefinition, ANameInAContactGoesToTheItemsName) {
  LspSession s;
  s.initialize();
  s.open(kUri, kSpec);
  json r = s.request("textDocument/definition", at(12, 16));  // "anemone" in between
  EXPECT_EQ(r["result"], json({{"uri", kUri}, {"range", range(4, 10, 4, 17)}})) << r.dump();
  r = s.request("textDocument/definition", at(13, 12));  // "star" in firm
  EXPECT_EQ(r["result"], json({{"uri", kUri}, {"range", range(8, 10, 8, 14)}})) << r.dump();
  EXPECT_TRUE(s.request("textDocument/definition", at(4, 12))["result"].is_null()) << "a name is no reference";
}

TEST(LspDefinition, ABedsSubstrateGoesToTheItemsName) {
  LspSession s;
  s.initialize();
  const std::string text =
      "version: 1\n"
      "scene:\n"
      "  - kind: point\n"
      "    name: rock\n"
      "    radius: 10\n"
      "  - kind: bed\n"
      "    name: bed\n"
      "    onto: rock\n"
      "    species:\n"
      "      - {name: blob, count: 3, template: {kind: point, radius: 0.5}}\n";
  s.open(kUri, text);
  const json r = s.request("textDocument/definition", at(7, 12));  // "rock" in onto
  EXPECT_EQ(r["result"], json({{"uri", kUri}, {"range", range(3, 10, 3, 14)}})) << r.dump();
  EXPECT_EQ(labels(s.request("textDocument/completion", at(7, 10))), (std::vector<std::string>{"rock", "bed"}));
}

}  // namespace
}  // namespace reef
