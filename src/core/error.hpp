// The ways a tool can fail, one kind each, and so its exit codes (doc/tools.md, "Exit codes and
// errors"):
//   InputError      -> exit 2: bad usage or bad input; the message names file, line and problem.
//   NumericalError  -> exit 1: the input is valid but the mathematics failed (no convergence,
//                      a singular matrix, a non-finite value); the message says why.
//   DifferenceError -> exit 1: a comparison found differences (fn-report diff-data, diff-table),
//                      as diff and cmp do; the message counts them.
//   OutputError     -> exit 3: the work is done but the system refused its output (a full disk,
//                      a file-size limit, a directory removed meanwhile); nothing half-written is left.
#pragma once
#include <stdexcept>
#include <string>

namespace fibnet {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct NumericalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct DifferenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace fibnet
