// ffsim-probe-fast: the Fast DDS side of the interop tests. Writes the test pattern of one ffsim type on its
// topic, or reads samples and compares each bitwise with the pattern (services/bus/reflect/pattern.hpp),
// through ffsim's own bus (loopback profile, QoS table). Its Cyclone twin is cyclone_probe.c; same options,
// same markers:
//   MATCHED        the endpoint matched a remote one (a writer then repeats its samples in turn until
//   stopped) OK <type> <n>  n samples read, each bitwise equal to its pattern MISMATCH ...   a field differs;
//   TIMEOUT ...  not enough samples in time
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <set>
#include <thread>

#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include "services/bus/endpoint.hpp"
#include "services/bus/reflect/dispatch.hpp"
#include "services/bus/reflect/flatten.hpp"
#include "services/bus/reflect/json.hpp"
#include "services/bus/reflect/pattern.hpp"

namespace {
using namespace ffsim;

struct Options {
  std::string mode;  // write | read | print
  std::string type;
  std::uint32_t seed = 1;
  int count = 3;
  std::uint32_t domain = 0;
  int participant_id = 50;
  double timeout_s = 10.0;
};

const bus::TopicRow* topic_of_type(std::string_view type) {
  for (const auto& row : bus::kTopics) {
    if (row.type == type) return &row;
  }
  return nullptr;
}

template <class T>
int run_typed(const Options& o, const bus::TopicRow& row) {
  if (o.mode == "print") {
    for (int i = 0; i < o.count; ++i) {
      std::printf("%s\n", reflect::to_json(reflect::make_pattern<T>(o.seed + i)).dump().c_str());
    }
    return 0;
  }
  bus::ParticipantOptions po;
  po.domain_id = o.domain;
  po.participant_id = o.participant_id;
  po.identity = {bus::ParticipantKind::probe, static_cast<std::uint32_t>(::getpid())};
  bus::Participant participant(po);
  bus::EndpointOptions eo;
  if (row.partition == bus::PartitionRule::per_spacecraft) eo.partition = "sc/7";
  const auto timeout = std::chrono::milliseconds(static_cast<int>(o.timeout_s * 1000));

  if (o.mode == "write") {
    bus::Writer<T> writer(participant, row.name, eo);
    if (writer.wait_for_matched(1, timeout) < 1) {
      std::printf("TIMEOUT no reader matched on %s\n", std::string(row.name).c_str());
      return 1;
    }
    std::printf("MATCHED\n");
    std::fflush(stdout);
    // Our match does not mean the remote reader has matched us yet (its SEDP may lag by a heartbeat period),
    // and a volatile reader drops what came before. So the writer repeats its samples, in turn, until the
    // driver stops it or the timeout passes; the reader checks that it saw each of them, bitwise equal.
    // (ffsim's lockstep closes this gap with the Ready handshake instead, DESIGN §4.)
    const auto until = std::chrono::steady_clock::now() + timeout;
    for (int i = 0; std::chrono::steady_clock::now() < until; i = (i + 1) % o.count) {
      writer.write(reflect::make_pattern<T>(o.seed + i));
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    std::printf("WROTE %s %d\n", std::string(row.type).c_str(), o.count);
    return 0;
  }

  std::mutex mutex;
  std::set<int> seen;
  std::string mismatch;
  bus::Reader<T> reader(
      participant, row.name,
      [&](const T& sample, const bus::SampleOrigin&) {
        std::lock_guard lock(mutex);
        for (int i = 0; i < o.count; ++i) {
          if (!reflect::first_difference(sample, reflect::make_pattern<T>(o.seed + i))) {
            seen.insert(i);
            return;
          }
        }
        const auto diff = reflect::first_difference(sample, reflect::make_pattern<T>(o.seed));
        mismatch = fmt::format("first difference from seed {} at {}: {}", o.seed, diff.value_or("?"),
                               reflect::to_json(sample).dump());
      },
      eo);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool matched_printed = false;
  while (std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard lock(mutex);
      if (!mismatch.empty()) {
        std::printf("MISMATCH %s %s\n", std::string(row.type).c_str(), mismatch.c_str());
        return 1;
      }
      if (static_cast<int>(seen.size()) == o.count) {
        std::printf("OK %s %d\n", std::string(row.type).c_str(), o.count);
        return 0;
      }
    }
    if (!matched_printed && reader.matched() > 0) {
      std::printf("MATCHED\n");
      std::fflush(stdout);
      matched_printed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::printf("TIMEOUT %s: %zu of %d samples\n", std::string(row.type).c_str(), seen.size(), o.count);
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ffsim-probe-fast: Fast DDS interop probe"};
  Options o;
  app.add_option("--mode", o.mode, "write, read or print")
      ->required()
      ->check(CLI::IsMember({"write", "read", "print"}));
  app.add_option("--type", o.type, "ffsim type, e.g. ffsim::NavState")->required();
  app.add_option("--seed", o.seed, "pattern seed of the first sample");
  app.add_option("--count", o.count, "samples to write or expect")->check(CLI::Range(1, 4));
  app.add_option("--domain", o.domain, "DDS domain")->check(CLI::Range(0, 100));
  app.add_option("--participant-id", o.participant_id, "RTPS participant id")->check(CLI::Range(0, 119));
  app.add_option("--timeout", o.timeout_s, "seconds to wait for a match or the samples");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  const auto* row = topic_of_type(o.type);
  if (row == nullptr) {
    std::fprintf(stderr, "ffsim-probe-fast: %s is not the type of any ffsim topic\n", o.type.c_str());
    return 2;
  }
  int rc = 2;
  try {
    ffsim::reflect::with_type(o.type, [&]<class T>() { rc = run_typed<T>(o, *row); });
  } catch (const std::exception& e) {
    std::printf("ERROR %s\n", e.what());
    return 1;
  }
  return rc;
}
