#pragma once
// Checks on a results folder after a failed run (docs/reliability.md): every CSV row is
// complete (the header's column count) and holds only finite numbers, summary.json parses
// and holds no NaN/Inf (nlohmann writes those as null), and the histories end where expected.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace cablenet::testing {

struct CsvCheck {
  int rows = 0;            ///< data rows
  double last_time = NAN;  ///< first column of the last row [s]
  std::vector<std::string> problems;
  /// Values of the column named `column` (empty when absent), filled by check_csv.
  std::vector<double> column;
};

inline std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

/// Every data row has the header's column count and a finite number in every column except
/// text columns ("cable"); collects the values of `column` if given.
inline CsvCheck check_csv(const std::filesystem::path& file, const std::string& column = "") {
  CsvCheck c;
  std::ifstream in(file);
  std::string header;
  if (!std::getline(in, header)) {
    c.problems.push_back(file.string() + ": no header");
    return c;
  }
  const std::vector<std::string> names = split_csv(header);
  int wanted = -1;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == column) wanted = static_cast<int>(i);
  std::string line;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    const std::vector<std::string> f = split_csv(line);
    const std::string where = file.filename().string() + " line " + std::to_string(line_no);
    if (f.size() != names.size()) {
      c.problems.push_back(where + ": " + std::to_string(f.size()) + " fields, header has " +
                           std::to_string(names.size()));
      continue;
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (names[i] == "cable") continue;
      char* end = nullptr;
      const double v = std::strtod(f[i].c_str(), &end);
      if (f[i].empty() || *end != '\0' || !std::isfinite(v)) {
        c.problems.push_back(where + ": field '" + names[i] + "' is '" + f[i] + "'");
        continue;
      }
      if (i == 0) c.last_time = v;
      if (static_cast<int>(i) == wanted) c.column.push_back(v);
    }
    ++c.rows;
  }
  return c;
}

/// Keys that docs/outputs.md documents as `null` when undefined (no waves, a window shorter
/// than a wave period). Any other null is a NaN or Inf that nlohmann wrote as null.
inline bool nullable_summary_key(const std::string& where) {
  for (const char* key : {"/wave_excitation_frequency [rad/s]", "/heave_amplitude_wave_frequency [m]"}) {
    const std::string k = key;
    if (where.size() >= k.size() && where.compare(where.size() - k.size(), k.size(), k) == 0) return true;
  }
  return false;
}

/// Problems with any number in a JSON document: a null where a number belongs (NaN or Inf,
/// which nlohmann writes as null), or a non-finite number.
inline void check_json_numbers(const nlohmann::json& j, const std::string& where,
                               std::vector<std::string>& out) {
  if (j.is_null()) {
    if (!nullable_summary_key(where)) out.push_back(where + " is null (a NaN or Inf written by nlohmann)");
  } else if (j.is_number()) {
    if (!std::isfinite(j.get<double>())) out.push_back(where + " is not finite");
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      check_json_numbers(it.value(), where + "/" + it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) check_json_numbers(j[i], where + "/" + std::to_string(i), out);
  }
}

/// Every CSV in the folder (recursively) and summary.json; returns all problems found.
inline std::vector<std::string> check_results_folder(const std::filesystem::path& dir) {
  std::vector<std::string> problems;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.path().extension() != ".csv") continue;
    const CsvCheck c = check_csv(e.path());
    problems.insert(problems.end(), c.problems.begin(), c.problems.end());
  }
  std::ifstream s(dir / "summary.json");
  if (!s) {
    problems.push_back("no summary.json");
    return problems;
  }
  try {
    check_json_numbers(nlohmann::json::parse(s), "summary.json", problems);
  } catch (const std::exception& e) {
    problems.push_back(std::string("summary.json does not parse: ") + e.what());
  }
  return problems;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

/// Every file of a results folder except summary.json and the checkpoint, by relative path.
inline std::map<std::string, std::string> result_files(const std::filesystem::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = std::filesystem::relative(e.path(), dir).string();
    if (rel != "summary.json" && rel != "checkpoint.bin") out[rel] = slurp(e.path());
  }
  return out;
}

inline nlohmann::json read_summary(const std::filesystem::path& dir) {
  std::ifstream s(dir / "summary.json");
  return nlohmann::json::parse(s);
}

/// The number after `key` in `text` ("at t = 3.25 s" -> 3.25 for key "at t = "); NAN if absent.
inline double number_after(const std::string& text, const std::string& key) {
  const auto p = text.find(key);
  if (p == std::string::npos) return NAN;
  return std::strtod(text.c_str() + p + key.size(), nullptr);
}

/// A child process run to completion: exit code, peak resident memory, wall time, output.
struct MeasuredRun {
  int exit_code = -1;
  double peak_rss = 0.0;      ///< [bytes] (wait4's ru_maxrss)
  double wall_seconds = 0.0;  ///< [s]
  std::string output;         ///< stdout and stderr together
};

/// Runs the cablenet binary with `args`, `env` ("NAME=value" entries) added to its
/// environment, and measures it. A `file_size_limit` > 0 [bytes] sets RLIMIT_FSIZE in the child
/// and ignores SIGXFSZ there (as `ulimit -f` in a shell that ignores the signal); an
/// `address_space_limit` > 0 [bytes] sets RLIMIT_AS there (as `ulimit -v`).
inline MeasuredRun measured_cablenet(const std::vector<std::string>& args,
                                     const std::vector<std::string>& env = {}, rlim_t file_size_limit = 0,
                                     rlim_t address_space_limit = 0) {
  MeasuredRun r;
  char log_name[] = "/tmp/cablenet-measured-XXXXXX";
  const int log = mkstemp(log_name);
  if (log < 0) return r;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
    if (file_size_limit > 0) {
      const rlimit limit{file_size_limit, file_size_limit};
      setrlimit(RLIMIT_FSIZE, &limit);
      signal(SIGXFSZ, SIG_IGN);
    }
    if (address_space_limit > 0) {
      const rlimit limit{address_space_limit, address_space_limit};
      setrlimit(RLIMIT_AS, &limit);
    }
    std::vector<char*> argv{const_cast<char*>(CABLENET_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(CABLENET_BINARY, argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.peak_rss = static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux reports kB
  close(log);
  std::ifstream in(log_name);
  std::stringstream buf;
  buf << in.rdbuf();
  r.output = buf.str();
  std::filesystem::remove(log_name);
  return r;
}

}  // namespace cablenet::testing
