#include "reef/compiler/lsp/server.hpp"

#include <cstdint>
#include <limits>
#include <stdexcept>

#include "reef/compiler/lsp/language.hpp"
#include "reef/compiler/lsp/transport.hpp"
#include "reef/compiler/source/excerpt.hpp"
#include "reef/compiler/version.hpp"

namespace reef::compiler::lsp {

using nlohmann::json;

namespace {

// JSON-RPC's error codes, and the LSP's for a request before initialize.
constexpr int kParseError = -32700, kInvalidRequest = -32600, kMethodNotFound = -32601, kInvalidParams = -32602,
              kInternalError = -32603, kServerNotInitialized = -32002;

struct RpcError : std::runtime_error {
  int code;
  RpcError(int c, const std::string& what) : std::runtime_error(what), code(c) {}
};

json error_response(const json& id, int code, const std::string& message) {
  return {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}};
}

json notification_message(const std::string& method, json params) {
  return {{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}};
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A file: URI's path, percent-decoded; any other URI as it is (its name still tells JSON from YAML).
std::string path_of(const std::string& uri) {
  const std::string scheme = "file://";
  if (uri.rfind(scheme, 0) != 0) return uri;
  std::string out;
  for (std::size_t i = scheme.size(); i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex_digit(uri[i + 1]) >= 0 && hex_digit(uri[i + 2]) >= 0) {
      out += static_cast<char>(hex_digit(uri[i + 1]) * 16 + hex_digit(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// A position's line or character: an integer from 0 (a float would not convert safely).
int counted(const json& j) {
  if (!j.is_number_integer() || j.get<std::int64_t>() < 0 || j.get<std::int64_t>() > std::numeric_limits<int>::max())
    throw RpcError(kInvalidParams, "a position's line and character are integers from 0, found " + j.dump());
  return static_cast<int>(j.get<std::int64_t>());
}

long long version_of(const json& text_document) {
  const json& v = text_document.at("version");
  if (!v.is_number_integer()) throw RpcError(kInvalidParams, "a document's version is an integer, found " + v.dump());
  return v.get<long long>();
}

TextPosition position_of(const json& params) {
  const json& p = params.at("position");
  return {counted(p.at("line")), counted(p.at("character"))};
}

// The byte offset of an LSP position in `text`; a character past its line's end is the end.
std::size_t offset_of(const std::string& text, const json& position) {
  const int line = counted(position.at("line")), character = counted(position.at("character"));
  std::size_t begin = 0;
  for (int n = 0; n < line; ++n) {
    const std::size_t nl = text.find('\n', begin);
    if (nl == std::string::npos) return text.size();
    begin = nl + 1;
  }
  std::size_t end = std::min(text.find('\n', begin), text.size());
  if (end > begin && text[end - 1] == '\r') --end;
  const std::string_view view(text.data() + begin, end - begin);
  return begin + std::min(static_cast<std::size_t>(byte_column_at_utf16(view, character) - 1), view.size());
}

void apply_change(std::string& text, const json& change) {
  const std::string replacement = change.at("text").get<std::string>();
  if (!change.contains("range")) {
    text = replacement;
    return;
  }
  const std::size_t from = offset_of(text, change["range"].at("start")), to = offset_of(text, change["range"].at("end"));
  if (to < from) throw RpcError(kInvalidParams, "a change's range ends before it starts");
  text.replace(from, to - from, replacement);
}

}  // namespace

json Server::framing_error(const std::string& why) const {
  return error_response(nullptr, kParseError, "cannot read a message: " + why);
}

json Server::initialize_result() const {
  return {{"capabilities",
           {{"textDocumentSync", {{"openClose", true}, {"change", 2}}},  // 2: incremental
            {"hoverProvider", true},
            {"completionProvider", {{"resolveProvider", false}}},
            {"definitionProvider", true}}},
          {"serverInfo", {{"name", "reefc"}, {"version", std::string(kReefVersion)}}}};
}

Server::Document& Server::document(const json& params) {
  const std::string uri = params.at("textDocument").at("uri").get<std::string>();
  const auto it = documents_.find(uri);
  if (it == documents_.end()) throw RpcError(kInvalidParams, "the document " + uri + " is not open");
  return it->second;
}

std::vector<json> Server::handle(const std::string& body) {
  json msg;
  try {
    msg = json::parse(body);
  } catch (const json::parse_error& e) {
    return {error_response(nullptr, kParseError, std::string("the message is not JSON: ") + e.what())};
  }
  if (!msg.is_object())
    return {error_response(nullptr, kInvalidRequest,
                           msg.is_array() ? "a batch of messages: the LSP sends one at a time" : "a message is a JSON object")};
  const bool has_id = msg.contains("id");
  const json id = has_id ? msg["id"] : json(nullptr);
  if (has_id && !id.is_number_integer() && !id.is_string())
    return {error_response(nullptr, kInvalidRequest, "a request's id is an integer or a string")};
  if (!msg.contains("jsonrpc") || msg["jsonrpc"] != "2.0")
    return {error_response(id, kInvalidRequest, "a message says \"jsonrpc\": \"2.0\"")};
  if (!msg.contains("method")) {
    if (has_id && (msg.contains("result") || msg.contains("error"))) return {};  // an answer to a request of ours (none)
    return {error_response(id, kInvalidRequest, "a request or notification has a method")};
  }
  if (!msg["method"].is_string()) return {error_response(id, kInvalidRequest, "a method is a string")};
  const std::string method = msg["method"].get<std::string>();
  // No params, or null (shutdown's and exit's): an empty object.
  const json params = msg.contains("params") && !msg["params"].is_null() ? msg["params"] : json::object();
  std::vector<json> out;
  if (!has_id) {
    notification(method, params, out);
    return out;
  }
  if (!initialized_ && method != "initialize")
    return {error_response(id, kServerNotInitialized, "the server is not initialized: send initialize first")};
  if (shut_down_) return {error_response(id, kInvalidRequest, "the server is shut down: only exit may follow")};
  // Edits read in a burst are published before a request is answered: a client that
  // keeps asking does not starve them.
  out = publish();
  try {
    if (!params.is_object()) throw RpcError(kInvalidParams, "params is an object");
    out.push_back({{"jsonrpc", "2.0"}, {"id", id}, {"result", request(method, params)}});
  } catch (const RpcError& e) {
    out.push_back(error_response(id, e.code, e.what()));
  } catch (const json::exception& e) {
    out.push_back(error_response(id, kInvalidParams, std::string("invalid params for ") + method + ": " + e.what()));
  } catch (const std::exception& e) {
    out.push_back(error_response(id, kInternalError, std::string("internal error, a bug in Reef: ") + e.what()));
  }
  return out;
}

json Server::request(const std::string& method, const json& params) {
  if (method == "initialize") {
    if (initialized_) throw RpcError(kInvalidRequest, "initialize was sent already");
    initialized_ = true;
    return initialize_result();
  }
  if (method == "shutdown") {
    shut_down_ = true;
    return nullptr;
  }
  if (method == "textDocument/hover") {
    const Document& d = document(params);
    return hover_at(d.text, d.name, position_of(params));
  }
  if (method == "textDocument/completion") {
    const Document& d = document(params);
    return completion_at(d.text, d.name, position_of(params));
  }
  if (method == "textDocument/definition") {
    const Document& d = document(params);
    return definition_at(d.text, d.name, params["textDocument"]["uri"].get<std::string>(), position_of(params));
  }
  throw RpcError(kMethodNotFound, "reefc lsp has no method '" + method + "'");
}

void Server::notification(const std::string& method, const json& params, std::vector<json>& out) {
  if (method == "exit") {
    exited_ = true;
    return;
  }
  if (!initialized_ || shut_down_) return;  // dropped, as the protocol says
  try {
    if (!params.is_object()) throw RpcError(kInvalidParams, "params is an object");
    if (method == "textDocument/didOpen") {
      const json& td = params.at("textDocument");
      const std::string uri = td.at("uri").get<std::string>();
      documents_[uri] = {td.at("text").get<std::string>(), path_of(uri), version_of(td), true};
    } else if (method == "textDocument/didChange") {
      Document& d = document(params);
      const long long version = version_of(params["textDocument"]);
      std::string text = d.text;  // all the changes or none
      for (const json& change : params.at("contentChanges")) apply_change(text, change);
      d.text = std::move(text);
      d.version = version;
      d.stale = true;
    } else if (method == "textDocument/didClose") {
      const std::string uri = params.at("textDocument").at("uri").get<std::string>();
      if (documents_.erase(uri))
        out.push_back(notification_message("textDocument/publishDiagnostics", {{"uri", uri}, {"diagnostics", json::array()}}));
    }
    // Any other notification (initialized, didSave, $/cancelRequest, ...) needs nothing.
  } catch (const std::exception& e) {
    // A notification has no answer: the client's log says why it was ignored.
    out.push_back(notification_message("window/logMessage",
                                       {{"type", 1}, {"message", "reefc lsp ignored a " + method + " notification: " + e.what()}}));
  }
}

std::vector<json> Server::publish() {
  std::vector<json> out;
  for (auto& [uri, d] : documents_) {
    if (!d.stale) continue;
    d.stale = false;
    out.push_back(notification_message("textDocument/publishDiagnostics",
                                       {{"uri", uri}, {"version", d.version}, {"diagnostics", diagnostics_of(d.text, d.name)}}));
  }
  return out;
}

int serve(int in_fd, int out_fd) {
  MessageReader reader(in_fd);
  Server server;
  const auto send = [&](const std::vector<json>& messages) {
    for (const json& m : messages)
      if (!write_message(out_fd, m.dump(-1, ' ', false, json::error_handler_t::replace))) return false;
    return true;
  };
  while (!server.exited()) {
    const MessageReader::Frame frame = reader.next();
    if (frame.end) break;
    if (!send(frame.body ? server.handle(*frame.body) : std::vector<json>{server.framing_error(frame.error)})) break;
    // A burst of edits is read to its end before its diagnostics: the last text's only.
    if (!reader.input_waiting() && !send(server.publish())) break;
  }
  return server.exit_code();
}

}  // namespace reef::compiler::lsp
