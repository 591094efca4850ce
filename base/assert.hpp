#pragma once
// FFSIM_ASSERT: a broken precondition or invariant is a bug; print and abort, in release builds too.
#include <cstdio>
#include <cstdlib>

#include <fmt/core.h>

#define FFSIM_ASSERT(cond, ...)                                                            \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      std::fprintf(stderr, "%s:%d: assertion failed: %s: %s\n", __FILE__, __LINE__, #cond, \
                   fmt::format(__VA_ARGS__).c_str());                                      \
      std::abort();                                                                        \
    }                                                                                      \
  } while (0)
