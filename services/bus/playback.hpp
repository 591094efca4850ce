#pragma once
// A source's side of the lossless archive (DESIGN §6): it keeps what it wrote past the ground's
// ArchiveWatermark of its own samples (bus::Recorder) and replays it on ffsim/tm/playback/* to a ground of a
// new session (a restart). The world and every spacecraft use it the same way:
//   PlaybackSource source(participant, my_source_id);
//   PlaybackChannel<ffsim::Housekeeping> hk(participant, topic::playback_housekeeping, max_steps);
//   ... each step: hk.keep(sample, k); ...; source.service(hk, nav, ...);
//   ... before leaving: source.finish(deadline, hk, nav, ...); source.settle(deadline, hk, nav, ...);
//   then hk.unarchived() is what the archive will never hold (DESIGN §6: the source exits 1 naming it).
// Not thread-safe: the lockstep thread owns the channels; the watermark arrives on a middleware thread.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string_view>
#include <thread>

#include <spdlog/spdlog.h>

#include "services/bus/endpoint.hpp"
#include "services/bus/recorder.hpp"
#include "services/bus/topics.hpp"

namespace ffsim::bus {

// How long a source waits at the end for the ground's final watermark (PlaybackSource::settle): the ground
// writes it only after its own tail wait (up to one member timeout, for the last samples of every source) and
// its operator-reply wait (0.5 s), so one member timeout was too short on an impaired network (fault suite:
// jitter and duplication cases, tables complete but "not archived" reported).
template <class Duration>
Duration final_watermark_wait(Duration member_timeout) {
  return 2 * member_timeout + std::chrono::duration_cast<Duration>(std::chrono::seconds(1));
}

template <class T>
class PlaybackChannel {
 public:
  // kept_past_watermark_steps: samples that are not part of the watermark (a spacecraft's ManeuverReport) are
  // kept that many steps longer.
  PlaybackChannel(Participant& participant, std::string_view topic, std::uint64_t max_steps,
                  std::uint64_t kept_past_watermark_steps = 0)
      : writer_(participant, topic), kept_(max_steps), margin_(kept_past_watermark_steps) {}

  void keep(const T& sample, std::uint64_t step) { kept_.keep(sample, step); }
  void committed(std::uint64_t step) { kept_.committed(step > margin_ ? step - margin_ : 0); }
  // At the end of the run, after our writer was acknowledged: the margin is no longer needed.
  void committed_final(std::uint64_t step) { kept_.committed(step); }
  LostSamples unarchived() const { return kept_.unarchived(); }
  bool matched() const { return writer_.matched() > 0; }
  void start_replay() { kept_.start_replay(); }
  bool replaying() const { return kept_.replaying(); }
  std::size_t size() const { return kept_.size(); }
  // The next chunk, once the one before is acknowledged (KEEP_LAST 256 writers: recorder.hpp).
  void pump() {
    constexpr std::size_t kChunk = 64;
    if (kept_.replaying() && writer_.wait_for_acknowledgments(std::chrono::milliseconds(0)))
      kept_.replay_some(kChunk, [&](const T& x) { writer_.write(x); });
  }
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return writer_.wait_for_acknowledgments(timeout);
  }

 private:
  Writer<T> writer_;
  Recorder<T> kept_;
  std::uint64_t margin_;
};

class PlaybackSource {
 public:
  // source: the ArchiveWatermark.sc_id of our samples (sc_id, or WORLD_SOURCE_ID). The first ground session
  // needs no replay.
  PlaybackSource(Participant& participant, std::uint32_t source)
      : reader_(participant, topic::watermark,
                [this, source](const ffsim::ArchiveWatermark& w, const SampleOrigin& o) {
                  if (!spoken_by(o, bus::ParticipantKind::ground, 0) || w.sc_id() != source) return;
                  committed_ = w.committed_step();
                  if (w.ground_session() > session_) session_ = w.ground_session();
                  // The first watermark of a ground that came back: it proves its readers are up again.
                  if (return_pending_.exchange(false)) ++returns_;
                }) {}

  // The node's peer events (one callback per participant: the node forwards them). A ground participant
  // lost and found again (a partition or a stop past the lease, the same session) missed what we wrote
  // meanwhile: at its next watermark we replay everything we keep past it, as for a new session.
  void on_peer(PeerEvent event, const PeerInfo& peer) {
    if (!peer.identity || peer.identity->kind != ParticipantKind::ground) return;
    std::lock_guard lock(peer_mutex_);
    if (event != PeerEvent::discovered)
      lost_ground_ = peer.key;
    else if (lost_ground_ == peer.key)  // a restarted ground is another participant: a new session
      return_pending_ = true;
    if (event == PeerEvent::discovered) lost_ground_.reset();
  }

  std::uint64_t committed() const { return committed_.load(); }
  // Between steps: trim every channel to the watermark; for a new session, once every channel is matched,
  // replay all each keeps; then one chunk per channel.
  template <class... Channel>
  void service(Channel&... channels) {
    if (const auto c = committed_.load(); c != kNothingCommitted) (channels.committed(c), ...);
    const bool returned = returns_.load() > replayed_returns_;
    if ((session_ > replayed_session_ || returned) && (channels.matched() && ...)) {
      replayed_session_ = std::max(replayed_session_, session_.load());
      replayed_returns_ = returns_.load();
      spdlog::log(returned ? spdlog::level::warn : spdlog::level::info,
                  "replaying {} samples to ground session {}{}", (channels.size() + ...), replayed_session_,
                  returned ? " (it was cut off and came back)" : "");
      (channels.start_replay(), ...);
    }
    (channels.pump(), ...);
  }
  // A replay still going on when the run ends is finished first, until `until`.
  template <class... Channel>
  void finish(std::chrono::steady_clock::time_point until, Channel&... channels) {
    while ((channels.replaying() || ...) && std::chrono::steady_clock::now() < until) {
      service(channels...);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
  // The end of the run: until the ground's watermark covers everything kept (its last commit), or `until`.
  // Whatever a channel still keeps afterwards is not in the archive (its unarchived()).
  template <class... Channel>
  void settle(std::chrono::steady_clock::time_point until, Channel&... channels) {
    for (;;) {
      service(channels...);
      if (const auto c = committed_.load(); c != kNothingCommitted) (channels.committed_final(c), ...);
      if (((channels.size() == 0) && ...) || std::chrono::steady_clock::now() >= until) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

 private:
  std::atomic<std::uint64_t> committed_{kNothingCommitted};
  std::atomic<std::uint32_t> session_{0};
  std::uint32_t replayed_session_ = 1;
  std::mutex peer_mutex_;
  std::optional<ParticipantKey> lost_ground_;  // guarded by peer_mutex_
  std::atomic<bool> return_pending_{false};
  std::atomic<std::uint32_t> returns_{0};
  std::uint32_t replayed_returns_ = 0;
  Reader<ffsim::ArchiveWatermark> reader_;  // last: its callback uses the members above
};

}  // namespace ffsim::bus
