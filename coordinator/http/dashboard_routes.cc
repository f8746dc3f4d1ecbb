#include "coordinator/http/dashboard_routes.h"

#include <algorithm>
#include <chrono>
#include <cstdint>

#include "absl/strings/match.h"
#include "common/status_macros.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/version/version.h"
#include "coordinator/http/static_files.h"
#include "coordinator/service/study_convert.h"
#include "proto/json/study_json.h"
#include "storage/validation.h"

namespace sprung::http {

namespace {

// The build that answers (/readyz, /api/version; the dashboard's header shows it).
nlohmann::json BuildJson() {
  const BuildVersion& b = ThisBuild();
  return {{"program", "sprung-coordinator"},
          {"version", b.version},
          {"commit", b.commit},
          {"build_type", b.build_type}};
}

constexpr int kMaxEvaluationPage = 10000;
// Hypervolumes read for the convergence plot: every generation up to this many, else a
// sample (view::HypervolumeSampleGenerations), so a long study costs at most this many reads.
constexpr int kMaxHypervolumeReads = 200;
// Evaluations listed in a bundle, newest first.
constexpr int kNewestRows = 100;
// A running study's bundle is rebuilt at most this often, however many dashboards poll.
constexpr std::chrono::milliseconds kBundleRefresh{1000};

HttpResponse Json(int status, const nlohmann::json& body) {
  return HttpResponse{status, "application/json",
                      body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n",
                      {{"Cache-Control", "no-store"}}};
}

HttpResponse Error(const absl::Status& s) {
  int code = 500;
  switch (s.code()) {
    case absl::StatusCode::kInvalidArgument:
      code = 400;
      break;
    case absl::StatusCode::kNotFound:
      code = 404;
      break;
    case absl::StatusCode::kUnavailable:
    case absl::StatusCode::kDeadlineExceeded:
      code = 503;
      break;
    default:
      break;
  }
  return Json(code, {{"error", std::string(s.message())}});
}

absl::StatusOr<int64_t> IntParam(const HttpRequest& r, const std::string& name, int64_t fallback,
                                 int64_t lo, int64_t hi) {
  auto it = r.query.find(name);
  if (it == r.query.end()) return fallback;
  int64_t v = 0;
  if (!absl::SimpleAtoi(it->second, &v) || v < lo || v > hi) {
    return absl::InvalidArgumentError(
        absl::StrCat(name, ": '", it->second, "' is not an integer in ", lo, "..", hi));
  }
  return v;
}

}  // namespace

DashboardRoutes::DashboardRoutes(coordinator::StudiesService* service, ReadinessProbe* readiness,
                                 metrics::Registry* registry, std::string web_root)
    : service_(service),
      store_(service->store()),
      readiness_(readiness),
      registry_(registry),
      web_root_(std::move(web_root)) {}

HttpResponse DashboardRoutes::Handle(const HttpRequest& request) {
  HttpResponse response;
  if (request.method != "GET" && request.method != "HEAD") {
    response = Json(405, {{"error", absl::StrCat("method ", request.method,
                                                 " not allowed: the HTTP port is read-only")}});
    response.headers["Allow"] = "GET, HEAD";
  } else if (request.path == "/healthz") {
    response = HttpResponse{200, "text/plain; charset=utf-8", "ok\n", {}};
  } else if (request.path == "/readyz") {
    const Readiness r = readiness_->Check();
    nlohmann::json body = r.ToJson();
    body["build"] = BuildJson();
    response = Json(r.ready ? 200 : 503, body);
  } else if (request.path == "/metrics") {
    response = HttpResponse{200, "text/plain; version=0.0.4; charset=utf-8",
                            registry_->Exposition(), {}};
  } else if (absl::StartsWith(request.path, "/api/")) {
    absl::StatusOr<std::string> caller = std::string();
    if (tokens_ != nullptr) caller = tokens_->AuthenticateHeader(request.authorization);
    if (!caller.ok()) {
      response = Json(401, {{"error", std::string(caller.status().message())}});
      response.headers["WWW-Authenticate"] = "Bearer";
    } else {
      auto api = Api(request, *caller);
      response = api.ok() ? *std::move(api) : Error(api.status());
    }
  } else {
    response = ServeStaticFile(web_root_, request.path);
  }
  registry_
      ->AddCounter("sprung_http_requests_total", "HTTP requests answered, by status code",
                   {{"code", std::to_string(response.status)}})
      ->Increment();
  return response;
}

std::optional<v1::ProgressEvent> DashboardRoutes::LiveProgress(const std::string& id) {
  auto hub = service_->manager()->Hub(id);
  if (hub == nullptr) return std::nullopt;
  return coordinator::ToProto(hub->Latest());
}

absl::StatusOr<nlohmann::json> DashboardRoutes::StudyJson(const std::string& id) {
  SPRUNG_ASSIGN_OR_RETURN(auto study, service_->DoGet(id));
  nlohmann::json out = study_json::StudyToJson(study);
  out["spec"] = view::SpecSummaryToJson(study.spec());
  auto live = LiveProgress(id);
  out["progress"] = study_json::ProgressToJson(live ? *live : view::ProgressFromStudy(study));
  return out;
}

std::shared_ptr<DashboardRoutes::Followed> DashboardRoutes::FollowedStudy(const std::string& id) {
  absl::MutexLock lock(&mu_);
  auto& slot = followed_[id];
  if (slot == nullptr) slot = std::make_shared<Followed>();
  return slot;
}

absl::Status DashboardRoutes::RefreshFront(const v1::Study& study,
                                           const std::optional<storage::FrontRecord>& record,
                                           Followed& f,
                                           std::map<int64_t, v1::StoredEvaluation> new_rows) {
  if (!record.has_value()) {
    f.front = v1::ParetoFront();
    f.front.set_study_id(study.id());
    f.front.set_generation(-1);
    for (const auto& o : study.spec().objectives()) f.front.add_objective_names(o.name());
    f.front_rows.clear();
    f.have_front = true;
    return absl::OkStatus();
  }
  const storage::FrontRecord& r = *record;
  if (f.have_front && f.front.generation() == r.generation) return absl::OkStatus();
  // The new front's members are rows seen before (the previous front) or just read; only
  // when one is neither (a resumed study, a front reaching further back) read it in full.
  std::map<int64_t, v1::StoredEvaluation> rows;
  bool complete = true;
  for (int64_t id : r.eval_ids) {
    if (auto it = new_rows.find(id); it != new_rows.end()) {
      rows[id] = std::move(it->second);
    } else if (auto old = f.front_rows.find(id); old != f.front_rows.end()) {
      rows[id] = old->second;
    } else {
      complete = false;
      break;
    }
  }
  if (!complete) {
    v1::GetParetoFrontRequest request;
    request.set_id(study.id());
    request.set_generation(r.generation);
    SPRUNG_ASSIGN_OR_RETURN(auto full, service_->DoFront(request));
    f.front = std::move(full);
    f.front_rows.clear();
    for (const auto& p : f.front.points()) {
      v1::StoredEvaluation e;
      e.set_eval_id(p.eval_id());
      *e.mutable_params() = p.params();
      *e.mutable_objectives() = p.objectives();
      *e.mutable_metrics() = p.metrics();
      f.front_rows[p.eval_id()] = std::move(e);
    }
    f.have_front = true;
    return absl::OkStatus();
  }
  v1::ParetoFront front;
  front.set_study_id(study.id());
  front.set_generation(r.generation);
  front.set_hypervolume(r.hypervolume);
  for (const auto& o : study.spec().objectives()) front.add_objective_names(o.name());
  for (const auto& [id, e] : rows) {  // eval_id order, as DoFront lists them
    v1::FrontPoint* p = front.add_points();
    p->set_eval_id(id);
    *p->mutable_params() = e.params();
    *p->mutable_objectives() = e.objectives();
    *p->mutable_metrics() = e.metrics();
  }
  f.front = std::move(front);
  f.front_rows = std::move(rows);
  f.have_front = true;
  return absl::OkStatus();
}

absl::Status DashboardRoutes::Refresh(const v1::Study& study, Followed& f) {
  const std::string& id = study.id();
  if (f.convergence == nullptr) {
    f.convergence = std::make_unique<view::ConvergenceAccumulator>(study.spec());
    f.surrogate = std::make_unique<view::SurrogateAccumulator>(study.spec());
  }
  // The front before the rows: every row it names is then stored, so it is either a previous
  // front's or among the rows read below (read the other way round, a commit in between
  // would name rows not yet read).
  SPRUNG_ASSIGN_OR_RETURN(auto front_record, store_->GetFront(id, std::nullopt));
  // Only the rows stored since the last refresh.
  std::map<int64_t, v1::StoredEvaluation> new_rows;
  storage::EvaluationFilter filter;
  filter.limit = 5000;
  for (;;) {
    filter.after_eval_id = f.after_eval_id;
    SPRUNG_ASSIGN_OR_RETURN(auto page, store_->ListEvaluations(id, filter));
    for (const auto& r : page) {
      v1::StoredEvaluation e = coordinator::ToProto(r);
      f.convergence->Add(e);
      f.surrogate->Add(e);
      ++f.evaluations_total;
      f.after_eval_id = std::max(f.after_eval_id, r.eval_id);
      f.newest.push_back(e);
      if (f.newest.size() > static_cast<size_t>(kNewestRows)) f.newest.pop_front();
      new_rows[r.eval_id] = std::move(e);
    }
    if (static_cast<int64_t>(page.size()) < filter.limit) break;
  }
  SPRUNG_RETURN_IF_ERROR(RefreshFront(study, front_record, f, std::move(new_rows)));
  // Hypervolumes of committed generations do not change: read each sampled one once.
  for (int g : view::HypervolumeSampleGenerations(study.generation(), kMaxHypervolumeReads)) {
    if (f.hypervolumes.count(g)) continue;
    SPRUNG_ASSIGN_OR_RETURN(auto front, store_->GetFront(id, g));
    if (front.has_value()) f.hypervolumes[g] = front->hypervolume;
  }

  view::StudyData data;
  data.study = study;
  data.progress = LiveProgress(id);
  data.front = f.front;
  data.newest_evaluations.assign(f.newest.begin(), f.newest.end());
  data.evaluations_total = f.evaluations_total;
  data.convergence = f.convergence->ToJson(f.hypervolumes);
  data.surrogate = f.surrogate->ToJson();
  SPRUNG_ASSIGN_OR_RETURN(auto analyses, store_->ListAnalyses(id));
  data.analyses = std::move(analyses);
  SPRUNG_ASSIGN_OR_RETURN(auto decisions, store_->ListDecisions(id));
  for (const auto& d : decisions) data.decisions.push_back({d.method, d.spec_json, d.ranking_json});
  f.bundle = view::StudyBundle(data);
  return absl::OkStatus();
}

absl::StatusOr<nlohmann::json> DashboardRoutes::Bundle(const std::string& id) {
  SPRUNG_ASSIGN_OR_RETURN(auto study, service_->DoGet(id));
  std::shared_ptr<Followed> f = FollowedStudy(id);
  absl::MutexLock lock(&f->mu);
  const auto now = std::chrono::steady_clock::now();
  const bool unchanged = f->generation == study.generation() &&
                         f->evaluations_done == study.evaluations_done() &&
                         f->state == static_cast<int>(study.state());
  // A study that just ended is rebuilt at once: its dashboard stops polling.
  const bool fresh = now - f->built < kBundleRefresh && f->state == static_cast<int>(study.state());
  if (!f->bundle.is_null() && (unchanged || fresh)) {
    nlohmann::json bundle = f->bundle;
    auto live = LiveProgress(id);
    bundle["progress"] = study_json::ProgressToJson(live ? *live : view::ProgressFromStudy(study));
    return bundle;
  }
  SPRUNG_RETURN_IF_ERROR(Refresh(study, *f));
  f->generation = study.generation();
  f->evaluations_done = study.evaluations_done();
  f->state = static_cast<int>(study.state());
  f->built = now;
  return f->bundle;
}

absl::StatusOr<HttpResponse> DashboardRoutes::Api(const HttpRequest& request,
                                                  const std::string& caller) {
  std::vector<std::string> parts =
      absl::StrSplit(request.path.substr(std::string("/api/").size()), '/', absl::SkipEmpty());
  if (parts.size() == 1 && parts[0] == "version") {
    nlohmann::json body = BuildJson();
    body["workers"] = nlohmann::json::array();
    for (const Readiness::Worker& w : readiness_->Check().workers) {
      body["workers"].push_back({{"target", w.target}, {"build", w.build}});
    }
    return Json(200, body);
  }
  if (parts.empty() || parts[0] != "studies" || parts.size() > 3) {
    return absl::NotFoundError(absl::StrCat("no API endpoint ", request.path));
  }
  if (parts.size() == 1) {
    SPRUNG_ASSIGN_OR_RETURN(auto list, store_->ListStudies(caller));
    nlohmann::json studies = nlohmann::json::array();
    for (const auto& r : list) {
      const v1::Study s = coordinator::ToProto(r);
      nlohmann::json j = study_json::StudyToJson(s);
      auto live = LiveProgress(r.id);
      j["progress"] = study_json::ProgressToJson(live ? *live : view::ProgressFromStudy(s));
      studies.push_back(std::move(j));
    }
    return Json(200, {{"studies", studies}});
  }
  const std::string& id = parts[1];
  // Another owner's study reads as unknown, as on the gRPC port.
  SPRUNG_RETURN_IF_ERROR(service_->LookupStudy(id, caller).status());
  if (parts.size() == 2) {
    SPRUNG_ASSIGN_OR_RETURN(auto j, StudyJson(id));
    return Json(200, j);
  }
  const std::string& what = parts[2];
  if (what == "bundle") {
    SPRUNG_ASSIGN_OR_RETURN(auto b, Bundle(id));
    return Json(200, b);
  }
  if (what == "front") {
    v1::GetParetoFrontRequest req;
    req.set_id(id);
    if (request.query.count("generation")) {
      SPRUNG_ASSIGN_OR_RETURN(auto g, IntParam(request, "generation", 0, 0, 1 << 30));
      req.set_generation(static_cast<int>(g));
    }
    SPRUNG_ASSIGN_OR_RETURN(auto front, service_->DoFront(req));
    return Json(200, study_json::FrontToJson(front));
  }
  if (what == "evaluations") {
    storage::EvaluationFilter filter;  // the study's existence was checked above
    SPRUNG_ASSIGN_OR_RETURN(auto limit, IntParam(request, "limit", 1000, 1, kMaxEvaluationPage));
    filter.limit = limit;
    SPRUNG_ASSIGN_OR_RETURN(auto after, IntParam(request, "after", -1, -1, INT64_MAX));
    filter.after_eval_id = after;
    if (request.query.count("generation")) {
      SPRUNG_ASSIGN_OR_RETURN(auto g, IntParam(request, "generation", 0, 0, 1 << 30));
      filter.generation = static_cast<int>(g);
    }
    if (auto it = request.query.find("status"); it != request.query.end()) {
      filter.status = it->second;
    }
    SPRUNG_RETURN_IF_ERROR(storage::ValidateEvaluationFilter(filter));
    SPRUNG_ASSIGN_OR_RETURN(auto rows, store_->ListEvaluations(id, filter));
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : rows) out.push_back(study_json::EvaluationToJson(coordinator::ToProto(e)));
    nlohmann::json body = {{"evaluations", out}};
    if (static_cast<int64_t>(rows.size()) == filter.limit) body["next_after"] = rows.back().eval_id;
    return Json(200, body);
  }
  if (what == "convergence" || what == "surrogate" || what == "topsis" || what == "analyses") {
    SPRUNG_ASSIGN_OR_RETURN(auto b, Bundle(id));
    if (what == "analyses") {
      return Json(200, {{"analyses", b["analyses"]}, {"decisions", b["decisions"]}});
    }
    return Json(200, {{what, b[what]}});
  }
  return absl::NotFoundError(absl::StrCat("no API endpoint ", request.path));
}

}  // namespace sprung::http
