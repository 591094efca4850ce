// `ffsim topic list` and `ffsim topic echo`: what is on a domain, from builtin discovery data (any vendor),
// and ffsim samples as JSON, one object per line.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <thread>

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "base/error.hpp"
#include "services/bus/endpoint.hpp"
#include "services/bus/participant.hpp"
#include "services/bus/reflect/dispatch.hpp"
#include "services/bus/reflect/json.hpp"
#include "services/bus/topics.hpp"

namespace ffsim::cli {
namespace {

const std::atomic<bool>* g_stop = nullptr;  // set by install_stop_signals() in the runners

struct ListOptions {
  DdsOptions dds;
  double wait_s = 3.0;
  bool json = false;
};

struct EchoOptions {
  DdsOptions dds;
  std::string topic;
  bool json = false;
  int count = 0;         // 0: until interrupted or timeout
  double timeout_s = 0;  // 0: none
  int sc_id = -1;  // per-spacecraft topics: only this spacecraft's samples (default: every partition sc/*)
};

bus::ParticipantOptions tool_participant(const DdsOptions& dds, std::uint32_t id_hint) {
  bus::ParticipantOptions p;
  p.domain_id = dds.domain;
  p.participant_id = dds.participant_id >= 0 ? dds.participant_id : tool_participant_id();
  p.identity = {bus::ParticipantKind::tool, id_hint};
  p.multi_host = dds.multi_host;
  p.qos_file = dds.qos_file;
  return p;
}

int run_list(const ListOptions& o) {
  bus::Participant participant(tool_participant(o.dds, static_cast<std::uint32_t>(::getpid())));
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
  while (std::chrono::steady_clock::now() < until && !*g_stop)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto topics = participant.discovered_topics();
  const auto peers = participant.peers();
  if (o.json) {
    for (const auto& t : topics) {
      nlohmann::ordered_json j;
      j["topic"] = t.name;
      j["types"] = std::vector<std::string>(t.types.begin(), t.types.end());
      j["writers"] = t.writers;
      j["readers"] = t.readers;
      j["ffsim"] = bus::find_topic(t.name).has_value();
      std::cout << j.dump() << '\n';
    }
    return kExitOk;
  }
  fmt::print("{:<36} {:<28} {:>7} {:>7}\n", "TOPIC", "TYPE", "WRITERS", "READERS");
  for (const auto& t : topics) {
    fmt::print("{:<36} {:<28} {:>7} {:>7}\n", t.name, fmt::join(t.types, ","), t.writers, t.readers);
  }
  fmt::print("{} topics, {} remote participants on domain {}\n", topics.size(), peers.size(), o.dds.domain);
  return kExitOk;
}

template <class T>
int echo_typed(const EchoOptions& o, const bus::TopicRow& row) {
  bus::Participant participant(tool_participant(o.dds, static_cast<std::uint32_t>(::getpid())));
  std::mutex out_mutex;
  std::atomic<int> printed{0};
  bus::EndpointOptions eo;
  if (row.partition == bus::PartitionRule::per_spacecraft) {
    // A spacecraft's NavState may be in sc/chief while it is the chief (DESIGN §4): read there too, by key.
    eo.partition = o.sc_id >= 0 ? bus::spacecraft_partition(static_cast<std::uint32_t>(o.sc_id)) + "," +
                                      bus::chief_partition
                                : "sc/*";
  }
  bus::Reader<T> reader(
      participant, row.name,
      [&](const T& sample, const bus::SampleOrigin& origin) {
        if (o.count > 0 && printed.load() >= o.count) return;
        auto j = reflect::to_json(sample);
        if (o.sc_id >= 0 && j.contains("sc_id") && j["sc_id"] != o.sc_id) return;  // another chief's
        std::lock_guard lock(out_mutex);
        if (o.json) {
          std::cout << j.dump() << '\n';
        } else {
          const std::string from =
              origin.identity ? bus::format_identity(*origin.identity) : "non-ffsim writer";
          std::cout << row.name << " from " << from << ": " << j.dump() << '\n';
        }
        std::cout.flush();
        ++printed;
      },
      eo);
  const auto start = std::chrono::steady_clock::now();
  while (!*g_stop && (o.count == 0 || printed.load() < o.count)) {
    if (o.timeout_s > 0 &&
        std::chrono::steady_clock::now() - start > std::chrono::duration<double>(o.timeout_s)) {
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (o.count > 0 && printed.load() < o.count) {
    spdlog::error("topic echo: {} of {} samples on {} before the timeout", printed.load(), o.count, row.name);
    return kExitFailed;
  }
  return kExitOk;
}

int run_echo(const EchoOptions& o) {
  const auto row = bus::find_topic(o.topic);
  if (!row) {
    std::vector<std::string_view> names;
    for (const auto& t : bus::kTopics) names.push_back(t.name);
    throw InputError(
        fmt::format("unknown topic '{}'; ffsim topics are: {}", o.topic, fmt::join(names, ", ")));
  }
  int rc = kExitFailed;
  reflect::with_type(row->type, [&]<class T>() { rc = echo_typed<T>(o, *row); });
  return rc;
}

}  // namespace

void add_topic_command(CLI::App& app) {
  auto* topic = app.add_subcommand("topic", "inspect the topics on a DDS domain");
  topic->require_subcommand(1);

  static ListOptions list;
  auto* l =
      topic->add_subcommand("list", "topics discovered on a domain (any vendor), with types and counts");
  add_dds_options(l, list.dds);
  l->add_option("--wait", list.wait_s, "seconds of discovery before printing")->check(CLI::Range(0.1, 600.0));
  l->add_flag("--json", list.json, "one JSON object per topic on stdout");
  set_runner(l, [] {
    g_stop = &install_stop_signals();
    return run_list(list);
  });

  static EchoOptions echo;
  auto* e = topic->add_subcommand("echo", "print the samples of an ffsim topic");
  add_dds_options(e, echo.dds);
  e->add_option("topic", echo.topic, "topic name, e.g. ffsim/formation/nav")->required();
  e->add_flag("--json", echo.json, "one JSON object per sample (keys = IDL field names)");
  e->add_option("--count", echo.count, "stop after N samples (exit 1 if fewer arrive before --timeout)")
      ->check(CLI::NonNegativeNumber);
  e->add_option("--timeout", echo.timeout_s, "stop after S seconds")->check(CLI::NonNegativeNumber);
  e->add_option("--sc", echo.sc_id,
                "per-spacecraft topics: only spacecraft <id> (partition sc/<id>, and sc/chief by key)")
      ->check(CLI::NonNegativeNumber);
  set_runner(e, [] {
    g_stop = &install_stop_signals();
    return run_echo(echo);
  });
}

}  // namespace ffsim::cli
