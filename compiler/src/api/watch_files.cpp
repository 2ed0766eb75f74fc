#include "reef/compiler/api/watch_files.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "reef/compiler/source/reader.hpp"

namespace reef::compiler {

namespace {

using std::chrono::milliseconds;
using std::chrono::steady_clock;

constexpr std::uint32_t kEvents = IN_CLOSE_WRITE | IN_MODIFY | IN_MOVED_TO | IN_MOVED_FROM | IN_CREATE | IN_DELETE |
                                  IN_ATTRIB | IN_DELETE_SELF | IN_MOVE_SELF;

milliseconds until(steady_clock::time_point then, steady_clock::time_point now) {
  return std::chrono::duration_cast<milliseconds>(then - now);
}

}  // namespace

SpecWatcher::SpecWatcher(std::string path, milliseconds quiet, milliseconds longest)
    : path_(std::move(path)), quiet_(quiet), longest_(longest) {
  const std::filesystem::path p(path_);
  folder_ = p.has_parent_path() ? p.parent_path().string() : ".";
  name_ = p.filename().string();
  if (::pipe2(wake_, O_CLOEXEC | O_NONBLOCK) != 0) wake_[0] = wake_[1] = -1;
  inotify_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  rewatch();
}

SpecWatcher::~SpecWatcher() {
  for (int fd : {inotify_, wake_[0], wake_[1]})
    if (fd >= 0) ::close(fd);
}

void SpecWatcher::stop() {
  stopped_ = true;
  if (wake_[1] >= 0 && ::write(wake_[1], "x", 1) < 0) {
    // A full pipe has woken the watcher already.
  }
}

void SpecWatcher::rewatch() {
  if (inotify_ >= 0) watch_ = ::inotify_add_watch(inotify_, folder_.c_str(), kEvents);
}

bool SpecWatcher::wait_for_events(milliseconds timeout) {
  pollfd fds[2] = {{wake_[0], POLLIN, 0}, {watch_ >= 0 ? inotify_ : -1, POLLIN, 0}};
  if (::poll(fds, 2, static_cast<int>(std::max<long>(1, timeout.count()))) <= 0 || !(fds[1].revents & POLLIN)) return false;
  // Whole events only, aligned as inotify(7) asks.
  alignas(inotify_event) char buf[16 * (sizeof(inotify_event) + 256)];
  bool touched = false;
  for (ssize_t n; (n = ::read(inotify_, buf, sizeof buf)) > 0;) {
    for (char* at = buf; at < buf + n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(at);
      at += sizeof(inotify_event) + e->len;
      // The folder itself went away or moved: watched again at the next read.
      if (e->mask & (IN_IGNORED | IN_DELETE_SELF | IN_MOVE_SELF)) {
        watch_ = -1;
        touched = true;
      } else if (e->len > 0 && name_ == e->name) {
        touched = true;
      }
    }
  }
  return touched;
}

bool SpecWatcher::changed(const SourceRead& read) const {
  return !last_ || read.text != last_->text || read.error != last_->error || read.too_large != last_->too_large;
}

std::optional<SourceRead> SpecWatcher::next() {
  bool burst = !last_;  // the first read at once
  auto first = steady_clock::now(), latest = first, last_read = first;
  for (;;) {
    if (stopped_) return std::nullopt;
    const auto now = steady_clock::now();
    // Without inotify's events every save is seen by reading, so more often.
    const milliseconds every(watch_ >= 0 ? 1000 : 250);
    const bool due = burst ? now - latest >= quiet_ || now - first >= longest_ : now - last_read >= every;
    if (due) {
      if (watch_ < 0) rewatch();
      SourceRead read = read_source(path_, ReaderLimits{}.max_bytes);
      last_read = steady_clock::now();
      burst = false;
      if (!changed(read)) continue;
      last_ = read;
      return read;
    }
    const milliseconds timeout = burst ? std::min(until(latest + quiet_, now), until(first + longest_, now))
                                       : until(last_read + every, now);
    if (wait_for_events(timeout)) {
      latest = steady_clock::now();
      if (!burst) first = latest;
      burst = true;
    }
  }
}

}  // namespace reef::compiler
