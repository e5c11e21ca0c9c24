#pragma once
// The folder of the running program (from /proc/self/exe): what is installed beside it (the
// figure scripts under ../share, the MPI study library under ../lib) is found from there, so a
// moved installation still finds its parts.
#include <filesystem>
#include <optional>

namespace cablenet {

/// The running program's folder; none where /proc is not mounted.
inline std::optional<std::filesystem::path> program_folder() {
  std::error_code ec;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  return program.parent_path();
}

}  // namespace cablenet
