// ROS 2 services the way rmw_fastrtps carries them: requests on `rq/<name>Request`, replies on
// `rr/<name>Reply`. The client writes each request with related_sample_identity.writer_guid
// set to its reply reader's GUID; the server answers with related_sample_identity = {that
// GUID, the request's sequence number}, once its reply writer has matched that reader. A
// request whose related GUID is not a reader (a client that leaves it unset or names its
// request writer) is answered at once, addressed to that writer, as rmw_fastrtps does. Each
// client keeps only replies addressed to its reader, so concurrent callers each get their own.
#pragma once

#include <fastdds/rtps/common/WriteParams.h>

#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>

#include "orchard_nav/ros/endpoint.hpp"
#include "orchard_nav/ros/names.hpp"

namespace orchard_nav::ros {

using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::SampleIdentity;

/// Whether `guid` names a DataReader: RTPS 9.3.1.2 entity kinds of readers have bit 0x04 set,
/// writers' do not (rmw_fastrtps' test for "the related GUID is the reply reader").
inline bool isReaderGuid(const GUID_t& guid) { return (guid.entityId.value[3] & 0x04) != 0; }

template <typename Service>
class ServiceServer {
 public:
  using Request = typename Service::Request;
  using Response = typename Service::Response;
  using Handler = std::function<void(const Request&, Response&)>;

  ServiceServer(Context& context, const std::string& node_ns, const std::string& node_name,
                const std::string& resolved_name, Handler handler, const Qos& qos = Qos::services())
      : state_(std::make_shared<State>(context.executor(), std::move(handler))),
        reply_listener_(state_),
        request_listener_(state_),
        reply_(
            context, node_ns, node_name, serviceReplyToDds(resolved_name),
            eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<Response>::PubSubType()),
            MessageTraits<Response>::kName, qos, &reply_listener_),
        request_(
            context, node_ns, node_name, serviceRequestToDds(resolved_name),
            eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<Request>::PubSubType()),
            MessageTraits<Request>::kName, qos, &request_listener_) {
    state_->writer = &reply_.writer();
  }
  ~ServiceServer() {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->writer = nullptr;
  }

 private:
  struct Pending {
    GUID_t reply_to;
    SampleIdentity request_id;
    Response response;
    std::chrono::steady_clock::time_point since;
  };
  struct State {
    State(Executor& e, Handler h) : executor(e), handler(std::move(h)) {}
    Executor& executor;
    Handler handler;
    std::mutex mutex;
    eprosima::fastdds::dds::DataWriter* writer = nullptr;
    std::set<GUID_t> matched_readers;
    std::deque<Pending> pending;

    // Sends every reply whose client reader has matched; drops those older than 5 s.
    void flush() {
      std::lock_guard<std::mutex> lock(mutex);
      const auto now = std::chrono::steady_clock::now();
      for (auto it = pending.begin(); it != pending.end();) {
        // Only a reply reader can be waited for; a request writer's client gets it at once.
        const bool ready = !isReaderGuid(it->reply_to) || matched_readers.count(it->reply_to) != 0;
        if (writer != nullptr && ready) {
          eprosima::fastrtps::rtps::WriteParams params;
          SampleIdentity related;
          related.writer_guid(it->reply_to);
          related.sequence_number(it->request_id.sequence_number());
          params.related_sample_identity(related);
          writer->write(&it->response, params);
          it = pending.erase(it);
        } else if (now - it->since > std::chrono::seconds(5)) {
          it = pending.erase(it);
        } else {
          ++it;
        }
      }
    }
  };

  class ReplyListener : public MatchCounter {
   public:
    explicit ReplyListener(std::shared_ptr<State> s)
        : MatchCounter(s->executor), state_(std::move(s)) {}

   protected:
    void onMatched(const eprosima::fastrtps::rtps::InstanceHandle_t& handle, bool added) override {
      const GUID_t guid = eprosima::fastrtps::rtps::iHandle2GUID(handle);
      {
        std::lock_guard<std::mutex> lock(state_->mutex);
        if (added) {
          state_->matched_readers.insert(guid);
        } else {
          state_->matched_readers.erase(guid);
        }
      }
      if (added)
        state_->executor.post([weak = std::weak_ptr<State>(state_)] {
          if (auto s = weak.lock()) s->flush();
        });
    }

   private:
    std::shared_ptr<State> state_;
  };

  class RequestListener : public MatchCounter {
   public:
    explicit RequestListener(std::shared_ptr<State> s)
        : MatchCounter(s->executor), state_(std::move(s)) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      eprosima::fastdds::dds::SampleInfo info;
      Request request;
      while (reader->take_next_sample(&request, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        // Reply to the reader named in related_sample_identity; older clients leave it
        // unknown and are answered at their request writer's GUID.
        GUID_t reply_to = info.related_sample_identity.writer_guid();
        if (reply_to == GUID_t::unknown()) reply_to = info.sample_identity.writer_guid();
        state_->executor.post(
            [weak = std::weak_ptr<State>(state_), request, reply_to, id = info.sample_identity] {
              auto s = weak.lock();
              if (!s) return;
              Pending p{reply_to, id, Response(), std::chrono::steady_clock::now()};
              s->handler(request, p.response);
              {
                std::lock_guard<std::mutex> lock(s->mutex);
                s->pending.push_back(std::move(p));
              }
              s->flush();
            });
      }
    }

   private:
    std::shared_ptr<State> state_;
  };

  std::shared_ptr<State> state_;
  ReplyListener reply_listener_;
  RequestListener request_listener_;
  WriterHandle reply_;
  ReaderHandle request_;
};

