// DashboardRoutes: what the coordinator's HTTP port answers (docs/dashboard.md):
//
//   GET /healthz                          200 "ok" while the process serves
//   GET /readyz                           200 or 503 with ReadinessProbe's JSON
//   GET /metrics                          Prometheus text exposition of the registry
//   GET /api/studies                      {"studies": [study + "progress"]}, newest first
//   GET /api/studies/ID                   study + "spec" summary + "progress"
//   GET /api/studies/ID/front[?generation=G]
//   GET /api/studies/ID/evaluations[?generation=G&status=S&after=EVAL_ID&limit=N]
//   GET /api/studies/ID/convergence
//   GET /api/studies/ID/surrogate         forecasts beside results (surrogate_view.h)
//   GET /api/studies/ID/topsis
//   GET /api/studies/ID/analyses          {"analyses": [...], "decisions": [...]}
//   GET /api/studies/ID/bundle            everything the dashboard draws (study_bundle.h)
//   GET /, /dashboard.js, ...             the dashboard's files from the web root
//
// Errors are JSON {"error": message} with 400 (bad parameter, naming it), 404 (unknown
// study or path), 405 (not GET/HEAD), 503 (database unavailable) or 500.
// Progress comes from the study's live hub when it runs in this coordinator, else from the
// stored record. Each study's bundle is followed incrementally: only evaluations stored since
// the last look are read (the convergence history is accumulated, the newest rows kept), the
// front is rebuilt from the previous front's rows and the new ones (read in full only when a
// member is neither), and a running study's bundle is rebuilt at most once per
// `kBundleRefresh`, so any number of dashboards polling a large, fast study cost a bounded
// amount of database work.
//
// Thread-safe. Everything passed in is borrowed and must outlive the routes.
#ifndef SPRUNG_COORDINATOR_HTTP_DASHBOARD_ROUTES_H_
#define SPRUNG_COORDINATOR_HTTP_DASHBOARD_ROUTES_H_

#include <deque>
#include <map>
#include <memory>
#include <string>

#include "absl/synchronization/mutex.h"
#include "common/security/bearer_tokens.h"
#include "coordinator/http/http_server.h"
#include "coordinator/http/readiness.h"
#include "coordinator/http/view/study_bundle.h"
#include "coordinator/http/view/surrogate_view.h"
#include "coordinator/metrics/registry.h"
#include "coordinator/service/studies_service.h"
#include "nlohmann/json.hpp"

namespace sprung::http {

class DashboardRoutes {
 public:
  DashboardRoutes(coordinator::StudiesService* service, ReadinessProbe* readiness,
                  metrics::Registry* registry, std::string web_root);

  HttpResponse Handle(const HttpRequest& request);

  // From now on /api/ answers only requests with a bearer token of `tokens` (401 otherwise),
  // and only about the token owner's studies (docs/security.md). Health, readiness, metrics
  // and the page's static files stay open: they carry no study data.
  void RequireTokens(std::shared_ptr<const security::TokenTable> tokens) {
    tokens_ = std::move(tokens);
  }

 private:
  // `caller`: the authenticated owner, empty when no tokens are required.
  absl::StatusOr<HttpResponse> Api(const HttpRequest& request, const std::string& caller);
  absl::StatusOr<nlohmann::json> StudyJson(const std::string& id);
  absl::StatusOr<nlohmann::json> Bundle(const std::string& id);
  std::optional<v1::ProgressEvent> LiveProgress(const std::string& id);

  // What the routes keep of one study between polls.
  struct Followed {
    absl::Mutex mu;  // one refresh at a time per study
    std::unique_ptr<view::ConvergenceAccumulator> convergence ABSL_GUARDED_BY(mu);
    std::unique_ptr<view::SurrogateAccumulator> surrogate ABSL_GUARDED_BY(mu);
    int64_t after_eval_id ABSL_GUARDED_BY(mu) = -1;
    int64_t evaluations_total ABSL_GUARDED_BY(mu) = 0;
    std::deque<v1::StoredEvaluation> newest ABSL_GUARDED_BY(mu);
    std::map<int64_t, v1::StoredEvaluation> front_rows ABSL_GUARDED_BY(mu);
    v1::ParetoFront front ABSL_GUARDED_BY(mu);
    bool have_front ABSL_GUARDED_BY(mu) = false;
    std::map<int, double> hypervolumes ABSL_GUARDED_BY(mu);
    // The last bundle and what it was built from.
    nlohmann::json bundle ABSL_GUARDED_BY(mu);
    int generation ABSL_GUARDED_BY(mu) = -2;
    int64_t evaluations_done ABSL_GUARDED_BY(mu) = -1;
    int state ABSL_GUARDED_BY(mu) = -1;
    std::chrono::steady_clock::time_point built ABSL_GUARDED_BY(mu){};
  };
  absl::Status Refresh(const v1::Study& study, Followed& f) ABSL_EXCLUSIVE_LOCKS_REQUIRED(f.mu);
  absl::Status RefreshFront(const v1::Study& study,
                            const std::optional<storage::FrontRecord>& record, Followed& f,
                            std::map<int64_t, v1::StoredEvaluation> new_rows)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(f.mu);
  std::shared_ptr<Followed> FollowedStudy(const std::string& id);

  coordinator::StudiesService* service_;
  storage::StudyStore* store_;
  ReadinessProbe* readiness_;
  metrics::Registry* registry_;
  std::string web_root_;

  absl::Mutex mu_;
  std::map<std::string, std::shared_ptr<Followed>> followed_ ABSL_GUARDED_BY(mu_);
  std::shared_ptr<const security::TokenTable> tokens_;
};

}  // namespace sprung::http

#endif  // SPRUNG_COORDINATOR_HTTP_DASHBOARD_ROUTES_H_
