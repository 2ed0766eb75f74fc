#pragma once
// The Language Server Protocol's base protocol on file descriptors: each message a
// "Content-Length: N" header block, a blank line, then N bytes of JSON.
#include <cstddef>
#include <optional>
#include <string>

namespace reef::compiler::lsp {

class MessageReader {
 public:
  // A body over `max_body` bytes is skipped (an error), not held.
  explicit MessageReader(int fd, std::size_t max_body = std::size_t(64) << 20) : fd_(fd), max_body_(max_body) {}

  struct Frame {
    std::optional<std::string> body;  // a whole message's body
    std::string error;                // or why the bytes read were no message (they are skipped)
    bool end = false;                 // or the input has ended
  };
  // The next message, framing error or end of input. After an error, reading resumes at the
  // next Content-Length header: the stream stays usable.
  Frame next();
  // Whether more input is waiting (read already, or readable now without blocking).
  bool input_waiting() const;

 private:
  bool fill();  // reads what is there (blocking until something is); false at the end
  Frame header_error(std::string why, std::size_t skip);
  int fd_;
  std::size_t max_body_;
  std::string buffer_;
  bool ended_ = false;
};

// Writes one message with its header; false when the other end is gone.
bool write_message(int fd, const std::string& body);

}  // namespace reef::compiler::lsp
