#pragma once
// One process at a time in a results folder: an advisory lock (flock(2)) on DIR/.cablenet.lock,
// held for the whole run or resume (docs/outputs.md, "One run per folder"). A second run or
// resume of the same folder is refused at once, naming the process that holds it, instead of
// interleaving its rows with the first one's.
#include <string>

#include "io/output_error.hpp"

namespace cablenet {

/// The folder is held by another process. Still exit 4 (the results cannot be written there),
/// but reported as "results folder busy:", not "output failed:": nothing failed (apps/main.cpp).
class FolderBusy : public OutputError {
 public:
  using OutputError::OutputError;
};

class FolderLock {
 public:
  /// Creates DIR if it does not exist and takes the lock; OutputError when the folder cannot be
  /// created or written, FolderBusy "DIR is in use by another cablenet process (pid N)" when the
  /// lock is held.
  explicit FolderLock(const std::string& dir);
  /// Releases the lock and removes the lock file (and DIR, when this lock created it and it is
  /// still empty: a run refused before writing anything leaves no folder behind).
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  static constexpr const char* kFile = ".cablenet.lock";

 private:
  std::string dir_, path_;
  int fd_ = -1;
  bool created_dir_ = false;
};

}  // namespace cablenet
