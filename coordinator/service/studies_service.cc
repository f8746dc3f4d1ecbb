#include "coordinator/service/studies_service.h"

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "boost/asio/post.hpp"
#include "spdlog/spdlog.h"
#include "common/security/token_auth.h"
#include "common/status_macros.h"
#include "coordinator/service/plan_decision.h"
#include "coordinator/service/study_convert.h"
#include "coordinator/service/warm_start_check.h"
#include "coordinator/study/decision.h"
#include "coordinator/study/study_finish.h"
#include "coordinator/service/watch_reactors.h"
#include "google/protobuf/util/json_util.h"
#include "worker/service/grpc_status.h"

namespace sprung::coordinator {
namespace {

std::string NewStudyId() {
  // 64 random bits: ids are not secrets, only unique.
  std::random_device rd;
  const uint64_t v = (uint64_t{rd()} << 32) ^ rd();
  return absl::StrFormat("st-%016x", v);
}

}  // namespace

StudiesService::StudiesService(storage::StudyStore* store, StudyManager* manager,
                               StudiesServiceOptions options)
    : store_(store), manager_(manager), options_(std::move(options)),
      pool_(static_cast<size_t>(std::max(1, options_.threads))) {}

StudiesService::~StudiesService() { Drain(); }

std::string StudiesService::Caller(const grpc::CallbackServerContext& ctx) {
  return security::AuthenticatedOwner(ctx);
}

void StudiesService::Drain() { pool_.join(); }

grpc::ServerUnaryReactor* StudiesService::Offload(grpc::CallbackServerContext* ctx,
                                                  std::function<absl::Status()> body) {
  grpc::ServerUnaryReactor* reactor = ctx->DefaultReactor();
  boost::asio::post(pool_, [reactor, body = std::move(body)] {
    reactor->Finish(worker::ToGrpcStatus(body()));
  });
  return reactor;
}

absl::StatusOr<v1::Study> StudiesService::DoCreate(const v1::StudySpec& given,
                                                   const std::string& owner) {
  v1::StudySpec spec = given;
  if (spec.algorithm().has_bayesian() && !spec.algorithm().bayesian().has_batch_size()) {
    spec.mutable_algorithm()->mutable_bayesian()->set_batch_size(
        std::clamp(options_.parallel_evaluations, 1, options_.limits.max_batch_size));
  }
  const std::string id = NewStudyId();
  SPRUNG_ASSIGN_OR_RETURN(auto plan, BuildStudyPlan(spec, id, options_.limits));
  SPRUNG_RETURN_IF_ERROR(CheckNominalDesign(*plan));
  SPRUNG_RETURN_IF_ERROR(CheckWarmStart(
      spec, [&](const std::string& earlier) { return LookupStudy(earlier, owner); }));

  storage::StudyRecord record;
  record.id = id;
  record.name = spec.name();
  record.owner = owner.empty() ? options_.default_owner : owner;
  if (!spec.SerializeToString(&record.spec)) {
    return absl::InternalError("spec: could not be serialised");
  }
  google::protobuf::util::JsonPrintOptions json;
  json.preserve_proto_field_names = true;
  if (!google::protobuf::util::MessageToJsonString(spec, &record.spec_json, json).ok()) {
    return absl::InternalError("spec: could not be written as JSON");
  }
  record.state = storage::StudyState::kPending;
  record.message = "queued";
  record.evaluations_total = plan->evaluations_total;
  SPRUNG_RETURN_IF_ERROR(store_->CreateStudy(record));

  // With several replicas, a less loaded one may be the place for it: that one adopts it
  // within a second, and until then it is pending. Placed together with the other studies
  // waiting for a replica, so that a burst of submissions is spread as every replica's
  // adopter spreads it.
  // (The study is stored: if the list cannot be read, it is placed alone, never lost.)
  std::vector<std::string> ids = {id};
  absl::StatusOr<std::vector<storage::StudyRecord>> waiting = store_->ListUnfinishedStudies();
  if (waiting.ok()) {
    for (const auto& r : *waiting) {
      if (r.id != id) ids.push_back(r.id);
    }
  }
  if (manager_->ToLaunchHere(ids).count(id) == 0) {
    spdlog::info("event=study_placed_elsewhere study={}", id);
    return DoGet(id);
  }
  Progress initial;
  initial.study_id = id;
  initial.evaluations_total = record.evaluations_total;
  initial.message = "queued";
  absl::Status launched = manager_->Launch(std::move(plan), initial);
  // Already running: the adopter (another thread, or with leases another replica) was
  // quicker. Either way the study runs.
  if (!launched.ok() && launched.code() != absl::StatusCode::kAlreadyExists &&
      launched.code() != absl::StatusCode::kFailedPrecondition) {
    return launched;
  }
  return DoGet(id);
}

absl::StatusOr<storage::StudyRecord> StudiesService::LookupStudy(const std::string& id,
                                                                 const std::string& caller) {
  if (id.empty()) return absl::InvalidArgumentError("id: a study id is required");
  absl::StatusOr<storage::StudyRecord> record = store_->GetStudy(id);
  const bool hidden = record.ok() && !caller.empty() && record->owner != caller;
  if (hidden || absl::IsNotFound(record.status())) {
    return absl::NotFoundError(absl::StrCat("id: no study '", id, "'"));
  }
  return record;
}

absl::StatusOr<v1::Study> StudiesService::DoGet(const std::string& id, const std::string& caller) {
  SPRUNG_ASSIGN_OR_RETURN(storage::StudyRecord record, LookupStudy(id, caller));
  return ToProto(record);
}

absl::StatusOr<v1::Decision> StudiesService::DoDecide(const v1::DecideRequest& request,
                                                      const std::string& caller) {
  SPRUNG_ASSIGN_OR_RETURN(storage::StudyRecord record, LookupStudy(request.id(), caller));
  v1::StudySpec spec;
  if (!spec.ParseFromString(record.spec)) return absl::DataLossError("stored spec cannot be parsed");
  // The criteria need only the study's names, not its plan (nothing is compiled or simulated).
  SPRUNG_ASSIGN_OR_RETURN(DecisionDef def,
                          BuildDecision(request.decision(), "decision", NamesOf(spec)));
  SPRUNG_ASSIGN_OR_RETURN(auto candidates, def.from_front ? LoadFront(store_, record.id)
                                                          : LoadEvaluations(store_, record.id));
  SPRUNG_ASSIGN_OR_RETURN(DecisionOutcome outcome, RunDecision(def, candidates));
  const std::string json = outcome.json.dump();
  SPRUNG_RETURN_IF_ERROR(store_->SaveDecision(record.id, "topsis", def.spec_json, json));

  v1::Decision out;
  out.set_study_id(record.id);
  out.set_method("topsis");
  for (const auto& c : def.criteria) out.add_criteria(c.name);
  for (double w : outcome.result.weights) out.add_weights(w);
  for (const auto& w : outcome.result.warnings) out.add_warnings(w);
  for (int row : outcome.result.order) {
    const storage::EvaluationRecord& e = *outcome.designs[row];
    v1::RankedDesign* r = out.add_ranking();
    r->set_eval_id(e.eval_id);
    r->set_rank(outcome.result.rank[row]);
    r->set_closeness(outcome.result.closeness[row]);
    r->set_distance_to_ideal(outcome.result.distance_to_ideal[row]);
    r->set_distance_to_anti_ideal(outcome.result.distance_to_anti_ideal[row]);
    for (const auto& [k, v] : e.params) (*r->mutable_params())[k] = v;
    for (double v : outcome.matrix[row]) r->add_criteria(v);
  }
  out.set_json(json);
  return out;
}

absl::StatusOr<v1::StudyResults> StudiesService::DoResults(const std::string& id,
                                                           const std::string& caller) {
  SPRUNG_ASSIGN_OR_RETURN(storage::StudyRecord record, LookupStudy(id, caller));
  SPRUNG_ASSIGN_OR_RETURN(auto analyses, store_->ListAnalyses(record.id));
  SPRUNG_ASSIGN_OR_RETURN(auto decisions, store_->ListDecisions(record.id));
  v1::StudyResults out;
  out.set_study_id(record.id);
  for (const auto& [kind, json] : analyses) {
    v1::StoredAnalysis* a = out.add_analyses();
    a->set_kind(kind);
    a->set_json(json);
  }
  for (const auto& d : decisions) {
    v1::StoredDecision* sd = out.add_decisions();
    sd->set_method(d.method);
    sd->set_spec_json(d.spec_json);
    sd->set_ranking_json(d.ranking_json);
  }
  return out;
}

absl::StatusOr<v1::Study> StudiesService::DoCancel(const std::string& id,
                                                   const std::string& caller) {
  SPRUNG_ASSIGN_OR_RETURN(auto study, DoGet(id, caller));
  absl::Status s = manager_->Cancel(id);
  if (absl::IsNotFound(s)) {
    // Not running in this process: a stored unfinished study is cancelled in the store.
    const auto state = study.state();
    if (state == v1::PENDING || state == v1::RUNNING || state == v1::WAITING) {
      SPRUNG_RETURN_IF_ERROR(store_->UpdateStudyState(id, storage::StudyState::kCancelled,
                                                      "cancelled by request"));
    }
  } else if (!s.ok()) {
    return s;
  } else {
    // Wait briefly so the answer shows the cancelled state in the common case.
    for (int i = 0; i < 100; ++i) {
      auto hub = manager_->Hub(id);
      if (hub == nullptr || hub->Latest().Terminal()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  return DoGet(id);
}

absl::StatusOr<v1::ParetoFront> StudiesService::DoFront(const v1::GetParetoFrontRequest& req,
                                                        const std::string& caller) {
  SPRUNG_ASSIGN_OR_RETURN(auto study, DoGet(req.id(), caller));
  std::optional<int> generation;
  if (req.has_generation()) generation = req.generation();
  // Kept as a StatusOr: moving the optional out (SPRUNG_ASSIGN_OR_RETURN) trips GCC 12's
  // -Wmaybe-uninitialized, a false positive.
  const absl::StatusOr<std::optional<storage::FrontRecord>> stored =
      store_->GetFront(req.id(), generation);
  if (!stored.ok()) return stored.status();
  const std::optional<storage::FrontRecord>& front = *stored;
  v1::ParetoFront out;
  out.set_study_id(req.id());
  for (const auto& o : study.spec().objectives()) out.add_objective_names(o.name());
  // An identification study's front is its best-fitting evaluation (identification_driver.cc).
  if (study.spec().algorithm().has_identification()) out.add_objective_names("fit_error");
  if (!front.has_value()) {
    if (generation.has_value()) {
      return absl::NotFoundError(absl::StrCat("generation ", *generation, " of study ", req.id(),
                                              " has no stored front"));
    }
    out.set_generation(-1);
    return out;
  }
  out.set_generation(front->generation);
  out.set_hypervolume(front->hypervolume);
  const std::set<int64_t> ids(front->eval_ids.begin(), front->eval_ids.end());
  storage::EvaluationFilter filter;
  filter.limit = 5000;
  for (;;) {
    SPRUNG_ASSIGN_OR_RETURN(auto page, store_->ListEvaluations(req.id(), filter));
    for (const auto& e : page) {
      if (!ids.count(e.eval_id)) continue;
      v1::FrontPoint* p = out.add_points();
      p->set_eval_id(e.eval_id);
      for (const auto& [k, v] : e.params) (*p->mutable_params())[k] = v;
      for (double v : e.objectives) p->add_objectives(v);
      for (const auto& [k, v] : e.metrics) (*p->mutable_metrics())[k] = v;
    }
    if (static_cast<int64_t>(page.size()) < filter.limit) break;
    filter.after_eval_id = page.back().eval_id;
  }
  return out;
}

absl::StatusOr<int> StudiesService::ResumeUnfinished() {
  SPRUNG_ASSIGN_OR_RETURN(auto studies, store_->ListUnfinishedStudies());
  int resumed = 0;
  // Studies another replica runs, or that are placed on another, are not even parsed: this
  // replica's limits may differ (a rolling update), and marking one failed here would end it
  // there.
  std::vector<std::string> ids;
  for (const auto& r : studies) ids.push_back(r.id);
  const std::set<std::string> here = manager_->ToLaunchHere(ids);
  for (const auto& r : studies) {
    if (here.count(r.id) == 0) continue;
    v1::StudySpec spec;
    absl::StatusOr<std::unique_ptr<StudyPlan>> plan =
        spec.ParseFromString(r.spec) ? BuildStudyPlan(spec, r.id, options_.limits)
                                     : absl::DataLossError("stored spec cannot be parsed");
    if (!plan.ok()) {
      SPRUNG_RETURN_IF_ERROR(store_->UpdateStudyState(
          r.id, storage::StudyState::kFailed,
          absl::StrCat("cannot resume: ", plan.status().message())));
      continue;
    }
    absl::Status launched = manager_->Launch(std::move(*plan), ProgressFromRecord(r));
    // Held by another replica (its lease runs), or launched here meanwhile.
    if (launched.code() == absl::StatusCode::kFailedPrecondition ||
        launched.code() == absl::StatusCode::kAlreadyExists) {
      continue;
    }
    SPRUNG_RETURN_IF_ERROR(launched);
    ++resumed;
  }
  return resumed;
}

grpc::ServerUnaryReactor* StudiesService::CreateStudy(grpc::CallbackServerContext* ctx,
                                                      const v1::CreateStudyRequest* request,
                                                      v1::Study* response) {
  return Offload(ctx, [this, request, response, caller = Caller(*ctx)]() -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(auto s, DoCreate(request->spec(), caller));
    *response = std::move(s);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* StudiesService::GetStudy(grpc::CallbackServerContext* ctx,
                                                   const v1::GetStudyRequest* request,
                                                   v1::Study* response) {
  return Offload(ctx, [this, request, response, caller = Caller(*ctx)]() -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(auto s, DoGet(request->id(), caller));
    *response = std::move(s);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* StudiesService::ListStudies(grpc::CallbackServerContext* ctx,
                                                      const v1::ListStudiesRequest* request,
                                                      v1::ListStudiesResponse* response) {
  return Offload(ctx, [this, response, caller = Caller(*ctx)]() -> absl::Status {
    // An empty caller lists everyone's studies (no tokens checked).
    SPRUNG_ASSIGN_OR_RETURN(auto list, store_->ListStudies(caller));
    for (const auto& r : list) *response->add_studies() = ToProto(r);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* StudiesService::CancelStudy(grpc::CallbackServerContext* ctx,
                                                      const v1::CancelStudyRequest* request,
                                                      v1::Study* response) {
  return Offload(ctx, [this, request, response, caller = Caller(*ctx)]() -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(auto s, DoCancel(request->id(), caller));
    *response = std::move(s);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* StudiesService::GetParetoFront(grpc::CallbackServerContext* ctx,
                                                         const v1::GetParetoFrontRequest* request,
                                                         v1::ParetoFront* response) {
  return Offload(ctx, [this, request, response, caller = Caller(*ctx)]() -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(auto s, DoFront(*request, caller));
    *response = std::move(s);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* StudiesService::Decide(grpc::CallbackServerContext* ctx,
                                                 const v1::DecideRequest* request,
                                                 v1::Decision* response) {
  return Offload(ctx, [this, request, response, caller = Caller(*ctx)]() -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(auto s, DoDecide(*request, caller));
    *response = std::move(s);
    return absl::OkStatus();
  });
}

grpc::ServerUnaryReactor* StudiesService::GetStudyResults(grpc::CallbackServerContext* ctx,
                                                          const v1::GetStudyResultsRequest* request,
                                                          v1::StudyResults* response) {
  return Offload(ctx, [this, request, response, caller = Caller(*ctx)]() -> absl::Status {
    SPRUNG_ASSIGN_OR_RETURN(auto s, DoResults(request->id(), caller));
    *response = std::move(s);
    return absl::OkStatus();
  });
}

grpc::ServerWriteReactor<v1::ProgressEvent>* StudiesService::WatchStudy(
    grpc::CallbackServerContext* ctx, const v1::WatchStudyRequest* request) {
  return NewWatchReactor(this, request->id(), Caller(*ctx));
}

grpc::ServerWriteReactor<v1::StoredEvaluation>* StudiesService::ListEvaluations(
    grpc::CallbackServerContext* ctx, const v1::ListEvaluationsRequest* request) {
  return NewListEvaluationsReactor(this, *request, Caller(*ctx));
}

}  // namespace sprung::coordinator
