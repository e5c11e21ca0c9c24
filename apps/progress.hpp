#pragma once
// Progress of a long run: a redrawn bar on a terminal, plain lines otherwise, nothing
// with --quiet. Shown only once a run has taken more than a couple of seconds.
#include <chrono>
#include <cstdio>
#include <string>

namespace cablenet {

class Progress {
 public:
  Progress(bool quiet, bool terminal, double t_begin, double t_end)
      : quiet_(quiet),
        terminal_(terminal),
        t_begin_(t_begin),
        t_end_(t_end),
        start_(std::chrono::steady_clock::now()),
        last_(start_) {}

  void update(double t) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    if (wall < kDelaySeconds) return;
    const double frac = (t - t_begin_) / std::max(1e-12, t_end_ - t_begin_);
    if (terminal_) {
      if (std::chrono::duration<double>(now - last_).count() < 0.1 && frac < 1.0) return;
      last_ = now;
      draw(t, frac, wall, "\r");
      drawn_ = true;
    } else {
      const int decile = static_cast<int>(frac * 10.0);
      if (decile <= last_decile_) return;
      last_decile_ = decile;
      draw(t, frac, wall, "");
      std::fputc('\n', stderr);
    }
  }
  void done() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
  }

 private:
  void draw(double t, double frac, double wall, const char* prefix) {
    const int width = 30, filled = static_cast<int>(frac * width);
    std::string bar(filled, '#');
    bar += std::string(width - filled, '.');
    const double rate = (t - t_begin_) / std::max(wall, 1e-9);
    const double eta = rate > 0 ? (t_end_ - t) / rate : 0.0;
    std::fprintf(stderr, "%s[%s] t = %.1f / %.1f s  %.0fx real time  ETA %.0f s   ", prefix, bar.c_str(), t,
                 t_end_, rate, eta);
    std::fflush(stderr);
  }
  static constexpr double kDelaySeconds = 2.0;
  bool quiet_, terminal_;
  double t_begin_, t_end_;
  std::chrono::steady_clock::time_point start_, last_;
  int last_decile_ = 0;
  bool drawn_ = false;
};

}  // namespace cablenet
