#include "reef/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace reef {

namespace {
Status io_error(const std::string& what, const std::string& path) {
  return Status::error(StatusCode::io_error, "cannot " + what + " '" + path + "': " + std::strerror(errno));
}

bool write_all(int fd, std::span<const unsigned char> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}
}  // namespace

Status write_file_atomically(const std::string& path, std::span<const unsigned char> bytes) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) return io_error("write into folder", dir.string());
  if (!write_all(fd, bytes) || ::fsync(fd) != 0) {
    const Status s = io_error("write", path);
    ::close(fd);
    return s;
  }
  // Give the finished file a private name, then move it over the target in one step.
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  // Built by appending: g++ 12 warns falsely (-Wrestrict) on a chain of string +.
  std::string name = ".";
  name += target.filename().string();
  name += ".reef-";
  name += std::to_string(::getpid());
  const fs::path temp = dir / name;
  ::unlink(temp.c_str());
  if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, temp.c_str(), AT_SYMLINK_FOLLOW) != 0) {
    const Status s = io_error("name", temp.string());
    ::close(fd);
    return s;
  }
  ::close(fd);
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    const Status s = io_error("replace", path);
    ::unlink(temp.c_str());
    return s;
  }
  return Status::success();
}

}  // namespace reef
