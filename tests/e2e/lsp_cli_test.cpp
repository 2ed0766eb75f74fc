// `reefc lsp` as an editor starts it: a process on a pair of pipes, its exit codes, and
// malformed input of every kind answered with the protocol's errors, never a crash.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/lsp_session.hpp"

namespace reef {
namespace {

using nlohmann::json;
using test::LspSession;

TEST(LspCli, ServesAnEditorsSessionAndExitsZeroAfterShutdown) {
  LspSession s(LspSession::Server::reefc);
  s.initialize();
  const std::string uri = "file:///tmp/reefc_lsp_cli.yaml";
  s.open(uri, "version: 1\nscene:\n  - {kind: pont, radius: 1}\n");
  const json p = s.diagnostics(uri);
  ASSERT_EQ(p["diagnostics"].size(), 1u) << p.dump(2);
  EXPECT_EQ(p["diagnostics"][0]["code"], "enum-mismatch");
  EXPECT_EQ(p["diagnostics"][0]["range"], json::parse(R"({"start": {"line": 2, "character": 11}, "end": {"line": 2, "character": 15}})"));
  const json hover = s.request("textDocument/hover", {{"textDocument", {{"uri", uri}}}, {"position", {{"line", 2}, {"character", 6}}}});
  EXPECT_NE(hover["result"]["contents"]["value"].get<std::string>().find("What the item is."), std::string::npos) << hover.dump();
  EXPECT_TRUE(s.request("shutdown", nullptr)["result"].is_null());
  s.notify("exit", nullptr);
  EXPECT_EQ(s.finish(), 0);
}

TEST(LspCli, MalformedInputNeverCrashesIt) {
  const std::vector<std::string> inputs = {
      "",
      "garbage with no header at all",
      "Content-Length: 5\r\n\r\n{\"a\":",
      "Content-Length: 999999999999\r\n\r\nabc",
      "Content-Length: -3\r\n\r\n",
      "Content-Length: 2\r\n\r\n[]",
      "Content-Length: 4\r\n\r\nnull",
      "Content-Length: 3\r\n\r\n\xff\xfe\xfd",
      "\r\n\r\n\r\n\r\n",
      std::string(20000, 'x'),
      LspSession::frame(R"({"jsonrpc":"2.0","id":1,"method":"initialize","params":{}})") +
          LspSession::frame(R"({"jsonrpc":"2.0","method":"textDocument/didOpen","params":{"textDocument":{"uri":"file:///a.yaml","version":1,"text":"version: [\u0000"}}})") +
          LspSession::frame(R"({"jsonrpc":"2.0","method":"textDocument/didChange","params":{"textDocument":{"uri":"file:///a.yaml","version":2},"contentChanges":[{"range":{"start":{"line":90,"character":4},"end":{"line":0,"character":0}},"text":"x"}]}})") +
          LspSession::frame(R"({"jsonrpc":"2.0","id":2,"method":"textDocument/completion","params":{"textDocument":{"uri":"file:///a.yaml"},"position":{"line":2000000000,"character":2000000000}}})") +
          LspSession::frame(R"({"jsonrpc":"2.0","id":3,"method":"textDocument/hover","params":{"textDocument":{"uri":"file:///a.yaml"},"position":{"line":0,"character":1e300}}})"),
  };
  for (const std::string& input : inputs) {
    LspSession s(LspSession::Server::reefc);
    s.send_raw(input);
    // Every answer is a JSON-RPC message; an error carries one of the protocol's codes.
    const int code = s.finish();
    EXPECT_EQ(code, 1) << "no shutdown came, so 1 (a crash is 128 and more, a bug 3), for: " << input.substr(0, 80);
    for (json m = s.next(); !m.is_null(); m = s.next()) {
      EXPECT_EQ(m["jsonrpc"], "2.0") << m.dump();
      if (m.contains("error")) {
        EXPECT_TRUE(m["error"]["code"] == -32700 || m["error"]["code"] == -32600 || m["error"]["code"] == -32602 ||
                    m["error"]["code"] == -32002)
            << m.dump();
      }
    }
  }
}

}  // namespace
}  // namespace reef