template <typename Service>
class ServiceClient {
 public:
  using Request = typename Service::Request;
  using Response = typename Service::Response;
  using ResponseCallback = std::function<void(const Response&)>;

  ServiceClient(Context& context, const std::string& node_ns, const std::string& node_name,
                const std::string& resolved_name)
      : executor_(context.executor()),
        state_(std::make_shared<State>()),
        request_listener_(context.executor()),
        reply_listener_(context.executor(), state_),
        request_(
            context, node_ns, node_name, serviceRequestToDds(resolved_name),
            eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<Request>::PubSubType()),
            MessageTraits<Request>::kName, Qos::services(), &request_listener_),
        reply_(
            context, node_ns, node_name, serviceReplyToDds(resolved_name),
            eprosima::fastdds::dds::TypeSupport(new typename MessageTraits<Response>::PubSubType()),
            MessageTraits<Response>::kName, Qos::services(), &reply_listener_) {
    state_->reader_guid = reply_.reader().guid();
    state_->writer_guid = request_.writer().guid();
  }

  /// Whether a server's request reader and reply writer have both matched ours.
  bool serviceReady() const {
    return request_listener_.matched() > 0 && reply_listener_.matched() > 0;
  }
  bool waitForService(std::chrono::milliseconds timeout) {
    return executor_.spinUntil([this] { return serviceReady(); }, timeout);
  }

  /// How long an asyncCall() waits for its reply before its entry (and callback) is dropped;
  /// a reply that comes later is ignored. Default 5 s. @pre expiry > 0.
  void setReplyExpiry(std::chrono::milliseconds expiry) {
    std::lock_guard<std::mutex> lock(state_->mutex);
    state_->expiry = expiry;
  }
  /// Requests sent and neither answered nor expired.
  std::size_t pendingRequests() const {
    std::lock_guard<std::mutex> lock(state_->mutex);
    return state_->waiting.size();
  }

  /// Sends the request; `callback` runs on the executor when the reply arrives within the
  /// reply expiry. @return false if the request could not be written.
  bool asyncCall(const Request& request, ResponseCallback callback) {
    return send(request, std::move(callback)).has_value();
  }

  /// Calls and spins the executor until the reply or the timeout; on a time-out the request is
  /// forgotten (its reply, should it come, is ignored).
  /// @pre not called from inside an executor callback.
  std::optional<Response> call(const Request& request, std::chrono::milliseconds timeout) {
    auto result = std::make_shared<std::optional<Response>>();
    const auto sequence = send(request, [result](const Response& r) { *result = r; });
    if (!sequence) return std::nullopt;
    executor_.spinUntil([&] { return result->has_value(); }, timeout);
    if (!result->has_value()) {
      std::lock_guard<std::mutex> lock(state_->mutex);
      state_->waiting.erase(*sequence);
    }
    return *result;
  }

 private:
  struct Waiting {
    ResponseCallback callback;
    std::chrono::steady_clock::time_point sent;
  };
  struct State {
    mutable std::mutex mutex;
    GUID_t reader_guid;
    GUID_t writer_guid;
    std::chrono::milliseconds expiry{5000};
    std::map<std::uint64_t, Waiting> waiting;  // by request sequence number

    // Drops the entries older than the expiry. @pre mutex held.
    void dropExpired(std::chrono::steady_clock::time_point now) {
      for (auto it = waiting.begin(); it != waiting.end();) {
        it = now - it->second.sent > expiry ? waiting.erase(it) : std::next(it);
      }
    }
  };

  // Writes the request and files its callback; the request's sequence number, or nullopt.
  std::optional<std::uint64_t> send(const Request& request, ResponseCallback callback) {
    eprosima::fastrtps::rtps::WriteParams params;
    SampleIdentity related;
    related.writer_guid(state_->reader_guid);
    params.related_sample_identity(related);
    std::lock_guard<std::mutex> lock(state_->mutex);  // the reply may come before we file it
    const auto now = std::chrono::steady_clock::now();
    state_->dropExpired(now);
    if (!request_.writer().write(const_cast<Request*>(&request), params)) return std::nullopt;
    const std::uint64_t sequence = params.sample_identity().sequence_number().to64long();
    state_->waiting[sequence] = Waiting{std::move(callback), now};
    return sequence;
  }

  class ReplyListener : public MatchCounter {
   public:
    ReplyListener(Executor& e, std::shared_ptr<State> s) : MatchCounter(e), state_(std::move(s)) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
      eprosima::fastdds::dds::SampleInfo info;
      Response response;
      while (reader->take_next_sample(&response, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        ResponseCallback callback;
        {
          std::lock_guard<std::mutex> lock(state_->mutex);
          // rmw_fastrtps servers address the reply reader; very old ones the request writer.
          const GUID_t& to = info.related_sample_identity.writer_guid();
          if (to != state_->reader_guid && to != state_->writer_guid) continue;
          state_->dropExpired(std::chrono::steady_clock::now());
          const auto it =
              state_->waiting.find(info.related_sample_identity.sequence_number().to64long());
          if (it == state_->waiting.end()) continue;
          callback = std::move(it->second.callback);
          state_->waiting.erase(it);
        }
        executor_.post([callback, response] { callback(response); });
      }
    }

   private:
    std::shared_ptr<State> state_;
  };

  Executor& executor_;
  std::shared_ptr<State> state_;
  MatchCounter request_listener_;
  ReplyListener reply_listener_;
  WriterHandle request_;
  ReaderHandle reply_;
};

}  // namespace orchard_nav::ros
