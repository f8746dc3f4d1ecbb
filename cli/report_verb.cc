// sprung report ID --out report.html: one self-contained HTML file with a study's progress,
// convergence plot, surrogate forecasts (bayesian), Pareto front (scatter and parallel
// coordinates), TOPSIS ranking, evaluations and stored analyses, the same views as the
// dashboard (docs/dashboard.md).
// Chart.js, the dashboard script and the data are inlined, so the file opens anywhere,
// offline, and can be handed on.
//
// The data comes from the coordinator's Studies API (--coordinator), or, with --http, from
// its HTTP API's bundle; both include the stored analyses and decisions.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "cli/client/studies_client.h"
#include "cli/progress.h"
#include "cli/verbs.h"
#include "common/security/bearer_tokens.h"
#include "common/status_macros.h"
#include "coordinator/http/view/http_fetch.h"
#include "coordinator/http/view/study_bundle.h"
#include "coordinator/http/view/surrogate_view.h"
#include "coordinator/http/view/web_assets.h"

namespace sprung::cli {
namespace {

// Fronts read for the convergence plot's hypervolume line: at most this many generations
// (evenly spread, the last always), one GetParetoFront call each.
constexpr int kMaxHypervolumeFronts = 60;

struct ReportFlags {
  std::string coordinator;
  std::string http;
  std::string id;
  std::string out;
  std::string web_root;
  int evaluation_rows = 200;
  bool json = false;
  bool quiet = false;
};

absl::StatusOr<nlohmann::json> BundleFromStudiesApi(const ReportFlags& f, Progress& progress) {
  StudiesClient client(f.coordinator);
  view::StudyData data;
  SPRUNG_ASSIGN_OR_RETURN(auto study, client.Get(f.id));
  data.study = std::move(study);
  SPRUNG_ASSIGN_OR_RETURN(auto front, client.Front(f.id));
  data.front = std::move(front);
  const int64_t stored = data.study.evaluations_done();
  SPRUNG_ASSIGN_OR_RETURN(auto evaluations, client.Evaluations(f.id, -1, "", [&](int64_t read) {
    progress.Update("reading evaluations", read, stored, "rows");
  }));
  view::ConvergenceAccumulator convergence(data.study.spec());
  view::SurrogateAccumulator surrogate(data.study.spec());
  for (const auto& e : evaluations) {
    convergence.Add(e);
    surrogate.Add(e);
  }
  data.surrogate = surrogate.ToJson();
  std::map<int, double> hypervolumes;
  const std::vector<int> generations =
      view::HypervolumeSampleGenerations(data.study.generation(), kMaxHypervolumeFronts);
  for (std::size_t i = 0; i < generations.size(); ++i) {
    progress.Update("reading fronts for the convergence plot", static_cast<int64_t>(i),
                    static_cast<int64_t>(generations.size()), "fronts");
    auto front_g = client.Front(f.id, generations[i]);
    if (front_g.ok()) hypervolumes[generations[i]] = front_g->hypervolume();
  }
  data.convergence = convergence.ToJson(hypervolumes);
  data.evaluations_total = static_cast<int64_t>(evaluations.size());
  const size_t shown = std::min(evaluations.size(), static_cast<size_t>(f.evaluation_rows));
  data.newest_evaluations.assign(evaluations.end() - static_cast<std::ptrdiff_t>(shown),
                                 evaluations.end());
  SPRUNG_ASSIGN_OR_RETURN(auto results, client.Results(f.id));
  for (const v1::StoredAnalysis& a : results.analyses()) {
    data.analyses.emplace_back(a.kind(), a.json());
  }
  for (const v1::StoredDecision& d : results.decisions()) {
    data.decisions.push_back({d.method(), d.spec_json(), d.ranking_json()});
  }
  return view::StudyBundle(data);
}

absl::StatusOr<nlohmann::json> BundleFromHttp(const ReportFlags& f) {
  // The same token the gRPC verbs send (SPRUNG_TOKEN_FILE or SPRUNG_TOKEN), for a coordinator
  // that checks them; its HTTP port then listens on loopback only (docs/security.md).
  SPRUNG_ASSIGN_OR_RETURN(auto token, security::ClientTokenFromEnvironment());
  SPRUNG_ASSIGN_OR_RETURN(auto reply,
                          view::HttpGet(f.http, absl::StrCat("/api/studies/", f.id, "/bundle"),
                                        absl::Seconds(60), token));
  nlohmann::json body = nlohmann::json::parse(reply.body, nullptr, false);
  if (body.is_discarded()) {
    return absl::InternalError(absl::StrCat("--http ", f.http, ": the answer is not JSON"));
  }
  if (reply.status != 200) {
    const std::string why = body.contains("error") ? body["error"].get<std::string>() : "";
    return reply.status == 404
               ? absl::NotFoundError(why)
               : absl::UnavailableError(absl::StrCat("HTTP ", reply.status, ": ", why));
  }
  return body;
}

int RunReport(const ReportFlags& f) {
  if (f.id.empty()) return Fail("report", absl::InvalidArgumentError("ID: a study id is required"), kExitUsage);
  if (f.out.empty()) {
    return Fail("report", absl::InvalidArgumentError("--out: the report file is required"),
                kExitUsage);
  }
  const std::string web_root = f.web_root.empty() ? view::DefaultWebRoot() : f.web_root;
  if (absl::Status s = view::CheckWebRoot(web_root); !s.ok()) {
    return Fail("report", absl::Status(s.code(), absl::StrCat("--web-root: ", s.message())),
                f.web_root.empty() ? kExitFailure : kExitUsage);
  }
  Progress progress("report", Progress::ModeFor(f.quiet, f.json), &std::cerr);
  auto bundle = f.http.empty() ? BundleFromStudiesApi(f, progress) : BundleFromHttp(f);
  progress.Finish();
  if (!bundle.ok()) return Fail("report", bundle.status(), kExitFailure);
  (*bundle)["generated_at_ms"] = absl::ToUnixMillis(absl::Now());
  auto html = view::ReportHtml(web_root, *bundle);
  if (!html.ok()) return Fail("report", html.status(), kExitFailure);
  // Write beside the target and rename, so a failed write never leaves half a report.
  const std::string tmp = f.out + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << *html;
    out.close();
    if (!out) {
      std::filesystem::remove(tmp);
      return Fail("report", absl::FailedPreconditionError(absl::StrCat("--out: cannot write ", f.out)),
                  kExitFailure);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, f.out, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    return Fail("report", absl::FailedPreconditionError(absl::StrCat("--out: ", f.out, ": ", ec.message())),
                kExitFailure);
  }
  const auto& front = (*bundle)["front"];
  if (f.json) {
    std::cout << nlohmann::json{{"out", f.out},
                                {"bytes", html->size()},
                                {"study_id", f.id},
                                {"state", (*bundle)["progress"]["state"]},
                                {"front_generation", front["generation"]},
                                {"front_points", front["points"].size()},
                                {"evaluations", (*bundle)["evaluations"]["total"]}}
                     .dump()
              << "\n";
  } else {
    std::cout << "wrote " << f.out << " (" << html->size() / 1024 << " KiB): study " << f.id
              << ", " << (*bundle)["evaluations"]["total"].get<int64_t>() << " evaluations, front of "
              << front["points"].size() << " points\n";
  }
  return kExitOk;
}

}  // namespace

Verb AddReportVerb(CLI::App& app) {
  auto f = std::make_shared<ReportFlags>();
  f->coordinator = EnvOr("SPRUNG_COORDINATOR", "127.0.0.1:7070");
  CLI::App* cmd = app.add_subcommand(
      "report", "a self-contained HTML report of a study: plots and tables, data inlined");
  cmd->add_option("ID", f->id, "the study id")->required();
  cmd->add_option("--out", f->out, "the HTML file to write")->required();
  cmd->add_option("--coordinator", f->coordinator,
                  "coordinator HOST:PORT (env SPRUNG_COORDINATOR; default 127.0.0.1:7070)");
  cmd->add_option("--http", f->http,
                  "read the coordinator's HTTP API at HOST:PORT instead (adds stored analyses "
                  "and decisions)");
  cmd->add_option("--web-root", f->web_root,
                  "the dashboard's built files (default: $SPRUNG_WEB_ROOT, else "
                  "<binary>/../share/sprung/web)");
  cmd->add_option("--evaluation-rows", f->evaluation_rows,
                  "newest evaluations listed in the report (default 200)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--json", f->json, "print what was written as JSON");
  cmd->add_flag("--quiet", f->quiet, "no progress on stderr");
  return {cmd, [f] { return RunReport(*f); }};
}

}  // namespace sprung::cli
