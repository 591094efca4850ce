// Writes the seed corpora of the sample-handler fuzz targets (tests/fuzz/corpus/{world,spacecraft,ground}_
// intake): real samples of a few steps of scenarios/demo.yaml (tests/fuzz/demo_run.hpp), CDR-encoded by
// fastddsgen's type support, in the record format of tests/fuzz/sample_input.hpp.
// usage: fuzz_make_seeds CORPUS_DIR   (writes CORPUS_DIR/<target>/seed-*)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/fuzz/demo_run.hpp"
#include "tests/fuzz/sample_input.hpp"

namespace {
using ffsim::fuzz::cdr_record;
namespace fs = std::filesystem;

std::string step_record(std::uint8_t selector) { return std::string{static_cast<char>(selector), 0, 0, 0}; }

void write(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

// The spacecraft target picks the spacecraft under test by the input's length (modulo the members).
std::string padded_for(std::size_t index, std::size_t members, std::string bytes) {
  while (bytes.size() % members != index) bytes.push_back('\0');  // a trailing partial record is ignored
  return bytes;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds CORPUS_DIR\n");
    return 2;
  }
  const fs::path root = argv[1];
  const auto& d = ffsim::fuzz::demo_run();
  constexpr std::uint64_t kSeedSteps = 2;  // a few KB in all

  // world: the ground's decisions, then per step every Actuation and the loop's step.
  std::string world = cdr_record(2, d.chief);
  for (const auto& [id, g] : d.guidance) world += cdr_record(3, g);
  for (std::uint64_t k = 0; k < kSeedSteps; ++k) {
    for (const auto& [id, a] : d.actuations[k]) world += cdr_record(0, a);
    world += step_record(4);
  }
  write(root / "world_intake", "seed-steps", world);
  ffsim::Actuation burn = d.actuations[0].at(2);
  burn.kind(ffsim::ACTUATION_IMPULSE);
  burn.dv_lvlh_mps({0.01, -0.02, 0.0});
  ffsim::GroundStep gs;
  gs.step(0);
  write(root / "world_intake", "seed-burn", cdr_record(0, burn) + cdr_record(1, gs) + step_record(4));

  // spacecraft: per spacecraft, its frames and the peers' NavState of the step before, step by step.
  for (std::size_t i = 0; i < 2; ++i) {  // the chief and a deputy
    const std::uint32_t self = d.ids[i];
    std::string sc;
    for (std::uint64_t k = 0; k < kSeedSteps; ++k) {
      sc += cdr_record(0, d.frames[k].at(self));
      if (k > 0)
        for (const auto& [id, n] : d.navs[k - 1])
          if (id != self) sc += cdr_record(1, n);
      sc += step_record(5);
    }
    write(root / "spacecraft_intake", "seed-sc" + std::to_string(self), padded_for(i, d.ids.size(), sc));
  }
  ffsim::Command c;
  c.sc_id(d.ids[1]);
  c.cmd_id(1);
  c.effective_step(1);
  c.kind(2);
  c.text("mode 2 standby");
  write(root / "spacecraft_intake", "seed-command",
        padded_for(1, d.ids.size(),
                   cdr_record(4, c) + cdr_record(0, d.frames[0].at(d.ids[1])) + step_record(5)));

  // ground: per step every Housekeeping and NavState, the truth, the world's StepStatus, a loop pass (step 0:
  // the decision step).
  std::string ground;
  for (std::uint64_t k = 0; k < 1; ++k) {
    for (const auto& [id, hk] : d.hks[k]) ground += cdr_record(0, hk);
    for (const auto& [id, n] : d.navs[k]) ground += cdr_record(1, n);
    ground += cdr_record(3, d.truths[k]) + cdr_record(4, d.statuses[k]) + step_record(8);
  }
  write(root / "ground_intake", "seed-steps", ground);
  ffsim::OperatorRequest req;
  req.console_id(1);
  req.request_id(1);
  req.text("mode 2 safe");
  write(root / "ground_intake", "seed-operator",
        cdr_record(6, req) + cdr_record(2, d.maneuver) + cdr_record(5, d.ack) + step_record(8));
  // The playback topics (selector bit 6) of one step.
  write(root / "ground_intake", "seed-playback",
        cdr_record(0x40, d.hks[1].at(2)) + cdr_record(0x41, d.navs[1].at(2)) + cdr_record(0x43, d.truths[1]) +
            cdr_record(0x44, d.statuses[1]) + step_record(8));
  return 0;
}
