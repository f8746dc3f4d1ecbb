#include "coordinator/service/watch_reactors.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <utility>
#include <vector>

#include "absl/synchronization/mutex.h"
#include "boost/asio/post.hpp"
#include "boost/asio/steady_timer.hpp"
#include "coordinator/service/studies_service.h"
#include "coordinator/service/study_convert.h"
#include "storage/validation.h"
#include "worker/service/grpc_status.h"

namespace sprung::coordinator {
namespace {

// Writes the hub's latest event whenever no write is in flight and the event is newer than
// the last one written; finishes after writing a terminal event. Without a live hub (the
// study is not running here) it follows the stored record: a finished study's state is
// written once; an unfinished one (run by another replica, or by none yet) is read again
// every kStoredPollInterval and written when it changed, until it ends, or until it starts
// running here (then its hub is followed).
constexpr auto kStoredPollInterval = std::chrono::milliseconds(500);
std::atomic<int64_t> active_watch_streams{0};  // for the sprung_watchers metric

class WatchReactor : public grpc::ServerWriteReactor<v1::ProgressEvent> {
 public:
  WatchReactor(StudiesService* service, std::string id, std::string caller)
      : service_(service), id_(std::move(id)), caller_(std::move(caller)) {
    ++active_watch_streams;
    if (!caller_.empty()) {
      // Owners are checked in the store before any event is written, so the running-study
      // fast path below is for servers that check no tokens.
      pending_read_ = true;
      boost::asio::post(service_->pool(), [this] { WriteStoredState(); });
      return;
    }
    if (FollowHub()) {
      MaybeWrite();
      return;
    }
    // Not running here: the stored record answers, read on the pool (it blocks).
    pending_read_ = true;
    boost::asio::post(service_->pool(), [this] { WriteStoredState(); });
  }

  void OnWriteDone(bool ok) override {
    {
      absl::MutexLock lock(&mu_);
      writing_ = false;
      if (finished_) return;
      if (!ok || last_terminal_) {
        finished_ = true;
        Finish(ok ? grpc::Status::OK : grpc::Status(grpc::StatusCode::CANCELLED, "watcher gone"));
        return;
      }
      if (polling_) {
        SchedulePoll();
        return;
      }
    }
    MaybeWrite();
  }

  void OnCancel() override {
    absl::MutexLock lock(&mu_);
    cancelled_ = true;
    // While the stored state is being read, that read finishes the call (this object must
    // stay alive until it returns).
    if (finished_ || pending_read_) return;
    finished_ = true;
    Finish(grpc::Status(grpc::StatusCode::CANCELLED, "watch cancelled"));
  }

  void OnDone() override {
    if (hub_ != nullptr) hub_->Unsubscribe(token_);
    --active_watch_streams;
    delete this;
  }

 private:
  void WriteStoredState() {
    auto record = service_->LookupStudy(id_, caller_);
    // The caller owns it: follow the live progress when the study runs here.
    if (record.ok() && !caller_.empty() && FollowHub()) {
      bool finish_cancelled = false;
      {
        absl::MutexLock lock(&mu_);
        pending_read_ = false;
        if (cancelled_ && !finished_) finished_ = finish_cancelled = true;
      }
      if (finish_cancelled) {
        Finish(grpc::Status(grpc::StatusCode::CANCELLED, "watch cancelled"));
      } else {
        MaybeWrite();
      }
      return;
    }
    if (record.ok() && !storage::StudyEnded(record->state)) {
      FollowStored(std::move(*record));
      return;
    }
    absl::MutexLock lock(&mu_);
    pending_read_ = false;
    finished_ = true;  // whatever happens below ends the call
    if (cancelled_) {
      Finish(grpc::Status(grpc::StatusCode::CANCELLED, "watch cancelled"));
    } else if (!record.ok()) {
      Finish(worker::ToGrpcStatus(record.status()));
    } else {
      event_ = ToProto(ProgressFromRecord(*record));
      // One event, then done: WriteAndFinish avoids a second round trip.
      StartWriteAndFinish(&event_, grpc::WriteOptions(), grpc::Status::OK);
    }
  }

