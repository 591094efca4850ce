#pragma once
// Typed DataWriter and DataReader wrappers over the topic table (topics.hpp): the QoS row, partition and type
// come from the table; the --qos file may replace a row. A reader hands every valid sample, with the identity
// of the participant that wrote it, to a callback on the middleware's thread: callbacks only enqueue
// (StepBuffer).
#include <atomic>
#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include <fastcdr/exceptions/Exception.h>
#include <fmt/core.h>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "ffsim_reflect.hpp"
#include "services/bus/error.hpp"
#include "services/bus/participant.hpp"
#include "services/bus/topics.hpp"

namespace ffsim::bus {

struct EndpointOptions {
  std::string partition;          // "" = default; per-spacecraft topics need sc/<id> (spacecraft_partition)
  std::optional<QosRow> qos_row;  // in place of the table's row (e.g. QosRow::archive_reader)

  static EndpointOptions for_spacecraft(std::uint32_t sc_id) {
    return {spacecraft_partition(sc_id), std::nullopt};
  }
};

// Who wrote a sample: the writing participant and what it announced in its user_data.
struct SampleOrigin {
  ParticipantKey participant{};
  std::optional<PeerIdentity> identity;
};

// The rule against spoofing (DESIGN §3 user_data): a sample counts only when the participant that wrote it
// announced itself as <kind>=<id>, e.g. (spacecraft, 3) for a sample about spacecraft 3.
inline bool spoken_by(const SampleOrigin& origin, ParticipantKind kind, std::uint32_t id) {
  return origin.identity && origin.identity->kind == kind && origin.identity->id == id;
}

struct EndpointEvents {
  std::function<void(int matched)> on_matched;                  // current matched count
  std::function<void(int alive, int not_alive)> on_liveliness;  // readers: remote writers' liveliness
  std::function<void(int total)> on_deadline_missed;            // readers: requested deadline missed
};

// The type support every endpoint registers: fastddsgen's, except that a payload its CDR decoder throws on
// (an octet that is no boolean, a string past its bound: fastcdr's BadParamException, which the generated
// deserialize does not catch and which would end the process) is a refused sample, as a short one is
// (issue 15 item 6, found by tests/fuzz/fuzz_world_intake).
template <class T>
class CheckedPubSubType : public reflect::type_traits<T>::pubsub_type {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return reflect::type_traits<T>::pubsub_type::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

namespace detail {
const TopicRow& require_topic(std::string_view name, std::string_view type);
void require_partition(const TopicRow& row, const std::string& partition);
int wait_for_matched(const std::atomic<int>& matched, int count, std::chrono::milliseconds timeout);
}  // namespace detail

template <class T>
class Writer {
 public:
  Writer(Participant& participant, std::string_view topic_name, EndpointOptions options = {},
         EndpointEvents events = {})
      : row_(detail::require_topic(topic_name, reflect::type_traits<T>::name)), listener_(*this) {
    detail::require_partition(row_, options.partition);
    events_ = std::move(events);
    auto& topic =
        participant.topic(row_.name, eprosima::fastdds::dds::TypeSupport(new CheckedPubSubType<T>()));
    publisher_ = &participant.publisher(options.partition);
    const auto qos = participant.writer_qos_for(options.qos_row.value_or(row_.writer_qos), *publisher_);
    writer_ =
        publisher_->create_datawriter(&topic, qos, &listener_, eprosima::fastdds::dds::StatusMask::all());
    if (writer_ == nullptr) throw DdsError(fmt::format("cannot create writer on {}", row_.name));
  }
  ~Writer() {
    writer_->set_listener(nullptr);
    publisher_->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  void write(const T& sample) {
    if (!writer_->write(const_cast<T*>(&sample)))
      throw DdsError(fmt::format("write failed on {}", row_.name));
  }
  // Waits until every matched reliable reader has acknowledged every sample written (bounded): call it before
  // a participant goes, or its last samples die with it.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    const auto ms = timeout.count();
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<std::int32_t>(ms / 1000), static_cast<std::uint32_t>((ms % 1000) * 1000000))) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  int matched() const { return matched_.load(); }
  // Waits until at least `count` readers are matched; returns the matched count then.
  int wait_for_matched(int count, std::chrono::milliseconds timeout) const {
    return detail::wait_for_matched(matched_, count, timeout);
  }
  const TopicRow& row() const { return row_; }

 private:
  class Listener : public eprosima::fastdds::dds::DataWriterListener {
   public:
    explicit Listener(Writer& owner) : owner_(owner) {}
    void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                                const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
      owner_.matched_.store(s.current_count);
      if (owner_.events_.on_matched) owner_.events_.on_matched(s.current_count);
    }

   private:
    Writer& owner_;
  };

  TopicRow row_;
  Listener listener_;
  EndpointEvents events_;
  std::atomic<int> matched_{0};
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

template <class T>
class Reader {
 public:
  using Callback = std::function<void(const T&, const SampleOrigin&)>;

  Reader(Participant& participant, std::string_view topic_name, Callback callback,
         EndpointOptions options = {}, EndpointEvents events = {})
      : row_(detail::require_topic(topic_name, reflect::type_traits<T>::name)),
        participant_(participant),
        callback_(std::move(callback)),
        events_(std::move(events)),
        listener_(*this) {
    detail::require_partition(row_, options.partition);
    auto& topic =
        participant.topic(row_.name, eprosima::fastdds::dds::TypeSupport(new CheckedPubSubType<T>()));
    subscriber_ = &participant.subscriber(options.partition);
    const auto qos = participant.reader_qos_for(options.qos_row.value_or(row_.reader_qos), *subscriber_);
    reader_ =
        subscriber_->create_datareader(&topic, qos, &listener_, eprosima::fastdds::dds::StatusMask::all());
    if (reader_ == nullptr) throw DdsError(fmt::format("cannot create reader on {}", row_.name));
  }
  ~Reader() {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  int matched() const { return matched_.load(); }
  int wait_for_matched(int count, std::chrono::milliseconds timeout) const {
    return detail::wait_for_matched(matched_, count, timeout);
  }
  const TopicRow& row() const { return row_; }

 private:
  class Listener : public eprosima::fastdds::dds::DataReaderListener {
   public:
    explicit Listener(Reader& owner) : owner_(owner) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      T sample;
      eprosima::fastdds::dds::SampleInfo info;
      while (reader->take_next_sample(&sample, &info) ==
             eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        SampleOrigin origin;
        origin.participant = key_of(info.sample_identity.writer_guid().guidPrefix);
        if (auto peer = owner_.participant_.peer(origin.participant)) origin.identity = peer->identity;
        owner_.callback_(sample, origin);
      }
    }
    void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                                 const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
      owner_.matched_.store(s.current_count);
      if (owner_.events_.on_matched) owner_.events_.on_matched(s.current_count);
    }
    void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
      if (owner_.events_.on_liveliness) owner_.events_.on_liveliness(s.alive_count, s.not_alive_count);
    }
    void on_requested_deadline_missed(
        eprosima::fastdds::dds::DataReader*,
        const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override {
      if (owner_.events_.on_deadline_missed) owner_.events_.on_deadline_missed(s.total_count);
    }

   private:
    Reader& owner_;
  };

  TopicRow row_;
  Participant& participant_;
  Callback callback_;
  EndpointEvents events_;
  Listener listener_;
  std::atomic<int> matched_{0};
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace ffsim::bus
