// The Studies gRPC service (proto/sprung/v1/studies.proto) on the callback API.
//
// Handlers never block gRPC's threads: validation (which simulates the nominal design once)
// and database calls run on the service's own small thread pool, which finishes the call.
// WatchStudy subscribes to the study's progress hub and writes the latest event whenever the
// previous write has completed, so a slow watcher sees fewer events and never slows the study.
//
// Thread-safe. The store and manager are borrowed and must outlive the service; call Drain()
// after the server has shut down.
#ifndef SPRUNG_COORDINATOR_SERVICE_STUDIES_SERVICE_H_
#define SPRUNG_COORDINATOR_SERVICE_STUDIES_SERVICE_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "boost/asio/thread_pool.hpp"
#include "coordinator/service/plan_builder.h"
#include "coordinator/study/study_manager.h"
#include "sprung/v1/studies.grpc.pb.h"
#include "storage/study_store.h"

namespace sprung::coordinator {

struct StudiesServiceOptions {
  int threads = 4;                    // pool for blocking handler work
  std::string default_owner = "local";
  SpecLimits limits;
  // Evaluations the worker pool runs at once: a Bayesian study that sets no batch_size gets
  // this many points per proposal (stored in its spec at creation).
  int parallel_evaluations = 1;
};

class StudiesService final : public v1::Studies::CallbackService {
 public:
  StudiesService(storage::StudyStore* store, StudyManager* manager,
                 StudiesServiceOptions options = {});
  ~StudiesService() override;

  // Loads every unfinished study from the store and launches it from its checkpoint, except
  // those running here and, with leases, those another replica holds. Returns how many were
  // resumed; studies whose spec no longer validates are marked failed. With leases it is also
  // the manager's adopter, called every lease period, which is how a dead replica's studies
  // move here.
  absl::StatusOr<int> ResumeUnfinished();

  // Waits for pool work to finish. REQUIRES: the server is shut down.
  void Drain();

  grpc::ServerUnaryReactor* CreateStudy(grpc::CallbackServerContext* ctx,
                                        const v1::CreateStudyRequest* request,
                                        v1::Study* response) override;
  grpc::ServerUnaryReactor* GetStudy(grpc::CallbackServerContext* ctx,
                                     const v1::GetStudyRequest* request,
                                     v1::Study* response) override;
  grpc::ServerUnaryReactor* ListStudies(grpc::CallbackServerContext* ctx,
                                        const v1::ListStudiesRequest* request,
                                        v1::ListStudiesResponse* response) override;
  grpc::ServerUnaryReactor* CancelStudy(grpc::CallbackServerContext* ctx,
                                        const v1::CancelStudyRequest* request,
                                        v1::Study* response) override;
  grpc::ServerWriteReactor<v1::ProgressEvent>* WatchStudy(
      grpc::CallbackServerContext* ctx, const v1::WatchStudyRequest* request) override;
  grpc::ServerUnaryReactor* GetParetoFront(grpc::CallbackServerContext* ctx,
                                           const v1::GetParetoFrontRequest* request,
                                           v1::ParetoFront* response) override;
  grpc::ServerWriteReactor<v1::StoredEvaluation>* ListEvaluations(
      grpc::CallbackServerContext* ctx, const v1::ListEvaluationsRequest* request) override;
  grpc::ServerUnaryReactor* Decide(grpc::CallbackServerContext* ctx,
                                   const v1::DecideRequest* request,
                                   v1::Decision* response) override;
  grpc::ServerUnaryReactor* GetStudyResults(grpc::CallbackServerContext* ctx,
                                            const v1::GetStudyResultsRequest* request,
                                            v1::StudyResults* response) override;

  // The one place every handler finds a study by id: INVALID_ARGUMENT for an empty id,
  // NOT_FOUND for an unknown one. `caller` is the authenticated owner (empty when the server
  // does not check tokens); another owner's study is NOT_FOUND with the very message an
  // unknown id gets, so a refusal does not confirm that the study exists.
  absl::StatusOr<storage::StudyRecord> LookupStudy(const std::string& id,
                                                   const std::string& caller = "");

  // The blocking bodies, also used directly by tests; `caller` as for LookupStudy.
  absl::StatusOr<v1::Study> DoCreate(const v1::StudySpec& spec, const std::string& owner);
  absl::StatusOr<v1::Study> DoGet(const std::string& id, const std::string& caller = "");
  absl::StatusOr<v1::Study> DoCancel(const std::string& id, const std::string& caller = "");
  absl::StatusOr<v1::ParetoFront> DoFront(const v1::GetParetoFrontRequest& request,
                                          const std::string& caller = "");
  // Runs TOPSIS on the study's front or evaluations and stores the decision.
  absl::StatusOr<v1::Decision> DoDecide(const v1::DecideRequest& request,
                                        const std::string& caller = "");
  absl::StatusOr<v1::StudyResults> DoResults(const std::string& id,
                                             const std::string& caller = "");

  boost::asio::thread_pool& pool() { return pool_; }
  storage::StudyStore* store() { return store_; }
  StudyManager* manager() { return manager_; }

 private:
  // The owner the call authenticated as (empty: the server checks no tokens).
  static std::string Caller(const grpc::CallbackServerContext& ctx);
  // Runs `body` on the pool and finishes the unary call with its status.
  grpc::ServerUnaryReactor* Offload(grpc::CallbackServerContext* ctx,
                                    std::function<absl::Status()> body);

  storage::StudyStore* store_;
  StudyManager* manager_;
  StudiesServiceOptions options_;
  boost::asio::thread_pool pool_;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_SERVICE_STUDIES_SERVICE_H_
