#pragma once
// Running one of the source tree's Python figure scripts (scripts/plot_results.py for
// `cablenet plot`, scripts/plot_study.py after `cablenet study`) under Debian's python3, where
// python3-matplotlib installs.
#include <string>

namespace cablenet {

/// /usr/bin/python3, else the first python3 on PATH; "" when there is none.
std::string find_python();

/// Runs `python script arg` with the parent's stdout and stderr; its exit code, or -1 when it
/// could not be started or was killed.
int run_script(const std::string& python, const std::string& script, const std::string& arg);

/// The figure script `name` (plot_results.py, plot_study.py): the environment variable `env`
/// when it is set and not empty; else the copy `cmake --install` put beside the program
/// (PREFIX/share/cablenet/scripts/, found from /proc/self/exe, so a moved prefix still finds
/// it); else the source tree's, which the build recorded (a program run from its build tree).
std::string script_path(const char* env, const std::string& name);

}  // namespace cablenet
