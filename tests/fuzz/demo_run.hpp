#pragma once
// A few steps of scenarios/demo.yaml run by the real cores in closed loop, without DDS: the world
// (WorldCore), every spacecraft's flight software (FlightCore) and the ground's initial decisions
// (GroundCore), joined by the nodes' own wire conversions. Its samples are the sample-handler fuzz targets'
// templates (structure-aware mode) and seed corpora (tests/fuzz/make_seeds.cpp): real samples of each topic.
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "formation.h"
#include "ground.h"
#include "services/scenario/scenario.hpp"
#include "sim.h"
#include "tm.h"

namespace ffsim::fuzz {

struct DemoRun {
  static constexpr std::uint64_t kSteps = 8;
  scenario::Scenario s;
  std::vector<std::uint32_t> ids;
  ffsim::ChiefAssignment chief;                                // the ground's initial assignment (epoch 1)
  std::map<std::uint32_t, ffsim::FormationGuidance> guidance;  // the initial slots (version 1)
  // By step, by sc_id.
  std::vector<std::map<std::uint32_t, ffsim::SensorFrame>> frames;
  std::vector<std::map<std::uint32_t, ffsim::NavState>> navs;
  std::vector<std::map<std::uint32_t, ffsim::Housekeeping>> hks;
  std::vector<std::map<std::uint32_t, ffsim::Actuation>> actuations;
  std::vector<ffsim::TruthFrame> truths;
  std::vector<ffsim::StepStatus> statuses;
  ffsim::ManeuverReport maneuver;  // sc 2's report of a burn (made up when no burn fell in the run)
  ffsim::CommandAck ack;           // an acceptance of a mode command
};

// Run once per process (scenarios/demo.yaml of the source tree); aborts if the cores refuse it.
const DemoRun& demo_run();

}  // namespace ffsim::fuzz
