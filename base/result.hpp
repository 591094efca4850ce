#pragma once
// Expected failures (a bad input, a model outside its validity, a solver flag) are values, not exceptions.
// Result<T> = tl::expected<T, Error>; compose with and_then / map / or_else / map_error.
#include <string>
#include <utility>

#include <tl/expected.hpp>

namespace ffsim {

enum class ErrorCode {
  invalid_argument,  // a value out of its domain (e >= 1, negative duration, ...)
  not_converged,     // an iteration did not converge (Kepler, Brouwer inverse, ...)
  infeasible,        // a design that cannot be met (J2-invariant conditions, ...)
  solver_failure,    // CVODE or another numerical library returned an error flag
  parse_error,       // bad input file: message names file:line and field
  io_error,
};

struct Error {
  ErrorCode code;
  std::string message;
};

template <class T>
using Result = tl::expected<T, Error>;

inline tl::unexpected<Error> make_error(ErrorCode code, std::string message) {
  return tl::unexpected<Error>(Error{code, std::move(message)});
}

}  // namespace ffsim
