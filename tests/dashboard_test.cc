// The coordinator's HTTP port end to end: a real PostgreSQL, two real workers and the real
// coordinator with --http-listen; /healthz, /readyz, /metrics and the JSON API over HTTP; the
// dashboard loaded in headless Chromium (Debian's chromium) while a study runs; and
// `sprung report` checked for being self-contained and rendered by Chromium from a file.
// Artifacts (a screenshot, the report) are kept in <build>/test-artifacts/.
#include <algorithm>
#include <cctype>
#include <cmath>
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
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "cli/client/proto_file.h"
#include "coordinator/http/view/http_fetch.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "storage/postgres/postgres_study_store.h"
#include "tests/support/binaries.h"
#include "tests/support/child_process.h"
#include "tests/support/reliability/identification_specs.h"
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
        "chromium is not installed (scripts/packages-test.txt lists it; run scripts/bootstrap --tests)");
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

// A number as web/src/dashboard.js's fmt() writes it: integers as they are, below 1e-3 or
// from 1e6 on as toExponential(4) ("1.2345e-4"), else six significant digits without
// trailing zeros.
std::string DashboardNumber(double v) {
  if (v == std::floor(v) && std::abs(v) < 1e15) return absl::StrCat(static_cast<int64_t>(v));
  const double a = std::abs(v);
  if (a < 1e-3 || a >= 1e6) {
    const std::string s = absl::StrFormat("%.4e", v);
    const size_t e = s.find('e');
    const int exponent = std::stoi(s.substr(e + 1));
    return absl::StrCat(s.substr(0, e), "e", exponent < 0 ? "-" : "+", std::abs(exponent));
  }
  return absl::StrFormat("%.6g", v);
}

// `html` without its <script> elements (a report inlines its data and Chart.js there).
std::string WithoutScripts(const std::string& html) {
  std::string out;
  size_t at = 0;
  while (true) {
    const size_t open = html.find("<script", at);
    out += html.substr(at, open == std::string::npos ? std::string::npos : open - at);
    if (open == std::string::npos) break;
    const size_t close = html.find("</script>", open);
    if (close == std::string::npos) break;
    at = close + std::string("</script>").size();
  }
  return out;
}

// The most numbers `text` has in one run separated by commas ("1, 2.5, -3e-4" is 3).
int LongestNumberRun(const std::string& text) {
  const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  const auto in_number = [&](char c) {
    return digit(c) || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
  };
  int longest = 0, run = 0;
  bool after_comma = false;
  size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    const bool starts = (digit(c) || ((c == '-' || c == '.') && i + 1 < text.size() &&
                                      digit(text[i + 1]))) &&
                        (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1])));
    if (!starts) {
      after_comma = false;
      ++i;
      continue;
    }
    size_t j = i;
    while (j < text.size() && in_number(text[j])) ++j;
    run = after_comma ? run + 1 : 1;
    longest = std::max(longest, run);
    size_t k = j;
    while (k < text.size() && text[k] == ' ') ++k;
    after_comma = k < text.size() && text[k] == ',';
    if (after_comma) {
      ++k;
      while (k < text.size() && text[k] == ' ') ++k;
      i = k;
    } else {
      i = j;
    }
  }
  return longest;
}

