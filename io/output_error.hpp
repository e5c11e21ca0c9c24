#pragma once
// A results file that could not be written, flushed, closed, renamed or cut back (disk full,
// file-size limit, permission, ...). Caught once at the command line: exit code 4, "output
// failed" (docs/reliability.md, "Output failures"). Never a bad input nor a solver failure:
// the model and its numbers were fine, the folder could not take them.
#include <stdexcept>
#include <string>

namespace cablenet {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The cause of a failed system call in words a user acts on ("disk full", "file too large",
/// "permission denied", ...), with the system's own text in brackets.
std::string output_failure_cause(int error_number);

/// OutputError "cannot WHAT PATH: CAUSE" for the errno of a failed call.
OutputError output_failure(const std::string& what, const std::string& path, int error_number);

}  // namespace cablenet
