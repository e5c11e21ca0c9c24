#include "io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "io/output_error.hpp"

namespace cablenet {

std::string output_failure_cause(int e) {
  const std::string system = std::strerror(e);
  switch (e) {
    case ENOSPC:
      return "disk full (" + system + ")";
    case EDQUOT:
      return "disk quota exceeded (" + system + ")";
    case EFBIG:
      return "file too large: the file-size limit (ulimit -f) or the file system's maximum (" + system + ")";
    case EACCES:
    case EPERM:
      return "permission denied (" + system + ")";
    case EROFS:
      return "read-only file system (" + system + ")";
    case EIO:
      return "input/output error of the device (" + system + ")";
    case ELOOP:
      return "it is a symbolic link; cablenet never writes through a link in a results folder";
    case ENOENT:
      return "no such file or folder (" + system + ")";
    default:
      return system;
  }
}

OutputError output_failure(const std::string& what, const std::string& path, int e) {
  return OutputError("cannot " + what + " " + path + ": " + output_failure_cause(e));
}

namespace {

/// CABLENET_FAULT_WRITE, parsed once (io/output_file.hpp).
struct Fault {
  enum class Call { kWrite, kClose, kRename, kRemove };
  std::string suffix;
  int error = 0;
  Call call = Call::kWrite;
  std::uint64_t bytes = 0;  ///< kWrite: what may be written before it fails
};

std::optional<Fault> parse_fault() {
  const char* spec = std::getenv("CABLENET_FAULT_WRITE");
  if (!spec || !*spec) return std::nullopt;
  const std::string s = spec;
  const auto a = s.find(':'), b = s.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos) return std::nullopt;
  Fault f;
  f.suffix = s.substr(0, a);
  const std::string name = s.substr(a + 1, b - a - 1), limit = s.substr(b + 1);
  f.error = name == "ENOSPC"   ? ENOSPC
            : name == "EFBIG"  ? EFBIG
            : name == "EACCES" ? EACCES
            : name == "EPERM"  ? EPERM
                               : EIO;
  f.call = limit == "close"    ? Fault::Call::kClose
           : limit == "rename" ? Fault::Call::kRename
           : limit == "remove" ? Fault::Call::kRemove
                               : Fault::Call::kWrite;
  if (f.call == Fault::Call::kWrite) f.bytes = std::strtoull(limit.c_str(), nullptr, 10);
  return f;
}

/// The injected fault of `call` on `path`, if CABLENET_FAULT_WRITE names one.
const Fault* fault_for(const std::string& path, Fault::Call call) {
  static const std::optional<Fault> fault = parse_fault();
  if (!fault || fault->call != call || path.size() < fault->suffix.size() ||
      path.compare(path.size() - fault->suffix.size(), fault->suffix.size(), fault->suffix) != 0)
    return nullptr;
  return &*fault;
}

}  // namespace

OutputFile::OutputFile(const std::string& path, Mode mode) : path_(path) {
  const int flags =
      O_WRONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW | (mode == Mode::kAppend ? O_APPEND : O_TRUNC);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0) throw output_failure("write", path, errno);
  if (mode == Mode::kAppend) {
    const off_t end = ::lseek(fd_, 0, SEEK_END);
    if (end < 0) throw output_failure("append to", path, errno);
    size_ = static_cast<std::uint64_t>(end);
  }
}

OutputFile::OutputFile(OutputFile&& o) noexcept
    : fd_(o.fd_), path_(std::move(o.path_)), size_(o.size_), hash_(o.hash_) {
  o.fd_ = -1;
}

OutputFile& OutputFile::operator=(OutputFile&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    size_ = o.size_;
    hash_ = o.hash_;
    o.fd_ = -1;
  }
  return *this;
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::write(std::string_view bytes) {
  if (fd_ < 0) throw OutputError("cannot write " + path_ + ": the file is not open");
  std::size_t allowed = bytes.size();
  int injected = 0;
  if (const Fault* f = fault_for(path_, Fault::Call::kWrite); f && size_ + bytes.size() > f->bytes) {
    allowed = f->bytes > size_ ? static_cast<std::size_t>(f->bytes - size_) : 0;
    injected = f->error;
  }
  std::size_t done = 0;
  while (done < allowed) {
    const ssize_t n = ::write(fd_, bytes.data() + done, allowed - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw output_failure("write", path_, errno);
    hash_ = fnv1a64(bytes.substr(done, static_cast<std::size_t>(n)), hash_);
    done += static_cast<std::size_t>(n);
    size_ += static_cast<std::uint64_t>(n);
  }
  if (injected) throw output_failure("write", path_, injected);
}

void OutputFile::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  // close(2) is where a file system that writes back late (NFS, a quota checked on write-back)
  // reports a write that failed; the file is closed either way.
  const int closed = ::close(fd), e = errno;
  if (const Fault* f = fault_for(path_, Fault::Call::kClose)) throw output_failure("close", path_, f->error);
  if (closed != 0 && e != EINTR) throw output_failure("close", path_, e);
}

void rename_output(const std::string& from, const std::string& to) {
  if (const Fault* f = fault_for(to, Fault::Call::kRename)) throw output_failure("replace", to, f->error);
  if (::rename(from.c_str(), to.c_str()) != 0) throw output_failure("replace", to, errno);
}

bool remove_output(const std::string& path, const std::string& what) {
  if (const Fault* f = fault_for(path, Fault::Call::kRemove); f && ::access(path.c_str(), F_OK) == 0)
    throw output_failure("remove " + what, path, f->error);
  if (::unlink(path.c_str()) == 0) return true;
  if (errno == ENOENT) return false;
  throw output_failure("remove " + what, path, errno);
}

void resize_output(const std::string& path, std::uint64_t bytes) {
  if (::truncate(path.c_str(), static_cast<off_t>(bytes)) != 0) throw output_failure("cut back", path, errno);
}

}  // namespace cablenet
