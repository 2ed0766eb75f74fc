#pragma once
// The saves of one spec that `reefc watch` recompiles. Its folder is watched with inotify
// (editors save by writing the file in place or by renaming a new file over it, which a
// watch on the file alone would lose), and the file is read again every second besides, in
// case an event is missed. A burst of events is one save once the folder has been quiet for
// a moment; a save whose bytes are those of the last one (a touch) is none.
#include <atomic>
#include <chrono>
#include <optional>
#include <string>

#include "reef/compiler/source/input.hpp"

namespace reef::compiler {

class SpecWatcher {
 public:
  // `quiet`: how long a burst must pause to count as a save; `longest`: how long a burst
  // that never pauses may postpone one.
  explicit SpecWatcher(std::string path, std::chrono::milliseconds quiet = std::chrono::milliseconds(40),
                       std::chrono::milliseconds longest = std::chrono::milliseconds(400));
  ~SpecWatcher();
  SpecWatcher(const SpecWatcher&) = delete;
  SpecWatcher& operator=(const SpecWatcher&) = delete;

  // Whether inotify watches the folder (otherwise only the reads every second see saves).
  bool notified() const { return watch_ >= 0; }
  // The file as first read, then, blocking, as read after each save that changed what a
  // read gives (new bytes, or unreadable, or readable again); nullopt once stop() is called.
  std::optional<SourceRead> next();
  // From any thread: next() returns nullopt.
  void stop();

 private:
  bool wait_for_events(std::chrono::milliseconds timeout);  // whether the spec's name was touched
  void rewatch();
  bool changed(const SourceRead& read) const;

  std::string path_, folder_, name_;
  std::chrono::milliseconds quiet_, longest_;
  int inotify_ = -1, watch_ = -1;
  int wake_[2] = {-1, -1};
  std::atomic<bool> stopped_{false};
  std::optional<SourceRead> last_;
};

}  // namespace reef::compiler
