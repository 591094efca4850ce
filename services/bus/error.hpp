#pragma once
// The bus's environment failures (STYLE §6), on top of base/error.hpp's RuntimeError.
#include "base/error.hpp"

namespace ffsim::bus {

// A DDS entity could not be created or an operation failed; the message names the entity and topic.
class DdsError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

// A bounded wait ran out; the message names what was awaited.
class Timeout : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

}  // namespace ffsim::bus
