#pragma once
// A language client's end of reefc lsp, for tests: frames JSON-RPC messages to the server
// and reads its answers, keeping the notifications that come before an awaited answer. The
// server runs in this process (lsp::serve on a thread, over pipes) or as `reefc lsp`.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <deque>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "reef/compiler/lsp/server.hpp"
#include "reef/compiler/lsp/transport.hpp"
#include "support/paths.hpp"

namespace reef::test {

class LspSession {
 public:
  using json = nlohmann::json;
  enum class Server { in_process, reefc };

  explicit LspSession(Server where = Server::in_process) {
    ::signal(SIGPIPE, SIG_IGN);
    int to[2], from[2];
    if (::pipe(to) != 0 || ::pipe(from) != 0) throw std::runtime_error("pipe");
    in_ = to[1];
    out_ = from[0];
    if (where == Server::in_process) {
      thread_ = std::thread([this, r = to[0], w = from[1]] {
        code_ = compiler::lsp::serve(r, w);
        ::close(w);
        ::close(r);
      });
    } else {
      pid_ = ::fork();
      if (pid_ == 0) {
        ::dup2(to[0], 0);
        ::dup2(from[1], 1);
        for (int fd : {to[0], to[1], from[0], from[1]}) ::close(fd);
        ::execl(REEF_REEFC, "reefc", "lsp", static_cast<char*>(nullptr));
        ::_exit(127);
      }
      ::close(to[0]);
      ::close(from[1]);
    }
    reader_.emplace(out_);
  }
  LspSession(const LspSession&) = delete;
  LspSession& operator=(const LspSession&) = delete;
  ~LspSession() {
    finish();
    ::close(out_);
  }

  static std::string frame(const std::string& body) {
    return "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  }
  void send_raw(const std::string& bytes) {
    for (std::size_t done = 0; done < bytes.size();) {
      const ssize_t n = ::write(in_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }
  void send(const json& message) { send_raw(frame(message.dump())); }
  void notify(const std::string& method, const json& params) {
    send({{"jsonrpc", "2.0"}, {"method", method}, {"params", params}});
  }
  // Sends a request; its id.
  int ask(const std::string& method, const json& params) {
    send({{"jsonrpc", "2.0"}, {"id", ++id_}, {"method", method}, {"params", params}});
    return id_;
  }

  // The next message from the server, kept ones first; null after 20 s or at the end.
  json next() {
    if (!kept_.empty()) {
      json m = kept_.front();
      kept_.pop_front();
      return m;
    }
    return read();
  }
  // The answer to request `id`; the notifications before it are kept for next().
  json answer(int id) {
    for (std::size_t i = 0; i < kept_.size(); ++i)
      if (kept_[i].contains("id") && kept_[i]["id"] == id) {
        json m = kept_[i];
        kept_.erase(kept_.begin() + static_cast<std::ptrdiff_t>(i));
        return m;
      }
    while (true) {
      json m = read();
      if (m.is_null() || (m.contains("id") && m["id"] == id)) return m;
      kept_.push_back(m);
    }
  }
  json request(const std::string& method, const json& params) { return answer(ask(method, params)); }
  // The next diagnostics published for `uri` (its params), skipping other notifications.
  json diagnostics(const std::string& uri) {
    while (true) {
      json m = next();
      if (m.is_null()) return m;
      if (m.value("method", "") == "textDocument/publishDiagnostics" && m["params"]["uri"] == uri) return m["params"];
    }
  }
  void initialize() {
    const json r = request("initialize", {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", json::object()}});
    ASSERT_TRUE(r.contains("result")) << r.dump();
    notify("initialized", json::object());
  }
  void open(const std::string& uri, const std::string& text, int version = 1) {
    notify("textDocument/didOpen", {{"textDocument", {{"uri", uri}, {"languageId", "yaml"}, {"version", version}, {"text", text}}}});
  }

  // Ends the input and waits for the server: its exit code.
  int finish() {
    if (in_ >= 0) ::close(in_);
    in_ = -1;
    if (thread_.joinable()) thread_.join();
    if (pid_ > 0) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      pid_ = -1;
    }
    return code_;
  }

 private:
  json read() {
    if (!reader_->input_waiting()) {
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, 20000) <= 0) {
        ADD_FAILURE() << "no message from the server within 20 s";
        return nullptr;
      }
    }
    const compiler::lsp::MessageReader::Frame f = reader_->next();
    if (!f.body) return nullptr;
    return json::parse(*f.body);
  }

  int in_ = -1, out_ = -1, id_ = 0, code_ = -1;
  pid_t pid_ = -1;
  std::thread thread_;
  std::optional<compiler::lsp::MessageReader> reader_;
  std::deque<json> kept_;
};

}  // namespace reef::test
