// The coordinator's HTTP port end to end: a real PostgreSQL, two real workers and the real
// coordinator with --http-listen; /healthz, /readyz, /metrics and the JSON API over HTTP; the
// dashboard loaded in headless Chromium (Debian's chromium) while a study runs; and
// `sprung report` checked for being self-contained and rendered by Chromium from a file.
// Artifacts (a screenshot, the report) are kept in <build>/test-artifacts/.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "cli/client/proto_file.h"
#include "coordinator/http/view/http_fetch.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "storage/postgres/postgres_study_store.h"
#include "tests/support/binaries.h"
#include "tests/support/child_process.h"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/study_cluster.h"
#include "tests/support/sprung_cli.h"

namespace sprung {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::StudyCluster;
using view::HttpGet;

constexpr char kChromium[] = "/usr/bin/chromium";

v1::StudySpec Zdt1(int population, int generations, int batch) {
  v1::StudySpec spec;
  auto src = testing::SourceDir();
  EXPECT_TRUE(src.ok());
  EXPECT_TRUE(cli::ReadMessageFile(*src + "/examples/zdt1-nsga2.yaml", &spec).ok());
  spec.mutable_algorithm()->mutable_nsga2()->set_population_size(population);
  spec.mutable_algorithm()->mutable_nsga2()->set_generations(generations);
  spec.set_batch_size(batch);
  return spec;
}

std::string ArtifactDir() {
  auto build = testing::BuildDir();
  const std::string dir = (build.ok() ? *build : fs::temp_directory_path().string()) +
                          "/test-artifacts";
  fs::create_directories(dir);
  return dir;
}

// Headless Chromium on `url`; `mode` is "--dump-dom" or "--screenshot=PATH". Its own profile
// directory, so runs never share state. The page gets `budget_ms` of virtual time, enough
// for several polls of the API.
absl::StatusOr<std::string> Chromium(const std::string& url, const std::string& mode,
                                     int budget_ms = 6000) {
  if (!fs::exists(kChromium)) {
    return absl::FailedPreconditionError(
        "chromium is not installed (scripts/packages.txt lists it; run scripts/bootstrap)");
  }
  const std::string profile = absl::StrCat(ArtifactDir(), "/chromium-profile-", ::getpid());
  testing::ChildProcessOptions options;
  options.binary = kChromium;
  options.args = {"--headless", "--disable-gpu", "--no-sandbox", "--no-first-run",
                  "--disable-dev-shm-usage", "--hide-scrollbars",
                  absl::StrCat("--user-data-dir=", profile), "--window-size=1400,2400",
                  absl::StrCat("--virtual-time-budget=", budget_ms), mode, url};
  auto run = testing::RunCommand(options, absl::Seconds(90));
  fs::remove_all(profile);
  if (!run.ok()) return run.status();
  if (!run->exit.success()) {
    return absl::InternalError(absl::StrCat("chromium ", run->exit.ToString(), ": ",
                                            run->stderr_text.substr(0, 2000)));
  }
  return run->stdout_text;
}

// The value of one sample line "name{labels} value" in a /metrics text; -1 when absent.
double Sample(const std::string& text, const std::string& series) {
  for (absl::string_view line : absl::StrSplit(text, '\n')) {
    if (absl::StartsWith(line, series + " ")) {
      double v = 0;
      if (absl::SimpleAtod(line.substr(series.size() + 1), &v)) return v;
    }
  }
  return -1;
}

// The eval ids in a rendered dashboard's or report's front table.
std::set<int64_t> FrontIdsInDom(const std::string& dom) {
  std::set<int64_t> ids;
  const size_t start = dom.find("<section id=\"front\"");
  const size_t end = dom.find("</section>", start);
  if (start == std::string::npos) return ids;
  const std::string front = dom.substr(start, end - start);
  const std::regex re(R"(<span class="eval-id">(\d+)</span>)");
  for (auto it = std::sregex_iterator(front.begin(), front.end(), re); it != std::sregex_iterator();
       ++it) {
    ids.insert(std::stoll((*it)[1]));
  }
  return ids;
}

std::string Attribute(const std::string& dom, const std::string& element_id,
                      const std::string& attribute) {
  const std::regex re(absl::StrCat("id=\"", element_id, "\"[^>]*", attribute, "=\"([^\"]*)\""));
  std::smatch m;
  return std::regex_search(dom, m, re) ? m[1].str() : "";
}

class DashboardTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto cluster = StudyCluster::Start({.workers = 2,
                                        .coordinator_args = {"--http-listen", "127.0.0.1:0",
                                                             "--worker-backoff-max", "0.5"}});
    ASSERT_TRUE(cluster.ok()) << cluster.status();
    cluster_ = cluster->release();
    auto line = cluster_->coordinator()->process().WaitForLine(R"(http on (\S+))",
                                                               absl::Seconds(10));
    ASSERT_TRUE(line.ok()) << line.status();
    http_ = new std::string((*line)[1]);
  }
  static void TearDownTestSuite() {
    delete cluster_;
    delete http_;
    cluster_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(cluster_, nullptr) << "the cluster did not start"; }

  // A small ZDT1 study (6 generations of 20: 120 evaluations) run to completion; its record.
  static absl::StatusOr<v1::Study> CompletedStudy() {
    auto study = cluster_->client().Create(Zdt1(20, 6, 5));
    if (!study.ok()) return study.status();
    auto done = testing::WaitUntilFinished(cluster_->client(), study->id(), absl::Seconds(60));
    if (!done.ok()) return done.status();
    if (done->state() != v1::COMPLETED) {
      return absl::InternalError(absl::StrCat("study ended ", done->state(), ": ", done->message()));
    }
    return done;
  }

  // /readyz polled until it answers `status` (for 10 s at most; its probe caches for 1 s);
  // the last answer.
  static absl::StatusOr<view::HttpReply> ReadyzOnceItAnswers(int status) {
    absl::StatusOr<view::HttpReply> reply = absl::DeadlineExceededError("no answer");
    for (int i = 0; i < 50; ++i) {
      reply = HttpGet(*http_, "/readyz");
      if (!reply.ok() || reply->status == status) return reply;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return reply;
  }

  // ctest runs every test in a process of its own, so each gets a fresh cluster.
  static StudyCluster* cluster_;
  static std::string* http_;
};
StudyCluster* DashboardTest::cluster_ = nullptr;
std::string* DashboardTest::http_ = nullptr;

