#pragma once
// Input problems, collected rather than thrown one at a time, so a user sees every
// mistake in a file at once. Each names the JSON pointer and what was expected.
#include <stdexcept>
#include <string>
#include <vector>

namespace cablenet {

struct Problem {
  std::string pointer;  ///< JSON pointer, e.g. "/cables/2/segments"
  std::string message;  ///< what was expected
};

class Diagnostics {
 public:
  explicit Diagnostics(std::string file = "") : file_(std::move(file)) {}
  void add(std::string pointer, std::string message) {
    problems_.push_back({std::move(pointer), std::move(message)});
  }
  bool ok() const { return problems_.empty(); }
  const std::vector<Problem>& problems() const { return problems_; }
  const std::string& file() const { return file_; }
  /// One line per problem: "FILE: /pointer: message".
  std::string format() const;
  /// Throws InputError if any problem was recorded.
  void throw_if_any() const;

 private:
  std::string file_;
  std::vector<Problem> problems_;
};

/// Bad input. Caught once at the command line: exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(const Diagnostics& d) : std::runtime_error(d.format()), problems_(d.problems()) {}
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

/// A solve that did not converge. Caught once at the command line: exit code 3.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Closest candidate by edit distance, or "" when nothing is close.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace cablenet
