#include "reef/compiler/lsp/transport.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <string_view>

namespace reef::compiler::lsp {

namespace {

constexpr std::size_t kMaxHeader = 8192;
constexpr std::string_view kLength = "content-length:";

std::size_t find_ignoring_case(std::string_view text, std::string_view word, std::size_t from = 0) {
  for (std::size_t i = from; i + word.size() <= text.size(); ++i) {
    std::size_t k = 0;
    while (k < word.size() && std::tolower(static_cast<unsigned char>(text[i + k])) == word[k]) ++k;
    if (k == word.size()) return i;
  }
  return std::string_view::npos;
}

bool blank(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; });
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Header lines ("Name: value\r\n" each), as may come before Content-Length (Content-Type).
bool header_lines(std::string_view text) {
  if (text.size() < 2 || text.substr(text.size() - 2) != "\r\n") return false;
  for (std::size_t from = 0; from < text.size();) {
    const std::size_t eol = text.find("\r\n", from);
    const std::string_view line = text.substr(from, eol - from);
    const std::size_t colon = line.find(':');
    if (colon == 0 || colon == std::string_view::npos) return false;
    for (char c : line.substr(0, colon))
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') return false;
    from = eol + 2;
  }
  return true;
}

// What a header's bytes look like in a message: printable, and cut short.
std::string shown(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 40)) out += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  return s.size() > 40 ? out + "..." : out;
}

}  // namespace

bool MessageReader::fill() {
  if (ended_) return false;
  char chunk[65536];
  while (true) {
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n > 0) {
      buffer_.append(chunk, static_cast<std::size_t>(n));
      return true;
    }
    if (n < 0 && errno == EINTR) continue;
    ended_ = true;
    return false;
  }
}

bool MessageReader::input_waiting() const {
  if (!buffer_.empty()) return true;
  if (ended_) return false;
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0;  // a hang-up counts too: the next read sees the end
}

MessageReader::Frame MessageReader::header_error(std::string why, std::size_t skip) {
  buffer_.erase(0, skip);
  return {std::nullopt, std::move(why), false};
}

MessageReader::Frame MessageReader::next() {
  while (true) {
    const std::size_t end = buffer_.find("\r\n\r\n");
    if (end == std::string::npos) {
      if (buffer_.size() > kMaxHeader) {
        const std::size_t later = find_ignoring_case(buffer_, kLength, 1);
        return header_error("no blank line ends a message header within " + std::to_string(kMaxHeader) + " bytes",
                            later == std::string::npos ? buffer_.size() : later);
      }
      if (fill()) continue;
      if (blank(buffer_)) return {std::nullopt, {}, true};
      return header_error("the input ended inside a message header ('" + shown(buffer_) + "')", buffer_.size());
    }
    const std::string_view header(buffer_.data(), end);
    const std::size_t at = find_ignoring_case(header, kLength);
    if (at == std::string_view::npos)
      return header_error("a message header without Content-Length ('" + shown(header) + "')", end + 4);
    if (at > 0 && blank(header.substr(0, at))) {
      buffer_.erase(0, at);  // line breaks between messages
      continue;
    }
    if (at > 0 && !header_lines(header.substr(0, at)))
      return header_error("bytes before a message header ('" + shown(header.substr(0, at)) + "')", at);
    const std::size_t from = at + kLength.size();
    const std::string_view value = trimmed(header.substr(from, std::min(header.find("\r\n", from), header.size()) - from));
    if (value.empty() || value.size() > 15 ||
        !std::all_of(value.begin(), value.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return header_error("Content-Length is not a number of bytes: '" + shown(value) + "'", end + 4);
    const std::size_t length = std::stoull(std::string(value));
    const std::size_t body_at = end + 4;
    if (length > max_body_) {
      buffer_.erase(0, body_at);
      for (std::size_t left = length; left > 0;) {  // the body is skipped as it comes, never held
        const std::size_t take = std::min(left, buffer_.size());
        buffer_.erase(0, take);
        left -= take;
        if (left > 0 && !fill()) break;
      }
      return {std::nullopt,
              "a message of " + std::to_string(length) + " bytes, over the limit of " + std::to_string(max_body_), false};
    }
    while (buffer_.size() < body_at + length)
      if (!fill())
        return header_error("the input ended " + std::to_string(buffer_.size() - body_at) + " bytes into a message of " +
                                std::to_string(length),
                            buffer_.size());
    std::string body = buffer_.substr(body_at, length);
    buffer_.erase(0, body_at + length);
    return {std::move(body), {}, false};
  }
}

bool write_message(int fd, const std::string& body) {
  const std::string out = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  for (std::size_t done = 0; done < out.size();) {
    const ssize_t n = ::write(fd, out.data() + done, out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace reef::compiler::lsp
