// libFuzzer target: the scenario loader (services/scenario) on arbitrary text. Every input either loads or is
// refused with a message; a refused one must name where (the source name) so the user can find it. Also the
// flight-software file reader on the same bytes, and the flight-software part of every loaded scenario must
// write and read back to the same text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "services/scenario/scenario.hpp"

namespace {
[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scenario: %s: %s\n", what, detail.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto s = ffsim::scenario::load_scenario_text(text, "fuzz.yaml");
  if (!s) {
    if (s.error().message.find("fuzz.yaml") == std::string::npos)
      fail("error without its source", s.error().message);
  } else {
    for (const auto& sc : s->spacecraft) {
      const auto part = ffsim::scenario::flight_software_part(*s, sc.sc_id);
      if (!part) continue;
      const std::string yaml = ffsim::scenario::to_yaml(*part);
      const auto back = ffsim::scenario::from_yaml(yaml, "fsw.yaml");
      if (!back) fail("flight-software part does not read back", back.error().message + "\n" + yaml);
      if (ffsim::scenario::to_yaml(*back) != yaml) fail("flight-software part does not round-trip", yaml);
    }
  }
  const auto fsw = ffsim::scenario::from_yaml(text, "fuzz-fsw.yaml");
  if (!fsw && fsw.error().message.find("fuzz-fsw.yaml") == std::string::npos)
    fail("flight-software error without its source", fsw.error().message);
  return 0;
}
