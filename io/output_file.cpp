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
  std::string suffix;
  int error = 0;
  bool on_rename = false;
  std::uint64_t bytes = 0;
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
  f.error = name == "ENOSPC" ? ENOSPC : name == "EFBIG" ? EFBIG : name == "EACCES" ? EACCES : EIO;
  f.on_rename = limit == "rename";
  if (!f.on_rename) f.bytes = std::strtoull(limit.c_str(), nullptr, 10);
  return f;
}

const Fault* fault_for(const std::string& path) {
  static const std::optional<Fault> fault = parse_fault();
  if (!fault || path.size() < fault->suffix.size() ||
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
  if (const Fault* f = fault_for(path_); f && !f->on_rename && size_ + bytes.size() > f->bytes) {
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
  if (::close(fd) != 0 && errno != EINTR) throw output_failure("close", path_, errno);
}

void rename_output(const std::string& from, const std::string& to) {
  if (const Fault* f = fault_for(to); f && f->on_rename) throw output_failure("replace", to, f->error);
  if (::rename(from.c_str(), to.c_str()) != 0) throw output_failure("replace", to, errno);
}

void resize_output(const std::string& path, std::uint64_t bytes) {
  if (::truncate(path.c_str(), static_cast<off_t>(bytes)) != 0) throw output_failure("cut back", path, errno);
}

}  // namespace cablenet
