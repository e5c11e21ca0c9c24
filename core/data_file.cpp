#include "core/data_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/diagnostics.hpp"
#include "core/registry.hpp"
#include "io/fnv1a64.hpp"

namespace cablenet {

std::optional<std::string> read_input_file(const std::string& path, std::uintmax_t max_bytes,
                                           const std::string& what, std::string& problem) {
  // Checked before opening: opening a FIFO without a writer blocks, /dev/zero never ends.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    problem = "cannot open the " + what + " file (no such file)";
    return std::nullopt;
  }
  if (!std::filesystem::is_regular_file(status)) {
    problem =
        "not a regular file (a device, FIFO, socket or folder); a " + what + " is read from a regular file";
    return std::nullopt;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > max_bytes) {
    problem = std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes >> 20) + " MB a " +
              what + " file may have";
    return std::nullopt;
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    // The cause in words, as for a missing file: a file of mode 000 said only "cannot open".
    const int e = errno;
    problem = "cannot open the " + what + " file" +
              (e == EACCES || e == EPERM ? std::string(" (permission denied: this user may not read it)")
               : e != 0                  ? " (" + std::string(std::strerror(e)) + ")"
                                         : std::string());
    return std::nullopt;
  }
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));  // a file that shrank meanwhile
  return text;
}

std::optional<std::string> read_data_file(const std::string& path, const std::string& what,
                                          const std::string& pointer, const BuildContext& ctx,
                                          Diagnostics& diag) {
  std::string problem;
  std::optional<std::string> bytes = read_input_file(path, kMaxDataFileBytes, what, problem);
  if (!bytes) {
    diag.add(pointer, path + ": " + problem);
    return std::nullopt;
  }
  // Hashed here, from the bytes about to be parsed: a later edit of the file (during the steady
  // solve, say) cannot change what the run records it used.
  if (ctx.data_files) ctx.data_files->push_back({path, pointer, fnv1a64_hex(*bytes)});
  return bytes;
}

}  // namespace cablenet
