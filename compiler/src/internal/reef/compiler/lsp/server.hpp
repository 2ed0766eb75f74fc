#pragma once
// reefc lsp: the Language Server Protocol over JSON-RPC 2.0, one message at a time. The
// documents the editor opens are kept as it edits them (whole or by ranges), and each
// change's diagnostics are published once the messages waiting have been read (or before
// the next request is answered).
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace reef::compiler::lsp {

class Server {
 public:
  // One message's body: the messages to send in answer (a response, notifications).
  std::vector<nlohmann::json> handle(const std::string& body);
  // A message that could not be framed (transport.hpp's error): a parse error to send.
  nlohmann::json framing_error(const std::string& why) const;
  // The diagnostics of every document changed since they were last published.
  std::vector<nlohmann::json> publish();
  // After `exit`: the process's exit code (0 when shutdown came first, else 1).
  bool exited() const { return exited_; }
  int exit_code() const { return shut_down_ ? 0 : 1; }

 private:
  struct Document {
    std::string text, name;
    long long version = 0;
    bool stale = true;  // its diagnostics are owed
  };
  nlohmann::json request(const std::string& method, const nlohmann::json& params);
  void notification(const std::string& method, const nlohmann::json& params, std::vector<nlohmann::json>& out);
  Document& document(const nlohmann::json& params);
  nlohmann::json initialize_result() const;

  std::map<std::string, Document> documents_;
  bool initialized_ = false, shut_down_ = false, exited_ = false;
};

// Serves on a pair of file descriptors until `exit` or the end of the input; the exit code.
int serve(int in_fd, int out_fd);

}  // namespace reef::compiler::lsp