  // Subscribes to the study's progress hub when it runs in this process. A hub whose runner
  // stopped without a final event (its lease went to another replica) is not followed.
  bool FollowHub() {
    std::shared_ptr<ProgressHub> hub = service_->manager()->Hub(id_);
    if (hub == nullptr || (!service_->manager()->Running(id_) && !hub->Latest().Terminal())) {
      return false;
    }
    hub_ = std::move(hub);
    token_ = hub_->Subscribe([this] { MaybeWrite(); });
    return true;
  }

  // One look at the stored record of an unfinished study not running here (on the pool,
  // pending_read_ set): writes it when it changed, else looks again later.
  void FollowStored(storage::StudyRecord record) {
    v1::ProgressEvent e = ToProto(ProgressFromRecord(record));
    absl::MutexLock lock(&mu_);
    pending_read_ = false;
    if (finished_) return;
    if (cancelled_) {
      finished_ = true;
      Finish(grpc::Status(grpc::StatusCode::CANCELLED, "watch cancelled"));
      return;
    }
    polling_ = true;
    const bool changed = !wrote_stored_ || e.state() != event_.state() ||
                         e.generation() != event_.generation() ||
                         e.evaluations_done() != event_.evaluations_done() ||
                         e.message() != event_.message();
    if (!changed) {
      SchedulePoll();
      return;
    }
    event_ = std::move(e);
    wrote_stored_ = true;
    if (storage::StudyEnded(record.state)) {
      finished_ = true;
      StartWriteAndFinish(&event_, grpc::WriteOptions(), grpc::Status::OK);
      return;
    }
    writing_ = true;
    StartWrite(&event_);
  }

  void SchedulePoll() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mu_) {
    pending_read_ = true;
    if (timer_ == nullptr) timer_ = std::make_unique<boost::asio::steady_timer>(service_->pool());
    timer_->expires_after(kStoredPollInterval);
    // Only a pending poll keeps the call open (Finish waits for it), so the timer is never
    // destroyed while armed; an aborted wait is still not a reason to touch the reactor.
    timer_->async_wait([this](const boost::system::error_code& ec) {
      if (ec != boost::asio::error::operation_aborted) Poll();
    });
  }

  void Poll() {
    {
      absl::MutexLock lock(&mu_);
      if (cancelled_) {
        pending_read_ = false;
        finished_ = true;
        Finish(grpc::Status(grpc::StatusCode::CANCELLED, "watch cancelled"));
        return;
      }
    }
    // No write is in flight while a poll is pending, so polling_ can be cleared before the
    // hub is subscribed: a hub event's write must end in MaybeWrite, never in a new poll.
    {
      absl::MutexLock lock(&mu_);
      polling_ = false;
    }
    if (FollowHub()) {  // it runs here now: its live progress from here on
      {
        absl::MutexLock lock(&mu_);
        pending_read_ = false;
        if (cancelled_ && !finished_) {  // cancelled while this poll was pending
          finished_ = true;
          Finish(grpc::Status(grpc::StatusCode::CANCELLED, "watch cancelled"));
          return;
        }
      }
      MaybeWrite();
      return;
    }
    auto record = service_->LookupStudy(id_, caller_);
    if (!record.ok()) {
      absl::MutexLock lock(&mu_);
      pending_read_ = false;
      finished_ = true;
      Finish(worker::ToGrpcStatus(record.status()));
      return;
    }
    FollowStored(std::move(*record));
  }

  void MaybeWrite() {
    absl::MutexLock lock(&mu_);
    if (writing_ || finished_ || last_terminal_) return;
    Progress p = hub_->Latest();
    if (p.sequence <= last_sequence_) return;
    last_sequence_ = p.sequence;
    last_terminal_ = p.Terminal();
    event_ = ToProto(p);
    writing_ = true;
    StartWrite(&event_);
  }

