// The two ways a tool can fail, and so its exit codes (see README, "Exit codes"):
//   InputError     -> exit 2: bad usage or bad input; the message names file, line and problem.
//   NumericalError -> exit 1: the input is valid but the mathematics failed (no convergence,
//                     a singular matrix, a non-finite value); the message says why.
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

}  // namespace fibnet
