#include "io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>

#include "io/output_error.hpp"
#include "io/run_metadata.hpp"

namespace cablenet {

namespace fs = std::filesystem;

namespace {

/// The pid the holder wrote into the lock file ("" when it has not yet).
std::string holder_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

}  // namespace

FolderLock::FolderLock(const std::string& dir) : dir_(dir), path_((fs::path(dir) / kFile).string()) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    create_results_folder(dir);
    created_dir_ = true;
  }
  // A holder unlinks the file before it closes it (below). A process that opened the old file
  // just before may then lock an unlinked inode: it checks that the path still names the file
  // it locked and otherwise tries again with the new one.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd < 0) {
      const int e = errno;
      if (e == EACCES || e == EPERM || e == EROFS)  // the folder exists but is not writable
        throw OutputError("cannot write into the results folder " + dir + ": " + output_failure_cause(e) +
                          "; cablenet needs a folder it may write (it could not create its lock file " + path_ +
                          ")");
      throw output_failure("create the lock file", path_, e);
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      const std::string pid = holder_pid(fd);
      ::close(fd);
      if (e == EWOULDBLOCK)
        throw FolderBusy(dir + " is in use by another cablenet process (pid " +
                         (pid.empty() ? std::string("unknown") : pid) + ", holding " + path_ +
                         "); two runs in one folder would mix their rows. Wait for it to end, or use "
                         "another --out");
      throw output_failure("lock", path_, e);
    }
    struct stat locked {
    }, named{};
    if (::fstat(fd, &locked) == 0 && ::stat(path_.c_str(), &named) == 0 && locked.st_ino == named.st_ino &&
        locked.st_dev == named.st_dev) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd, 0) != 0 ||
          ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        const int e = errno;
        ::unlink(path_.c_str());
        ::close(fd);
        throw output_failure("write", path_, e);
      }
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  throw OutputError("cannot lock " + path_ + ": it keeps being replaced by other processes");
}

FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
  if (created_dir_) {
    std::error_code ignored;
    fs::remove(dir_, ignored);  // only when empty
  }
}

}  // namespace cablenet