  StudiesService* service_;
  const std::string id_;
  const std::string caller_;
  std::shared_ptr<ProgressHub> hub_;
  int token_ = -1;
  absl::Mutex mu_;
  v1::ProgressEvent event_ ABSL_GUARDED_BY(mu_);
  bool writing_ ABSL_GUARDED_BY(mu_) = false;
  bool finished_ ABSL_GUARDED_BY(mu_) = false;
  bool last_terminal_ ABSL_GUARDED_BY(mu_) = false;
  bool cancelled_ ABSL_GUARDED_BY(mu_) = false;
  bool pending_read_ ABSL_GUARDED_BY(mu_) = false;  // a read or a poll's timer outstanding
  bool polling_ ABSL_GUARDED_BY(mu_) = false;        // following the stored record
  bool wrote_stored_ ABSL_GUARDED_BY(mu_) = false;
  std::unique_ptr<boost::asio::steady_timer> timer_ ABSL_GUARDED_BY(mu_);
  int64_t last_sequence_ ABSL_GUARDED_BY(mu_) = -1;
};

// Streams stored evaluations a page at a time: the next page is fetched (on the service's
// pool) only when the previous one has been written, so memory stays bounded.
class ListEvaluationsReactor : public grpc::ServerWriteReactor<v1::StoredEvaluation> {
 public:
  ListEvaluationsReactor(StudiesService* service, const v1::ListEvaluationsRequest& request,
                         std::string caller)
      : service_(service), id_(request.id()), caller_(std::move(caller)) {
    if (request.has_generation()) filter_.generation = request.generation();
    if (!request.status().empty()) filter_.status = request.status();
    filter_.limit = kPage;
    boost::asio::post(service_->pool(), [this] { Fetch(true); });
  }

  void OnWriteDone(bool ok) override {
    if (!ok) {
      Finish(grpc::Status(grpc::StatusCode::CANCELLED, "reader gone"));
      return;
    }
    WriteNext();
  }

  void OnDone() override { delete this; }

 private:
  static constexpr int64_t kPage = 1000;

  void Fetch(bool first) {
    if (first) {
      auto study = service_->LookupStudy(id_, caller_);
      if (!study.ok()) {
        Finish(worker::ToGrpcStatus(study.status()));
        return;
      }
      if (absl::Status s = storage::ValidateEvaluationFilter(filter_); !s.ok()) {
        Finish(worker::ToGrpcStatus(s));
        return;
      }
    }
    auto page = service_->store()->ListEvaluations(id_, filter_);
    if (!page.ok()) {
      Finish(worker::ToGrpcStatus(page.status()));
      return;
    }
    page_ = std::move(*page);
    next_ = 0;
    last_page_ = static_cast<int64_t>(page_.size()) < kPage;
    if (!page_.empty()) filter_.after_eval_id = page_.back().eval_id;
    WriteNext();
  }

  void WriteNext() {
    if (next_ < page_.size()) {
      message_ = ToProto(page_[next_++]);
      StartWrite(&message_);
    } else if (last_page_) {
      Finish(grpc::Status::OK);
    } else {
      boost::asio::post(service_->pool(), [this] { Fetch(false); });
    }
  }

  StudiesService* service_;
  const std::string id_;
  const std::string caller_;
  storage::EvaluationFilter filter_;
  std::vector<storage::EvaluationRecord> page_;
  size_t next_ = 0;
  bool last_page_ = false;
  v1::StoredEvaluation message_;
};

}  // namespace

int64_t ActiveWatchStreams() { return active_watch_streams.load(); }

grpc::ServerWriteReactor<v1::ProgressEvent>* NewWatchReactor(StudiesService* service,
                                                             const std::string& study_id,
                                                             const std::string& caller) {
  return new WatchReactor(service, study_id, caller);
}

grpc::ServerWriteReactor<v1::StoredEvaluation>* NewListEvaluationsReactor(
    StudiesService* service, const v1::ListEvaluationsRequest& request,
    const std::string& caller) {
  return new ListEvaluationsReactor(service, request, caller);
}

}  // namespace sprung::coordinator
