#pragma once
// Environment failures at the boundaries of ffsim's processes (STYLE §6). Caught only in main() and the
// launcher's supervisor, logged once and mapped to an exit code (base/exit_codes.hpp): InputError → 2, every
// other RuntimeError → 1. Layers add their own subtypes (bus::DdsError, bus::Timeout).
#include <stdexcept>

namespace ffsim {

class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bad input from the user (a file, an option, a name): nothing was started. Exit code 2.
class InputError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

}  // namespace ffsim
