#pragma once
// Measuring helpers of `cablenet bench` (apps/bench.cpp): wall and CPU clocks, the peak
// resident set, a child process per measured case, and the log-log fit of cost against size.
// Linux only (/proc, wait4).
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cablenet::bench {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of this process [s] (all threads; robust where wall time is not, on a loaded machine).
inline double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/// Wall and CPU time of the calls it brackets, accumulated.
struct Stopwatch {
  double wall = 0.0, cpu = 0.0;  ///< [s]
  template <class F>
  void time(F&& f) {
    const auto w0 = Clock::now();
    const double c0 = cpu_seconds();
    f();
    wall += seconds_since(w0);
    cpu += cpu_seconds() - c0;
  }
};

/// The process's peak resident set (VmHWM) [kB], 0 when unreadable.
inline long vm_hwm_kb() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return 0;
}

/// "model name" of the first processor in /proc/cpuinfo.
inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  return "unknown";
}

/// A fresh folder under /tmp, removed with everything in it when the object goes.
struct TempFolder {
  std::filesystem::path path;
  TempFolder() {
    char tmpl[] = "/tmp/cablenet-bench-XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("cannot create a temporary folder in /tmp");
    path = tmpl;
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
};

/// What a child process sent back, and how it ended.
struct ChildResult {
  std::string text;       ///< everything the child's `work` returned
  long peak_rss_kb = 0;   ///< the child's own peak resident set (wait4 ru_maxrss, Linux: kB)
  std::string abnormal;   ///< "killed by signal 9" etc. when it sent nothing
};

/// Runs `work` in a forked child (exit code `*code` set by work) and returns its text and
/// peak RSS. The child starts from this process's resident set (fork_baseline_kb()).
inline ChildResult run_in_child(const std::function<std::string(int*)>& work) {
  std::fflush(nullptr);
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fd[0]);
    int code = 0;
    const std::string text = work(&code);
    for (std::size_t off = 0; off < text.size();) {
      const ssize_t n = write(fd[1], text.data() + off, text.size() - off);
      if (n <= 0) break;
      off += static_cast<std::size_t>(n);
    }
    close(fd[1]);
    std::fflush(nullptr);
    _exit(code);
  }
  close(fd[1]);
  ChildResult r;
  char buf[4096];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) r.text.append(buf, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  rusage ru{};
  if (wait4(pid, &status, 0, &ru) < 0) throw std::runtime_error("wait4 failed");
  r.peak_rss_kb = ru.ru_maxrss;
  if (r.text.empty())
    r.abnormal = WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                     : "exited with code " + std::to_string(WEXITSTATUS(status));
  return r;
}

/// Peak RSS of a child that does nothing: what every forked case starts from [kB].
inline long fork_baseline_kb() {
  return run_in_child([](int*) { return std::string(" "); }).peak_rss_kb;
}

/// Least-squares slope of log(y) against log(x).
inline double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += std::log(x[i]) / n;
    my += std::log(y[i]) / n;
  }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxx > 0 ? sxy / sxx : NAN;
}

}  // namespace cablenet::bench
