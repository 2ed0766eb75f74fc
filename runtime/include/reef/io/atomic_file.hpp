#pragma once
#include <functional>
#include <span>
#include <string>

#include "reef/status.hpp"

namespace reef {

// Writes the whole file or nothing: the bytes go to an unnamed file in the target's
// folder, which only takes the target's name once complete. A crash, even kill -9,
// leaves no partial file and the earlier file intact (where unnamed files are not to be
// had, it may leave the hidden named one that AtomicFile says, never a partial target).
Status write_file_atomically(const std::string& path, std::span<const unsigned char> bytes);

// The same written in pieces: the bytes gather in an unnamed file in the target's folder,
// which takes the target's name at commit() and vanishes if it never comes (a failure, an
// exception, a crash or kill -9), leaving the earlier file intact. Where the folder's file
// system has no unnamed files (O_TMPFILE: NFS, some FUSE ones), they gather in a hidden
// named file beside the target (.NAME.reef-PID-N), removed on a failure or an exception;
// only a crash or a signal leaves it behind.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  // The first failure (opening, writing), or success.
  const Status& status() const { return status_; }
  std::size_t size() const { return size_; }
  void append(std::span<const unsigned char> bytes);
  // Everything `from` holds so far, from its start.
  void append_file(const AtomicFile& from);
  // Hands what it holds so far, from its start, to `each` in pieces (until `each` says
  // false); a failure to read it back, if any.
  Status read_back(const std::function<bool(std::span<const unsigned char>)>& each) const;
  // Flushed to disk, then given the target's name in one step; the first failure if any.
  Status commit();
  // For tests: false makes every later file a named one, as on a file system without
  // unnamed files. Not thread-safe; set it before any file is opened.
  static void use_unnamed_files(bool on);

 private:
  void fail(const std::string& what, const std::string& path);
  std::string path_;
  std::string named_;  // the named file's path, when unnamed files are not to be had
  int fd_ = -1;
  std::size_t size_ = 0;
  Status status_;
};

// The same appends to an open descriptor (standard output) as they come: nothing to name
// at the end, and what a failure leaves there is the reader's to judge.
class DescriptorSink {
 public:
  DescriptorSink(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
  const Status& status() const { return status_; }
  void append(std::span<const unsigned char> bytes);
  void append_file(const AtomicFile& from);
  // The first failure, if any.
  Status commit() const { return status_; }

 private:
  int fd_;
  std::string name_;
  Status status_;
};

}  // namespace reef
