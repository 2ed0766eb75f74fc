#include "reef/compiler/source/input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>

namespace reef::compiler {

namespace {

std::string reason(int err) { return std::strerror(err); }

// What a file that is neither regular nor a pipe is, for the message refusing it.
const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return nullptr;  // read() says "Is a directory" itself
  if (S_ISCHR(mode)) return "a character device, not a file";
  if (S_ISBLK(mode)) return "a block device, not a file";
  if (S_ISSOCK(mode)) return "a socket, not a file";
  return nullptr;
}

// Reads `fd` to its end, stopping one byte past the limit.
SourceRead read_bounded(int fd, std::size_t max_bytes, std::size_t known_size) {
  SourceRead out;
  std::string bytes;
  bytes.reserve(std::min(known_size, max_bytes) + 1);
  char buf[1 << 16];
  for (;;) {
    const std::size_t room = max_bytes + 1 - bytes.size();
    const ssize_t n = ::read(fd, buf, std::min(sizeof buf, room));
    if (n < 0) {
      if (errno == EINTR) continue;
      out.error = reason(errno);
      return out;
    }
    if (n == 0) break;
    bytes.append(buf, static_cast<std::size_t>(n));
    if (bytes.size() > max_bytes) {
      out.too_large = true;
      out.size = std::max(known_size, bytes.size());
      return out;
    }
  }
  out.size = bytes.size();
  out.text = std::move(bytes);
  return out;
}

SourceRead read_fd(int fd, std::size_t max_bytes, bool named) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    SourceRead out;
    out.error = reason(errno);
    return out;
  }
  // stdin may be a terminal (a person typing); a named device is refused before any read.
  if (const char* kind = kind_of(st.st_mode); kind && (named || !S_ISCHR(st.st_mode))) {
    SourceRead out;
    out.error = kind;
    return out;
  }
  const std::size_t known = S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size) : 0;
  return read_bounded(fd, max_bytes, known);
}

}  // namespace

SourceRead read_source(const std::string& path, std::size_t max_bytes) {
  if (path == "-") {
    static std::mutex mutex;
    static std::optional<SourceRead> stdin_read;
    const std::lock_guard lock(mutex);
    if (!stdin_read) stdin_read = read_fd(STDIN_FILENO, max_bytes, false);
    return *stdin_read;
  }
  // A device is refused before it is opened: opening some has effects of its own.
  struct stat st {};
  SourceRead out;
  if (::stat(path.c_str(), &st) == 0) {
    if (const char* kind = kind_of(st.st_mode)) {
      out.error = kind;
      return out;
    }
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    out.error = reason(errno);
    return out;
  }
  out = read_fd(fd, max_bytes, true);
  ::close(fd);
  return out;
}

std::string source_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

}  // namespace reef::compiler
