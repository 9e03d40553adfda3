#pragma once
// Two kinds of failure: bad user input throws one of these with a message
// that names what and where; a broken internal invariant aborts.

#include <stdexcept>
#include <string>

namespace vpf {

// A wrong flag, a missing argument: the command prints its usage hint, exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input data or environment (a file, a profile, a message): exits 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vpf
