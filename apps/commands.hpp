#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace cablenet {

/// A command line the program cannot act on (exit code 1).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

int command_run(const std::vector<std::string>& args, bool steady_only);
int command_validate(const std::vector<std::string>& args);
int command_bench(const std::vector<std::string>& args);

}  // namespace cablenet
