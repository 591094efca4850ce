// libFuzzer target: the `ffsim astro compare` case file (app/astro_case_yaml) on arbitrary text. Every input
// either parses into a case that passes check_case() or is refused with a message naming the file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/astro_case_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto c = ffsim::cli::parse_compare_case(text, "fuzz-case.yaml");
  if (!c && c.error().message.find("fuzz-case.yaml") == std::string::npos) {
    std::fprintf(stderr, "fuzz_compare_case: error without its source: %s\n", c.error().message.c_str());
    std::abort();
  }
  return 0;
}
