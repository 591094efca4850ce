// libFuzzer target: the operator command language (ground/policy/operator_command) on arbitrary text. A line
// either parses or is refused with a message; one that parses has a verb and its canonical text parses back to
// the same canonical text (the console checks with this parser, the ground carries out what it parses).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "ground/policy/operator_command.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto c = ffsim::ground::parse_operator_command(text);
  if (!c) {
    if (c.error().message.empty()) {
      std::fprintf(stderr, "fuzz_operator_command: refused without a message\n");
      std::abort();
    }
    return 0;
  }
  const std::string canonical = ffsim::ground::to_text(*c);
  const auto back = ffsim::ground::parse_operator_command(canonical);
  if (!back || ffsim::ground::to_text(*back) != canonical || ffsim::ground::verb_of(*c).empty()) {
    std::fprintf(stderr, "fuzz_operator_command: '%s' does not round-trip (%s)\n", canonical.c_str(),
                 back ? ffsim::ground::to_text(*back).c_str() : back.error().message.c_str());
    std::abort();
  }
  return 0;
}
