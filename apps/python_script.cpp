#include "apps/python_script.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/program_folder.hpp"

extern char** environ;

namespace cablenet {

std::string find_python() {
  if (access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = dirs.substr(start, end - start) + "/python3";
    if (end > start && access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return "";
}

int run_script(const std::string& python, const std::string& script, const std::string& arg) {
  std::vector<std::string> words = {python, script, arg};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string script_path(const char* env, const std::string& name) {
  const char* value = std::getenv(env);
  if (value && *value) return value;
  namespace fs = std::filesystem;
  if (const std::optional<fs::path> folder = program_folder()) {
    const fs::path installed = *folder / CABLENET_INSTALLED_SCRIPTS / name;
    std::error_code ec;
    if (fs::is_regular_file(installed, ec)) return installed.lexically_normal().string();
  }
  return (fs::path(CABLENET_SOURCE_SCRIPTS) / name).string();
}

}  // namespace cablenet