TEST_F(DashboardTest, MetricsMoveByTheEvaluationsTheStudyRanAndHistogramsAreWellFormed) {
  auto before = HttpGet(*http_, "/metrics");
  ASSERT_TRUE(before.ok()) << before.status();
  ASSERT_EQ(before->status, 200);
  EXPECT_THAT(before->content_type, HasSubstr("text/plain; version=0.0.4"));
  const double ok0 = std::max(0.0, Sample(before->body, "sprung_evaluations_total{status=\"ok\"}"));
  const double calls0 = std::max(0.0, Sample(before->body, "sprung_worker_calls_total"));

  auto done = CompletedStudy();
  ASSERT_TRUE(done.ok()) << done.status();
  const v1::Study* study = &*done;

  auto after = HttpGet(*http_, "/metrics");
  ASSERT_TRUE(after.ok()) << after.status();
  const std::string& text = after->body;
  const double ok1 = Sample(text, "sprung_evaluations_total{status=\"ok\"}");
  const double failed1 = Sample(text, "sprung_evaluations_total{status=\"failed\"}");
  EXPECT_EQ(ok1 - ok0, static_cast<double>(done->evaluations_done() - done->evaluations_failed()));
  EXPECT_EQ(failed1, static_cast<double>(done->evaluations_failed()));
  std::cout << "study " << study->id() << ": " << done->evaluations_done()
            << " evaluations; sprung_evaluations_total{ok} " << ok0 << " -> " << ok1
            << "; worker calls " << calls0 << " -> " << Sample(text, "sprung_worker_calls_total")
            << "\n";
  // Each worker call carries at most batch_size candidates.
  EXPECT_GE(Sample(text, "sprung_worker_calls_total") - calls0,
            static_cast<double>((done->evaluations_done() + 4) / 5));
  EXPECT_GE(Sample(text, "sprung_studies{state=\"completed\"}"), 1.0);
  EXPECT_EQ(Sample(text, "sprung_dispatch_batches_in_flight"), 0.0);
  EXPECT_EQ(Sample(text, "sprung_worker_targets{state=\"configured\"}"), 2.0);
  EXPECT_GE(Sample(text, "sprung_db_write_seconds_count{op=\"commit_generation\"}"),
            static_cast<double>(done->generation() + 1));

  // Exposition format: every sample line is `name{labels} value`, every family has HELP and
  // TYPE before its samples, and every histogram's buckets are cumulative with le ascending
  // and +Inf equal to _count.
  const std::regex sample_re(R"(^([a-zA-Z_:][a-zA-Z0-9_:]*)(\{[^}]*\})? (\S+)$)");
  std::set<std::string> typed;
  std::map<std::string, std::string> types;
  std::map<std::string, std::vector<std::pair<double, double>>> buckets;  // series -> (le, n)
  std::map<std::string, double> counts;
  for (absl::string_view raw : absl::StrSplit(text, '\n', absl::SkipEmpty())) {
    const std::string line(raw);
    if (absl::StartsWith(line, "# HELP ")) continue;
    if (absl::StartsWith(line, "# TYPE ")) {
      std::vector<std::string> parts = absl::StrSplit(line, ' ');
      ASSERT_EQ(parts.size(), 4u) << line;
      types[parts[2]] = parts[3];
      continue;
    }
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, sample_re)) << "malformed sample line: " << line;
    std::string family = m[1];
    for (const char* suffix : {"_bucket", "_sum", "_count"}) {
      const std::string base = family.substr(0, family.size() - std::string(suffix).size());
      if (absl::EndsWith(family, suffix) && types.count(base) && types[base] == "histogram") {
        family = base;
      }
    }
    ASSERT_TRUE(types.count(family)) << "no # TYPE before " << line;
    double value = 0;
    ASSERT_TRUE(m[3] == "+Inf" || absl::SimpleAtod(m[3].str(), &value)) << line;
    if (types[family] != "histogram") continue;
    std::string labels = m[2];
    if (absl::EndsWith(m[1].str(), "_bucket")) {
      std::smatch le;
      ASSERT_TRUE(std::regex_search(labels, le, std::regex(R"(le="([^"]+)\")"))) << line;
      const double bound =
          le[1] == "+Inf" ? std::numeric_limits<double>::infinity() : std::stod(le[1]);
      const std::string series = family + std::regex_replace(labels, std::regex(R"(,?le="[^"]+")"), "");
      buckets[series].emplace_back(bound, value);
    } else if (absl::EndsWith(m[1].str(), "_count")) {
      counts[family + labels] = value;
    }
  }
  EXPECT_EQ(types["sprung_worker_call_seconds"], "histogram");
  EXPECT_EQ(types["sprung_db_write_seconds"], "histogram");
  EXPECT_EQ(types["sprung_evaluations_total"], "counter");
  ASSERT_FALSE(buckets.empty());
  for (const auto& [series, b] : buckets) {
    for (size_t i = 1; i < b.size(); ++i) {
      EXPECT_LT(b[i - 1].first, b[i].first) << series;
      EXPECT_LE(b[i - 1].second, b[i].second) << series << " is not cumulative";
    }
    EXPECT_TRUE(std::isinf(b.back().first)) << series << " has no +Inf bucket";
    // "{a="x"}" -> the _count series' labels; "{}" for none.
    std::string key = series;
    key = std::regex_replace(key, std::regex(R"(\{\})"), "");
    EXPECT_EQ(b.back().second, counts[key]) << series << ": +Inf bucket != _count";
  }
  EXPECT_GT(counts["sprung_worker_call_seconds{outcome=\"ok\"}"], 0.0);
}

TEST_F(DashboardTest, HealthzIsUpAndReadyzNeedsTheDatabaseAndAWorker) {
  auto health = HttpGet(*http_, "/healthz");
  ASSERT_TRUE(health.ok()) << health.status();
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(health->body, "ok\n");

  auto ready = HttpGet(*http_, "/readyz");
  ASSERT_TRUE(ready.ok()) << ready.status();
  EXPECT_EQ(ready->status, 200) << ready->body;
  nlohmann::json r = nlohmann::json::parse(ready->body);
  EXPECT_TRUE(r["ready"].get<bool>());
  EXPECT_TRUE(r["database"]["ok"].get<bool>());
  ASSERT_EQ(r["workers"].size(), 2u);

  // Without workers: not ready (the probe caches for 1 s, so poll).
  ASSERT_TRUE(cluster_->KillWorker(0).ok());
  ASSERT_TRUE(cluster_->KillWorker(1).ok());
  auto not_ready = ReadyzOnceItAnswers(503);
  ASSERT_TRUE(not_ready.ok()) << not_ready.status();
  EXPECT_EQ(not_ready->status, 503) << not_ready->body;
  r = nlohmann::json::parse(not_ready->body);
  EXPECT_FALSE(r["ready"].get<bool>());
  EXPECT_TRUE(r["database"]["ok"].get<bool>());  // only the workers are missing
  for (const auto& w : r["workers"]) EXPECT_FALSE(w["connected"].get<bool>()) << w;
  // /healthz stays up: the process is fine, it just cannot do work.
  EXPECT_EQ(HttpGet(*http_, "/healthz")->status, 200);

  // One worker back: ready again.
  ASSERT_TRUE(cluster_->StartWorker(0).ok());
  auto ready_again = ReadyzOnceItAnswers(200);
  ASSERT_TRUE(ready_again.ok()) << ready_again.status();
  EXPECT_EQ(ready_again->status, 200) << ready_again->body;
  ASSERT_TRUE(cluster_->StartWorker(1).ok());
}

TEST_F(DashboardTest, ApiAnswersErrorsAsJsonNamingWhatWasWrong) {
  auto missing = HttpGet(*http_, "/api/studies/no-such-study");
  ASSERT_TRUE(missing.ok());
  EXPECT_EQ(missing->status, 404);
  EXPECT_TRUE(nlohmann::json::parse(missing->body).contains("error"));
  auto done = CompletedStudy();
  ASSERT_TRUE(done.ok()) << done.status();
  const std::string completed_study = done->id();
  auto bad = HttpGet(*http_, "/api/studies/" + completed_study + "/evaluations?limit=lots");
  ASSERT_TRUE(bad.ok());
  EXPECT_EQ(bad->status, 400);
  EXPECT_THAT(nlohmann::json::parse(bad->body)["error"].get<std::string>(), HasSubstr("limit"));
  auto post = view::HttpRequest(*http_, "POST", "/api/studies");
  ASSERT_TRUE(post.ok());
  EXPECT_EQ(post->status, 405);
  EXPECT_EQ(post->headers["allow"], "GET, HEAD");
  auto page = HttpGet(*http_, "/api/studies/" + completed_study + "/evaluations?limit=7");
  ASSERT_TRUE(page.ok());
  EXPECT_EQ(nlohmann::json::parse(page->body)["evaluations"].size(), 7u);
}

TEST_F(DashboardTest, ChromiumShowsTheRunningStudysProgressAndFront) {
  // Long enough to be running while Chromium looks (it is cancelled afterwards).
  const v1::StudySpec spec = Zdt1(20, 100000, 2);
  auto study = cluster_->client().Create(spec);
  ASSERT_TRUE(study.ok()) << study.status();
  ASSERT_TRUE(testing::WaitForGeneration(cluster_->client(), study->id(), 3, absl::Seconds(60)).ok());

  const std::string url = absl::StrCat("http://", *http_, "/#/study/", study->id());
  auto dom = Chromium(url, "--dump-dom");
  ASSERT_TRUE(dom.ok()) << dom.status();
  auto now = cluster_->client().Get(study->id());
  ASSERT_TRUE(now.ok());

  EXPECT_EQ(Attribute(*dom, "study-title", "data-study-id"), study->id());
  EXPECT_EQ(Attribute(*dom, "progress", "data-state"), "running") << dom->substr(0, 3000);
  int64_t shown_done = -1;
  ASSERT_TRUE(absl::SimpleAtoi(Attribute(*dom, "progress", "data-evaluations-done"), &shown_done));
  EXPECT_GT(shown_done, 0);
  EXPECT_LE(shown_done, now->evaluations_done());
  EXPECT_THAT(*dom, HasSubstr(absl::StrCat(" / ", study->evaluations_total(), " evaluations")));

  // The front the page drew is exactly the stored front of the generation it names.
  int generation = -1;
  ASSERT_TRUE(absl::SimpleAtoi(Attribute(*dom, "front", "data-generation"), &generation));
  ASSERT_GE(generation, 0);
  auto front = cluster_->client().Front(study->id(), generation);
  ASSERT_TRUE(front.ok()) << front.status();
  std::set<int64_t> stored;
  for (const auto& p : front->points()) stored.insert(p.eval_id());
  EXPECT_FALSE(stored.empty());
  EXPECT_EQ(FrontIdsInDom(*dom), stored);
  // The charts were drawn (Chart.js replaces nothing in the DOM, but sizes its canvases).
  EXPECT_THAT(*dom, HasSubstr("id=\"front-scatter\""));
  EXPECT_THAT(*dom, HasSubstr("TOPSIS ranking of the front"));

  const std::string shot = ArtifactDir() + "/dashboard.png";
  fs::remove(shot);
  auto screenshot = Chromium(url, "--screenshot=" + shot);
  ASSERT_TRUE(screenshot.ok()) << screenshot.status();
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_GT(fs::file_size(shot), 20000u);  // a blank page is a few kB
  std::cout << "dashboard screenshot: " << shot << " (" << fs::file_size(shot) << " bytes)\n";

  ASSERT_TRUE(cluster_->client().Cancel(study->id()).ok());
  ASSERT_TRUE(testing::WaitUntilFinished(cluster_->client(), study->id(), absl::Seconds(30)).ok());
}

TEST_F(DashboardTest, ReportIsSelfContainedAndCarriesTheStudysFigures) {
  auto done = CompletedStudy();
  ASSERT_TRUE(done.ok()) << done.status();
  const std::string completed_study = done->id();
  // A stored analysis of a kind the dashboard does not know, read straight from the
  // database, so the --http report must render it generically.
  auto store = storage::PostgresStudyStore::Connect(cluster_->db(), {});
  ASSERT_TRUE(store.ok()) << store.status();
  ASSERT_TRUE((*store)
                  ->SaveAnalysis(completed_study, "identification",
                                 R"({"steps": [{"step": 1, "parameter": "k_s", "value": 21873.5}]})")
                  .ok());

  const std::string out = ArtifactDir() + "/report.html";
  fs::remove(out);
  auto run = testing::RunSprung({"report", completed_study, "--out", out, "--coordinator",
                                 cluster_->coordinator()->address(), "--http", *http_, "--json"});
  ASSERT_TRUE(run.ok()) << run.status();
  ASSERT_TRUE(run->exit.success()) << run->stderr_text;
  std::cout << "report: " << out << "\n";
  std::ifstream in(out);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string html = buffer.str();

  // Self-contained: nothing is fetched from anywhere.
  for (const char* external : {"<script src", "<link", "src=\"http", "href=\"http", "url(http",
                               "@import", "src=\"//", "href=\"//"}) {
    EXPECT_EQ(html.find(external), std::string::npos) << "the report references " << external;
  }
  EXPECT_THAT(html, HasSubstr("Chart.js"));  // the library is inlined (its banner)

  // The inlined data are the study's figures.
  const std::string marker = "window.SPRUNG_REPORT = ";
  const size_t at = html.find(marker);
  ASSERT_NE(at, std::string::npos);
  const size_t end = html.find(";\n</script>", at);
  nlohmann::json bundle = nlohmann::json::parse(html.substr(at + marker.size(), end - at - marker.size()));
  auto study = cluster_->client().Get(completed_study);
  auto front = cluster_->client().Front(completed_study);
  ASSERT_TRUE(study.ok() && front.ok());
  EXPECT_EQ(bundle["evaluations"]["total"].get<int64_t>(), study->evaluations_done());
  EXPECT_EQ(bundle["front"]["points"].size(), static_cast<size_t>(front->points_size()));
  EXPECT_DOUBLE_EQ(bundle["front"]["hypervolume"].get<double>(), front->hypervolume());
  EXPECT_EQ(bundle["convergence"].size(), static_cast<size_t>(study->generation() + 1));
  EXPECT_EQ(bundle["topsis"]["order"].size(), static_cast<size_t>(front->points_size()));
  ASSERT_EQ(bundle["analyses"].size(), 1u);
  EXPECT_EQ(bundle["analyses"][0]["kind"], "identification");

  // Chromium renders it from the file alone: the front table and the analysis are there.
  auto dom = Chromium("file://" + out, "--dump-dom", 3000);
  ASSERT_TRUE(dom.ok()) << dom.status();
  std::set<int64_t> stored;
  for (const auto& p : front->points()) stored.insert(p.eval_id());
  EXPECT_EQ(FrontIdsInDom(*dom), stored);
  EXPECT_THAT(*dom, HasSubstr("21873.5"));
  EXPECT_THAT(*dom, HasSubstr("k_s"));
  nlohmann::json printed = nlohmann::json::parse(run->stdout_text);
  EXPECT_EQ(printed["front_points"].get<size_t>(), stored.size());
}

TEST_F(DashboardTest, ReportRefusesAnUnknownStudyAndWritesNothing) {
  const std::string out = ArtifactDir() + "/no-report.html";
  fs::remove(out);
  auto run = testing::RunSprung({"report", "no-such-study", "--out", out, "--coordinator",
                                 cluster_->coordinator()->address()});
  ASSERT_TRUE(run.ok()) << run.status();
  EXPECT_EQ(run->exit.code, 1);
  EXPECT_THAT(run->stderr_text, HasSubstr("no-such-study"));
  EXPECT_FALSE(fs::exists(out));
  auto usage = testing::RunSprung({"report", "x"});
  ASSERT_TRUE(usage.ok());
  EXPECT_EQ(usage->exit.code, 2);
  EXPECT_THAT(usage->stderr_text, HasSubstr("--out"));
}

// Needs no cluster: the flag is checked before the database is contacted.
TEST(CoordinatorHttpFlags, AMalformedHttpListenIsAUsageErrorNamingTheFlag) {
  auto binary = testing::BuiltBinary("coordinator/sprung-coordinator");
  ASSERT_TRUE(binary.ok()) << binary.status();
  for (const char* bad : {"8080", "127.0.0.1:http", "127.0.0.1:70000"}) {
    testing::ChildProcessOptions options;
    options.binary = *binary;
    options.args = {"--db", "host=127.0.0.1 port=1", "--workers", "127.0.0.1:1",
                    "--http-listen", bad};
    auto run = testing::RunCommand(options, absl::Seconds(30));
    ASSERT_TRUE(run.ok()) << run.status();
    EXPECT_EQ(run->exit.code, 2) << bad << ": " << run->stderr_text;
    EXPECT_THAT(run->stderr_text, HasSubstr("--http-listen")) << bad;
  }
}

}  // namespace
}  // namespace sprung