// From `<tag ... id="element_id"` to the matching `</tag>` (no nesting of the same tag in
// the dashboard's sections and tables); empty when absent.
std::string Element(const std::string& dom, const std::string& tag, const std::string& element_id) {
  const std::regex re(absl::StrCat("<", tag, "[^>]*id=\"", element_id, "\""));
  std::smatch m;
  if (!std::regex_search(dom, m, re)) return "";
  const size_t start = static_cast<size_t>(m.position(0));
  const size_t end = dom.find(absl::StrCat("</", tag, ">"), start);
  return dom.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

// Body rows of a rendered table.
int TableRows(const std::string& table) {
  const size_t body = table.find("<tbody>");
  int rows = 0;
  for (size_t at = table.find("<tr>", body); body != std::string::npos && at != std::string::npos;
       at = table.find("<tr>", at + 1)) {
    ++rows;
  }
  return rows;
}

// Chart.js sizes a canvas it drew into with an inline style; an undrawn one has none.
bool ChartDrawn(const std::string& dom, const std::string& canvas_id) {
  return std::regex_search(dom, std::regex(absl::StrCat("<canvas id=\"", canvas_id,
                                                        "\"[^>]*style=\"[^\"]*width")));
}

// What the identification section of a rendered dashboard or report must show of the stored
// result `r` (the "identification" analysis): every step in the step table with the effect
// it added and its validation error, the final validation error, the final parameters, each
// step's candidates, the three charts drawn, and no series printed as numbers.
void ExpectIdentificationView(const std::string& dom, const nlohmann::json& r,
                              const std::string& where) {
  SCOPED_TRACE(where);
  // The series (hundreds of samples per step) are drawn, not printed; the generic view of
  // any other analysis summarises long arrays.
  EXPECT_LE(LongestNumberRun(WithoutScripts(dom)), 50);
  EXPECT_THAT(Element(dom, "section", "progress"), HasSubstr("objective fit_error (min)"));
  const std::string section = Element(dom, "section", "identification");
  ASSERT_FALSE(section.empty()) << dom.substr(0, 3000);
  EXPECT_EQ(Attribute(dom, "identification", "data-complete"), "yes");
  const std::string steps = Element(section, "table", "ident-steps");
  ASSERT_EQ(TableRows(steps), static_cast<int>(r["steps"].size())) << steps;
  EXPECT_THAT(steps, HasSubstr("<td>bump_stop</td>"));
  for (const auto& step : r["steps"]) {
    EXPECT_THAT(steps, HasSubstr(absl::StrCat("<td>", DashboardNumber(step["validation_error"]), "</td>")));
  }
  const std::string final_validation = DashboardNumber(r["final_validation_error"].get<double>());
  EXPECT_THAT(steps, HasSubstr(absl::StrCat("<td>", final_validation, "</td>")));
  EXPECT_THAT(section, HasSubstr(absl::StrCat("id=\"ident-final-validation\">", final_validation, "<")));
  const std::string parameters = Element(section, "table", "ident-parameters");
  for (const auto& p : r["steps"].back()["parameters"]) {
    EXPECT_THAT(parameters, HasSubstr(absl::StrCat("<td>", p["name"].get<std::string>(), "</td>")));
    EXPECT_THAT(parameters, HasSubstr(absl::StrCat("<td>", DashboardNumber(p["std_error"]), "</td>")));
  }
  EXPECT_THAT(Element(section, "table", "ident-moves"), HasSubstr("<td>ks</td>"));
  for (const auto& c : r["steps"][0]["candidates"]) {
    EXPECT_THAT(section, HasSubstr(absl::StrCat("<td>", c["effect"].get<std::string>(), "</td>")));
  }
  for (const char* canvas : {"ident-overlay", "ident-psd", "ident-restoring"}) {
    EXPECT_TRUE(ChartDrawn(dom, canvas)) << canvas << " was not drawn";
  }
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

// /api/version without its "workers": the coordinator's own build, as /readyz's "build".
nlohmann::json BuildOnly(nlohmann::json version) {
  version.erase("workers");
  return version;
}

// The build that answers, on /api/version, /readyz and /metrics, is the one that
// `sprung-coordinator --version` names.
TEST_F(DashboardTest, TheCoordinatorSaysWhichBuildAnswers) {
  absl::StatusOr<std::string> line = testing::VersionOutput("coordinator/sprung-coordinator");
  ASSERT_TRUE(line.ok()) << line.status();

  auto version = HttpGet(*http_, "/api/version");
  ASSERT_TRUE(version.ok()) << version.status();
  ASSERT_EQ(version->status, 200) << version->body;
  const nlohmann::json v = nlohmann::json::parse(version->body);
  EXPECT_EQ(*line,
            absl::StrCat(v["program"].get<std::string>(), " ", v["version"].get<std::string>(),
                         " (commit ", v["commit"].get<std::string>(), ", ",
                         v["build_type"].get<std::string>(), ")\n"));
  EXPECT_EQ(v["program"], "sprung-coordinator");

  // Both workers, asked by the readiness probe, with what their --version says.
  absl::StatusOr<std::string> worker_line = testing::VersionOutput("worker/sprung-worker");
  ASSERT_TRUE(worker_line.ok()) << worker_line.status();
  const std::string worker_build = worker_line->substr(0, worker_line->find('\n'));
  ASSERT_EQ(v["workers"].size(), 2u) << v;
  for (const auto& w : v["workers"]) EXPECT_EQ(w["build"], worker_build) << w;

  auto ready = HttpGet(*http_, "/readyz");
  ASSERT_TRUE(ready.ok()) << ready.status();
  const nlohmann::json r = nlohmann::json::parse(ready->body);
  EXPECT_EQ(r["build"], BuildOnly(v));
  for (const auto& w : r["workers"]) EXPECT_EQ(w["build"], worker_build) << w;

  auto metrics = HttpGet(*http_, "/metrics");
  ASSERT_TRUE(metrics.ok()) << metrics.status();
  EXPECT_THAT(metrics->body,
              HasSubstr(absl::StrCat("sprung_build_info{build_type=\"",  // labels sorted
                                     v["build_type"].get<std::string>(), "\",commit=\"",
                                     v["commit"].get<std::string>(), "\",version=\"",
                                     v["version"].get<std::string>(), "\"} 1\n")));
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
  // The header says which coordinator and worker builds answer.
  absl::StatusOr<std::string> coordinator = testing::VersionOutput("coordinator/sprung-coordinator");
  absl::StatusOr<std::string> worker = testing::VersionOutput("worker/sprung-worker");
  ASSERT_TRUE(coordinator.ok() && worker.ok());
  EXPECT_THAT(Element(*dom, "span", "build"),
              HasSubstr(absl::StrCat(coordinator->substr(0, coordinator->find('\n')),
                                     "; workers: ", worker->substr(0, worker->find('\n')))));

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

TEST_F(DashboardTest, AnIdentificationStudyShowsItsStepsChartsAndParametersNotItsSeries) {
  v1::StudySpec spec;
  spec.set_name("bump stop on the dashboard");
  *spec.mutable_algorithm()->mutable_identification() = testing::BumpStopIdentificationSpec();
  auto study = cluster_->client().Create(spec);
  ASSERT_TRUE(study.ok()) << study.status();
  auto done = testing::WaitUntilFinished(cluster_->client(), study->id(), absl::Minutes(3));
  ASSERT_TRUE(done.ok()) << done.status();
  ASSERT_EQ(done->state(), v1::COMPLETED) << done->message();

  // The stored result, as the API gives it.
  auto results = cluster_->client().Results(study->id());
  ASSERT_TRUE(results.ok()) << results.status();
  nlohmann::json result, first_step;
  for (const v1::StoredAnalysis& a : results->analyses()) {
    if (a.kind() == "identification") result = nlohmann::json::parse(a.json());
    if (a.kind() == "identification_step" && first_step.is_null()) {
      first_step = nlohmann::json::parse(a.json());
    }
  }
  ASSERT_TRUE(result.is_object());
  ASSERT_EQ(result["effects"], nlohmann::json::array({"bump_stop"}));
  ASSERT_EQ(result["steps"].size(), 2u);
  ASSERT_GT(result["steps"][0]["diagnosis"]["measured"].size(), 50u);  // series worth hiding
  std::cout << "identification " << study->id() << ": " << done->evaluations_done()
            << " evaluations, validation error " << result["initial_validation_error"] << " -> "
            << result["final_validation_error"] << "\n";

  const std::string url = absl::StrCat("http://", *http_, "/#/study/", study->id());
  auto dom = Chromium(url, "--dump-dom", 3000);
  ASSERT_TRUE(dom.ok()) << dom.status();
  ExpectIdentificationView(*dom, result, "dashboard");
  EXPECT_EQ(Attribute(*dom, "progress", "data-state"), "completed");
  auto front = cluster_->client().Front(study->id());
  ASSERT_TRUE(front.ok()) << front.status();
  ASSERT_EQ(front->points_size(), 1);
  EXPECT_EQ(FrontIdsInDom(*dom), std::set<int64_t>{front->points(0).eval_id()});
  const std::string shot = ArtifactDir() + "/dashboard-identification.png";
  fs::remove(shot);
  auto screenshot = Chromium(url, "--screenshot=" + shot, 3000);
  ASSERT_TRUE(screenshot.ok()) << screenshot.status();
  EXPECT_GT(fs::file_size(shot), 20000u);
  std::cout << "identification screenshot: " << shot << "\n";

  const std::string out = ArtifactDir() + "/report-identification.html";
  fs::remove(out);
  auto run = testing::RunSprung({"report", study->id(), "--out", out, "--coordinator",
                                 cluster_->coordinator()->address(), "--http", *http_});
  ASSERT_TRUE(run.ok()) << run.status();
  ASSERT_TRUE(run->exit.success()) << run->stderr_text;
  auto report = Chromium("file://" + out, "--dump-dom", 3000);
  ASSERT_TRUE(report.ok()) << report.status();
  ExpectIdentificationView(*report, result, "report");
  // Over gRPC alone (GetStudyResults brings the analyses) the report is the same.
  const std::string grpc_out = ArtifactDir() + "/report-identification-grpc.html";
  fs::remove(grpc_out);
  auto grpc_run = testing::RunSprung(
      {"report", study->id(), "--out", grpc_out, "--coordinator", cluster_->coordinator()->address()});
  ASSERT_TRUE(grpc_run.ok()) << grpc_run.status();
  ASSERT_TRUE(grpc_run->exit.success()) << grpc_run->stderr_text;
  auto grpc_report = Chromium("file://" + grpc_out, "--dump-dom", 3000);
  ASSERT_TRUE(grpc_report.ok()) << grpc_report.status();
  ExpectIdentificationView(*grpc_report, result, "report over gRPC");

  // While a study runs only its steps so far are stored: the step table shows them, without
  // charts (they need the final result's series). A second study, cancelled at its start,
  // given the first step exactly as the runner stored it, is such a state, frozen.
  auto partial = cluster_->client().Create(spec);
  ASSERT_TRUE(partial.ok()) << partial.status();
  ASSERT_TRUE(cluster_->client().Cancel(partial->id()).ok());
  ASSERT_TRUE(testing::WaitUntilFinished(cluster_->client(), partial->id(), absl::Seconds(30)).ok());
  auto store = storage::PostgresStudyStore::Connect(cluster_->db(), {});
  ASSERT_TRUE(store.ok()) << store.status();
  ASSERT_TRUE((*store)->SaveAnalysis(partial->id(), "identification_step", first_step.dump()).ok());
  auto partial_dom = Chromium(absl::StrCat("http://", *http_, "/#/study/", partial->id()),
                              "--dump-dom", 3000);
  ASSERT_TRUE(partial_dom.ok()) << partial_dom.status();
  EXPECT_EQ(Attribute(*partial_dom, "identification", "data-complete"), "no");
  const std::string partial_steps = Element(*partial_dom, "table", "ident-steps");
  EXPECT_GE(TableRows(partial_steps), 1);
  EXPECT_THAT(partial_steps, HasSubstr(absl::StrCat(
                                 "<td>", DashboardNumber(first_step["validation_error"]), "</td>")));
  EXPECT_THAT(Element(*partial_dom, "table", "ident-parameters"), HasSubstr("<td>cs</td>"));
  EXPECT_EQ(partial_dom->find("id=\"ident-overlay\""), std::string::npos);
  EXPECT_LE(LongestNumberRun(*partial_dom), 50);
}

// A bayesian study stores the model's forecast with every point it chose; the dashboard and
// both kinds of report show them beside the results. The second objective is maximised and
// normalised by the nominal design, so a forecast left in the algorithm's space (negative, of
// order 1) would show: tyre force RMS is hundreds of newtons.
TEST_F(DashboardTest, ABayesianStudyShowsEachForecastBesideItsResult) {
  v1::StudySpec spec;
  auto src = testing::SourceDir();
  ASSERT_TRUE(src.ok()) << src.status();
  ASSERT_TRUE(cli::ReadMessageFile(*src + "/examples/quarter-car-bayesian.yaml", &spec).ok());
  spec.mutable_algorithm()->mutable_bayesian()->set_evaluations(20);
  v1::Objective* grip = spec.add_objectives();
  *grip = spec.objectives(0);
  grip->set_name("tyre_load");
  grip->mutable_metric()->set_output("tyre_force");
  grip->set_sense(v1::Objective::MAXIMIZE);
  grip->set_normalize_by_nominal(true);
  auto study = cluster_->client().Create(spec);
  ASSERT_TRUE(study.ok()) << study.status();
  auto done = testing::WaitUntilFinished(cluster_->client(), study->id(), absl::Minutes(3));
  ASSERT_TRUE(done.ok()) << done.status();
  ASSERT_EQ(done->state(), v1::COMPLETED) << done->message();

  // Stored: every point after the 5-point Latin hypercube has a forecast of both objectives.
  auto evaluations = cluster_->client().Evaluations(study->id());
  ASSERT_TRUE(evaluations.ok()) << evaluations.status();
  ASSERT_EQ(evaluations->size(), 20u);
  std::map<int64_t, v1::StoredEvaluation> forecast;
  for (const v1::StoredEvaluation& e : *evaluations) {
    if (!e.has_prediction()) {
      EXPECT_EQ(e.generation(), 0) << e.eval_id();
      continue;
    }
    ASSERT_EQ(e.prediction().mean_size(), 2);
    ASSERT_EQ(e.prediction().sd_size(), 2);
    EXPECT_GT(e.prediction().mean(1), 100.0) << "tyre force forecast in N, eval " << e.eval_id();
    EXPECT_GE(e.prediction().sd(0), 0.0);
    forecast[e.eval_id()] = e;
  }
  ASSERT_EQ(forecast.size(), 15u);

  // The API's surrogate view is those forecasts, each beside its result.
  auto reply = HttpGet(*http_, absl::StrCat("/api/studies/", study->id(), "/surrogate"));
  ASSERT_TRUE(reply.ok()) << reply.status();
  ASSERT_EQ(reply->status, 200) << reply->body;
  const nlohmann::json surrogate = nlohmann::json::parse(reply->body)["surrogate"];
  ASSERT_EQ(surrogate["points"].size(), forecast.size());
  for (const auto& point : surrogate["points"]) {
    const v1::StoredEvaluation& e = forecast.at(point["eval_id"].get<int64_t>());
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(point["mean"][j].get<double>(), e.prediction().mean(j));
      EXPECT_EQ(point["sd"][j].get<double>(), e.prediction().sd(j));
      if (e.status() == "ok") {
        EXPECT_EQ(point["observed"][j].get<double>(), e.objectives(j));
      }
    }
  }
  ASSERT_EQ(surrogate["calibration"].size(), 2u);
  EXPECT_EQ(surrogate["calibration"][1]["name"], "tyre_load");
  const int within = surrogate["calibration"][0]["within_95"].get<int>();
  std::cout << "surrogate: " << within << " of " << surrogate["calibration"][0]["forecasts"]
            << " comfort results within the 95 % interval\n";

  // The dashboard, a report over HTTP and one over gRPC all draw it.
  const auto expect_view = [&](const std::string& dom, const std::string& where) {
    SCOPED_TRACE(where);
    EXPECT_EQ(Attribute(dom, "surrogate", "data-forecasts"), "15") << dom.substr(0, 3000);
    const std::string table = Element(dom, "table", "surrogate-calibration");
    EXPECT_EQ(TableRows(table), 2) << table;
    EXPECT_THAT(table, HasSubstr(absl::StrCat("<td>", within, "</td>")));
    EXPECT_TRUE(ChartDrawn(dom, "surrogate-chart-0"));
    EXPECT_TRUE(ChartDrawn(dom, "surrogate-chart-1"));
  };
  const std::string url = absl::StrCat("http://", *http_, "/#/study/", study->id());
  auto dom = Chromium(url, "--dump-dom", 3000);
  ASSERT_TRUE(dom.ok()) << dom.status();
  expect_view(*dom, "dashboard");
  const std::string shot = ArtifactDir() + "/dashboard-bayesian.png";
  fs::remove(shot);
  ASSERT_TRUE(Chromium(url, "--screenshot=" + shot, 3000).ok());
  std::cout << "bayesian screenshot: " << shot << "\n";
  for (const bool over_http : {true, false}) {
    const std::string out =
        ArtifactDir() + (over_http ? "/report-bayesian.html" : "/report-bayesian-grpc.html");
    fs::remove(out);
    std::vector<std::string> args = {"report", study->id(), "--out", out, "--coordinator",
                                     cluster_->coordinator()->address()};
    if (over_http) args.insert(args.end(), {"--http", *http_});
    auto run = testing::RunSprung(args);
    ASSERT_TRUE(run.ok()) << run.status();
    ASSERT_TRUE(run->exit.success()) << run->stderr_text;
    auto report = Chromium("file://" + out, "--dump-dom", 3000);
    ASSERT_TRUE(report.ok()) << report.status();
    expect_view(*report, over_http ? "report over HTTP" : "report over gRPC");
  }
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
