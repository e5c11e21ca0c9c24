#pragma once
// One results file, written with checked system calls: every write, close, rename and
// truncation that fails throws OutputError naming the file and the cause (io/output_error.hpp).
// Files are never opened through a symbolic link (O_NOFOLLOW): a link placed in a results
// folder is refused instead of followed.
//
// Fault injection for the tests, behind this interface: CABLENET_FAULT_WRITE="SUFFIX:ERRNO:BYTES"
// makes writes to files whose path ends with SUFFIX fail with ERRNO (ENOSPC, EFBIG, EIO, EACCES)
// once the file would pass BYTES bytes (the bytes up to the limit are written, as a full disk
// does); BYTES "close", "rename" or "remove" makes closing, renaming onto or removing such a file
// fail instead (ERRNO also EPERM, what an immutable file, chattr +i, gives).
#include <cstdint>
#include <string>
#include <string_view>

#include "io/fnv1a64.hpp"

namespace cablenet {

class OutputFile {
 public:
  enum class Mode { kTruncate, kAppend };
  OutputFile() = default;
  OutputFile(const std::string& path, Mode mode);
  OutputFile(OutputFile&& o) noexcept;
  OutputFile& operator=(OutputFile&& o) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  /// Closes without reporting (an error path); call close() to have the close checked.
  ~OutputFile();

  /// Writes all of `bytes` (retrying short writes); OutputError on failure.
  void write(std::string_view bytes);
  /// Closes; OutputError when the close reports a failed write-back.
  void close();
  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  /// Its length: what was there when opened for appending plus what was written since.
  std::uint64_t size() const { return size_; }
  /// FNV-1a 64 of its bytes, 0 to size() (a checkpoint records it, so that --resume can tell a
  /// file changed in place). Kept up to date by write(); a file opened for appending starts
  /// from `continue_hash`, the hash of what was there (verified by the caller).
  std::uint64_t hash() const { return hash_; }
  void continue_hash(std::uint64_t state) { hash_ = state; }

 private:
  int fd_ = -1;
  std::string path_;
  std::uint64_t size_ = 0;
  std::uint64_t hash_ = kFnv1a64Offset;
};

/// rename(2), checked (and subject to CABLENET_FAULT_WRITE's "rename").
void rename_output(const std::string& from, const std::string& to);
/// unlink(2) of a results file, checked (and subject to CABLENET_FAULT_WRITE's "remove"): true
/// when it was removed, false when there was none; OutputError "cannot remove WHAT PATH: CAUSE".
bool remove_output(const std::string& path, const std::string& what);
/// Cuts (or extends) a results file to `bytes`, checked.
void resize_output(const std::string& path, std::uint64_t bytes);

}  // namespace cablenet
