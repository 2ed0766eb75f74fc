#include "reef/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

namespace reef {

namespace {
namespace fs = std::filesystem;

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

fs::path folder_of(const fs::path& target) { return target.has_parent_path() ? target.parent_path() : fs::path("."); }
}  // namespace

namespace {
bool g_unnamed_files = true;

// The private name a finished file takes before it moves over the target.
fs::path private_name(const fs::path& target, const std::string& tail) {
  // Built by appending: g++ 12 warns falsely (-Wrestrict) on a chain of string +.
  std::string name = ".";
  name += target.filename().string();
  name += ".reef-";
  name += tail;
  return folder_of(target) / name;
}

// What `from` holds appended to `to` (an AtomicFile or a DescriptorSink, whose status is
// `status`), the first failure of either kept.
template <class Sink>
void copy_into(Sink& to, Status& status, const AtomicFile& from) {
  if (!status.ok()) return;
  const Status read = from.read_back([&](std::span<const unsigned char> bytes) {
    to.append(bytes);
    return status.ok();
  });
  if (!read.ok() && status.ok()) status = read;
}
}  // namespace

void AtomicFile::use_unnamed_files(bool on) { g_unnamed_files = on; }

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const fs::path dir = folder_of(path_);
  fd_ = g_unnamed_files ? ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0644) : -1;
  // A file system without unnamed files (NFS, some FUSE ones; EISDIR from an old kernel):
  // a named one beside the target, removed unless it is committed.
  if (fd_ < 0 && (!g_unnamed_files || errno == EOPNOTSUPP || errno == EISDIR)) {
    // Opened as the unnamed one is, so that the umask gives both the same permissions.
    static std::atomic<unsigned> counter{0};
    for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
      const std::string name =
          private_name(fs::path(path_), std::to_string(::getpid()) + "-" + std::to_string(counter++)).string();
      fd_ = ::open(name.c_str(), O_CREAT | O_EXCL | O_RDWR | O_CLOEXEC, 0644);
      if (fd_ >= 0) named_ = name;
      else if (errno != EEXIST) break;
    }
  }
  if (fd_ < 0) status_ = io_error("write into folder", dir.string());
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!named_.empty()) ::unlink(named_.c_str());
}

void AtomicFile::fail(const std::string& what, const std::string& path) {
  if (status_.ok()) status_ = io_error(what, path);
}

void AtomicFile::append(std::span<const unsigned char> bytes) {
  if (!status_.ok()) return;
  if (!write_all(fd_, bytes)) return fail("write", path_);
  size_ += bytes.size();
}

Status AtomicFile::read_back(const std::function<bool(std::span<const unsigned char>)>& each) const {
  if (!status_.ok()) return status_;
  std::vector<unsigned char> chunk(std::size_t(1) << 20);
  for (std::size_t at = 0; at < size_;) {
    const ssize_t n = ::pread(fd_, chunk.data(), std::min(chunk.size(), size_ - at), off_t(at));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return io_error("read back", path_);
    if (n == 0) return Status::error(StatusCode::io_error, "cannot read back '" + path_ + "': it is shorter than was written");
    if (!each(std::span(chunk.data(), std::size_t(n)))) break;
    at += std::size_t(n);
  }
  return {};
}

void AtomicFile::append_file(const AtomicFile& from) { copy_into(*this, status_, from); }

void DescriptorSink::append(std::span<const unsigned char> bytes) {
  if (status_.ok() && !write_all(fd_, bytes)) status_ = io_error("write", name_);
}

void DescriptorSink::append_file(const AtomicFile& from) { copy_into(*this, status_, from); }

Status AtomicFile::commit() {
  if (!status_.ok()) return status_;
  if (::fsync(fd_) != 0) {
    fail("write", path_);
    return status_;
  }
  // Give the finished file a private name (a named one has it), then move it over the
  // target in one step.
  const fs::path target(path_);
  fs::path temp = named_;
  if (named_.empty()) {
    const std::string proc = "/proc/self/fd/" + std::to_string(fd_);
    temp = private_name(target, std::to_string(::getpid()));
    ::unlink(temp.c_str());
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, temp.c_str(), AT_SYMLINK_FOLLOW) != 0) {
      fail("name", temp.string());
      return status_;
    }
  }
  ::close(fd_);
  fd_ = -1;
  named_.clear();
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    fail("replace", path_);
    ::unlink(temp.c_str());
  }
  return status_;
}

Status write_file_atomically(const std::string& path, std::span<const unsigned char> bytes) {
  AtomicFile file(path);
  file.append(bytes);
  return file.commit();
}

}  // namespace reef
