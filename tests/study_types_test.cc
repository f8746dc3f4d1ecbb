// The study types of issue 5 end to end on a real cluster (tests/support/reliability): its own
// PostgreSQL, two sprung-worker processes and the sprung-coordinator, driven through the
// `sprung` CLI where a user would and over gRPC otherwise. Each result is checked against a
// computation of its own on what the database stored: normalised objectives and fitness of
// the weighting table, least squares for the DOE effects, TOPSIS closeness by hand.
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "google/protobuf/util/json_util.h"
#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/reliability/study_checks.h"
#include "tests/support/reliability/shared_cluster.h"
#include "tests/support/reliability/study_cluster.h"
#include "tests/support/sprung_cli.h"

namespace sprung {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using testing::StudyCluster;

const auto* const kCluster = ::testing::AddGlobalTestEnvironment(new testing::SharedCluster);

StudyCluster* Cluster() { return testing::SharedCluster::Get(); }

std::string WriteSpec(const std::string& name, const json& spec) {
  const std::string path = ::testing::TempDir() + name + ".json";
  std::ofstream(path) << spec.dump(2);
  return path;
}

// `sprung ARGS --coordinator ADDRESS`; the output as JSON when asked.
testing::CommandResult Cli(std::vector<std::string> args) {
  args.push_back("--coordinator");
  args.push_back(Cluster()->coordinator()->address());
  auto r = testing::RunSprung(args, absl::Minutes(2));
  EXPECT_TRUE(r.ok()) << r.status();
  return r.ok() ? *r : testing::CommandResult{};
}

json CliJson(std::vector<std::string> args) {
  args.push_back("--json");
  const testing::CommandResult r = Cli(args);
  EXPECT_EQ(r.exit.code, 0) << r.stderr_text;
  return json::parse(r.stdout_text, nullptr, false);
}

// Submits and follows a study through the CLI; returns its id.
std::string SubmitAndWatch(const std::string& name, const json& spec) {
  const testing::CommandResult r = Cli({"submit", WriteSpec(name, spec), "--watch", "--json"});
  EXPECT_EQ(r.exit.code, 0) << r.stdout_text << r.stderr_text;
  const json first = json::parse(r.stdout_text.substr(0, r.stdout_text.find('\n')), nullptr, false);
  return first.is_object() ? first.value("id", std::string()) : std::string();
}

json Analysis(const json& show, const std::string& kind) {
  for (const auto& a : show["analyses"]) {
    if (a["kind"] == kind) return a["result"];
  }
  ADD_FAILURE() << "no analysis " << kind << " in " << show["analyses"].dump().substr(0, 300);
  return json::object();
}

json Scenario(const std::string& name, const json& excitation, double seconds) {
  return {{"name", name}, {"duration", seconds}, {"sample_rate", 400}, {"speed", 16.7},
          {"excitation", excitation}};
}

// Ref. 000 in miniature: ride (PSD of body acceleration 0-20 Hz), TMD PSD and the cleat's
// peak-to-peak acceleration, each normalised by the nominal mount; two weight vectors.
json WeightingSpec(int generations) {
  const json road = {{"type", "iso8608"}, {"road_class", "C"}, {"parameters", {{"seed", 3}}}};
  const json cleat = {{"type", "cleat"}, {"parameters", {{"height", 0.03}, {"length", 0.4}}}};
  auto objective = [](const std::string& name, const std::string& scenario,
                      const std::string& output, const std::string& kind) {
    json m = {{"scenario", scenario}, {"output", output}, {"kind", kind}};
    if (kind == "psd_band") m["f_low"] = 0.5, m["f_high"] = 20;
    return json{{"name", name}, {"metric", m}, {"normalize_by_nominal", true}};
  };
  return {
      {"name", "weighting"},
      {"model", {{"topology", "quarter_car_top_mount"}}},
      {"variables", {{{"name", "ke1"}, {"lower", 2.5e5}, {"upper", 1e6}},
                     {{"name", "fd"}, {"lower", 0.5}, {"upper", 2}}}},
      {"scenarios", {Scenario("road", road, 2), Scenario("cleat", cleat, 0.6)}},
      {"objectives", {objective("ride", "road", "body_acc", "psd_band"),
                      objective("tmd", "road", "tmd", "psd_band"),
                      objective("harsh", "cleat", "body_acc", "peak_to_peak")}},
      {"metrics", {{{"name", "tmd_rms"}, {"scenario", "road"}, {"output", "tmd"}, {"kind", "rms"}}}},
      {"algorithm", {{"weighting", {{"weights", {{{"values", {1, 1, 0}}, {"name", "ride"}},
                                                 {{"values", {0, 1, 1}}, {"name", "harshness"}}}},
                                    {"miga", {{"islands", 2}, {"subpopulation_size", 4},
                                              {"generations", generations}}}}}}},
      {"validation", {{"scenarios", {Scenario("road", road, 2),
                                     Scenario("road_d", {{"type", "iso8608"}, {"road_class", "D"},
                                                         {"parameters", {{"seed", 4}}}}, 2)}},
                      {"metrics", {{{"name", "tmd_rms"}, {"output", "tmd"}, {"kind", "rms"}}}},
                      {"checks", {{{"name", "travel"},
                                   {"metric", {{"output", "susp_travel"}, {"kind", "max_abs"}}},
                                   {"op", "LESS_EQUAL"}, {"bound", 0.04}}}}}},
      {"seed", 11},
      {"batch_size", 4}};
}

TEST(StudyTypes, WeightingStudyStoresEachVectorsBestWithNormalisedObjectivesAndValidation) {
  ASSERT_NE(Cluster(), nullptr);
  const json spec = WeightingSpec(3);
  const std::string id = SubmitAndWatch("weighting", spec);
  ASSERT_FALSE(id.empty());
  const json show = CliJson({"show", id});
  const json table = Analysis(show, "weighting");
  const json evaluations = CliJson({"evaluations", id});
  ASSERT_EQ(evaluations.size(), 2u * 2 * 4 * 3);
  const json& nominal = table["nominal"]["metrics"];
  ASSERT_EQ(table["rows"].size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const json& row = table["rows"][k];
    const auto& w = spec["algorithm"]["weighting"]["weights"][k]["values"];
    // The fitness of every stored evaluation of this vector, q_i = value_i / nominal_i.
    double best = INFINITY;
    for (const auto& e : evaluations) {
      if (e["eval_id"].get<int64_t>() % 2 != static_cast<int64_t>(k) || e["status"] != "ok") continue;
      double f = 0;
      for (size_t i = 0; i < 3; ++i) {
        const std::string o = spec["objectives"][i]["name"];
        f += w[i].get<double>() * e["metrics"][o].get<double>() / nominal[o].get<double>();
      }
      best = std::min(best, f);
    }
    EXPECT_NEAR(row["fitness"].get<double>(), best, 1e-12 * best) << row["name"];
    for (const auto& [o, q] : row["normalised"].items()) {
      EXPECT_NEAR(q.get<double>(), row["objectives"][o].get<double>() / nominal[o].get<double>(),
                  1e-12);
    }
    ASSERT_EQ(row["dynamic_stiffness"].size(), 7u);
    for (const auto& p : row["dynamic_stiffness"]) EXPECT_GT(p["magnitude_n_per_mm"].get<double>(), 0);
  }
  // The stored front is the table's optima.
  std::set<int64_t> front;
  for (const auto& p : show["front"]["points"]) front.insert(p["eval_id"].get<int64_t>());
  EXPECT_EQ(front, (std::set<int64_t>{table["rows"][0]["eval_id"], table["rows"][1]["eval_id"]}));

  // Validation: the training road again reproduces each optimum's stored metric exactly.
  const json v = Analysis(show, "validation");
  ASSERT_EQ(v["designs"].size(), 3u);  // nominal and the two optima
  ASSERT_EQ(v["results"][0]["scenario"], "road");
  for (size_t d = 1; d < 3; ++d) {
    const int64_t eval_id = v["designs"][d]["eval_id"];
    for (const auto& e : evaluations) {
      if (e["eval_id"] == eval_id) {
        EXPECT_DOUBLE_EQ(v["results"][0]["designs"][d]["metrics"]["tmd_rms"].get<double>(),
                         e["metrics"]["tmd_rms"].get<double>());
      }
    }
  }
  for (const auto& s : v["results"]) {
    for (const auto& d : s["designs"]) {
      const double travel = d["checks"]["travel"]["value"];
      EXPECT_EQ(d["checks"]["travel"]["pass"].get<bool>(), travel <= 0.04);
    }
  }
  const testing::CommandResult text = Cli({"show", id});
  EXPECT_THAT(text.stdout_text, HasSubstr("weighting study"));
  EXPECT_THAT(text.stdout_text, HasSubstr("validation on 2 scenarios"));
}

TEST(StudyTypes, WeightingStudyResumedAfterACoordinatorKillGivesTheSameOptima) {
  ASSERT_NE(Cluster(), nullptr);
  json spec = WeightingSpec(6);
  spec.erase("validation");
  auto whole = Cluster()->client().Create([&] {
    v1::StudySpec s;
    EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(spec.dump(), &s).ok());
    return s;
  }());
  ASSERT_TRUE(whole.ok()) << whole.status();
  ASSERT_TRUE(testing::WaitUntilFinished(Cluster()->client(), whole->id(), absl::Minutes(1)).ok());
  auto cut = Cluster()->client().Create(whole->spec());
  ASSERT_TRUE(cut.ok()) << cut.status();
  ASSERT_TRUE(testing::WaitForGeneration(Cluster()->client(), cut->id(), 1, absl::Minutes(1)).ok());
  ASSERT_TRUE(Cluster()->KillCoordinator().ok());
  ASSERT_TRUE(Cluster()->StartCoordinator().ok());
  auto done = testing::WaitUntilFinished(Cluster()->client(), cut->id(), absl::Minutes(1));
  ASSERT_TRUE(done.ok()) << done.status();
  EXPECT_EQ(done->state(), v1::COMPLETED) << done->message();
  auto a = Cluster()->client().Results(whole->id());
  auto b = Cluster()->client().Results(cut->id());
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->analyses_size(), 1);
  ASSERT_EQ(b->analyses_size(), 1);
  const json ta = json::parse(a->analyses(0).json()), tb = json::parse(b->analyses(0).json());
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(ta["rows"][k]["eval_id"], tb["rows"][k]["eval_id"]);
    EXPECT_EQ(ta["rows"][k]["params"], tb["rows"][k]["params"]);
    EXPECT_EQ(ta["rows"][k]["fitness"], tb["rows"][k]["fitness"]);
  }
}

// Solves the normal equations X'X b = X'y by Gauss-Jordan with partial pivoting.
std::vector<double> LeastSquares(const std::vector<std::vector<double>>& x,
                                 const std::vector<double>& y) {
  const size_t p = x[0].size();
  std::vector<std::vector<double>> a(p, std::vector<double>(p + 1, 0.0));
  for (size_t r = 0; r < x.size(); ++r) {
    for (size_t i = 0; i < p; ++i) {
      for (size_t j = 0; j < p; ++j) a[i][j] += x[r][i] * x[r][j];
      a[i][p] += x[r][i] * y[r];
    }
  }
  for (size_t c = 0; c < p; ++c) {
    size_t pivot = c;
    for (size_t r = c + 1; r < p; ++r) {
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    }
    std::swap(a[c], a[pivot]);
    for (size_t r = 0; r < p; ++r) {
      if (r == c) continue;
      const double f = a[r][c] / a[c][c];
      for (size_t j = c; j <= p; ++j) a[r][j] -= f * a[c][j];
    }
  }
  std::vector<double> b(p);
  for (size_t i = 0; i < p; ++i) b[i] = a[i][p] / a[i][i];
  return b;
}

TEST(StudyTypes, DoeStudyEffectsEqualLeastSquaresOnTheStoredResponses) {
  ASSERT_NE(Cluster(), nullptr);
  // Ref. 003 on the simulated quarter car: 2^3 in ks, cs, ms, two replicates as two blocks,
  // the paper's model (K*C left out), response RMS body acceleration over a half-sine bump.
  const json spec = {
      {"name", "doe"},
      {"model", {{"topology", "quarter_car"}}},
      {"variables", {{{"name", "ks"}, {"lower", 18000}, {"upper", 26000}},
                     {{"name", "cs"}, {"lower", 418}, {"upper", 673}},
                     {{"name", "ms"}, {"lower", 41}, {"upper", 81}}}},
      {"scenarios", {Scenario("bump", {{"type", "bump"}, {"parameters", {{"height", 0.02},
                                                                         {"length", 0.5}}}}, 2)}},
      {"objectives", {{{"name", "rms_acc"}, {"metric", {{"output", "body_acc"}, {"kind", "rms"}}}}}},
      {"algorithm", {{"doe", {{"replicates", 2}, {"blocks", 2},
                              {"terms", {"ks", "cs", "ms", "ks*ms", "cs*ms", "ks*cs*ms"}},
                              {"optimize", {{{"response", "rms_acc"}}}}}}}},
      {"seed", 3}};
  const std::string id = SubmitAndWatch("doe", spec);
  ASSERT_FALSE(id.empty());
  const json doe = Analysis(CliJson({"show", id}), "doe");
  const json evaluations = CliJson({"evaluations", id});
  ASSERT_EQ(evaluations.size(), 16u);
  // X: constant, block (+1 block 1, -1 block 2: the island holds block - 1), coded terms.
  const std::vector<std::vector<std::string>> terms = {{"ks"}, {"cs"}, {"ms"}, {"ks", "ms"},
                                                       {"cs", "ms"}, {"ks", "cs", "ms"}};
  std::map<std::string, std::pair<double, double>> range;
  for (const auto& v : spec["variables"]) range[v["name"]] = {v["lower"], v["upper"]};
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  for (const auto& e : evaluations) {
    std::vector<double> row = {1.0, e["island"] == 0 ? 1.0 : -1.0};
    for (const auto& t : terms) {
      double prod = 1;
      for (const auto& f : t) {
        const auto [lo, hi] = range[f];
        prod *= (2 * e["params"][f].get<double>() - (lo + hi)) / (hi - lo);
      }
      row.push_back(prod);
    }
    x.push_back(row);
    y.push_back(e["objectives"][0]);
  }
  const std::vector<double> b = LeastSquares(x, y);
  std::map<std::string, double> stored;
  for (const auto& c : doe["responses"][0]["coefficients"]) stored[c["term"]] = c["coef"];
  EXPECT_NEAR(stored.at("Constant"), b[0], 1e-12);
  const std::vector<std::string> names = {"ks", "cs", "ms", "ks*ms", "cs*ms", "ks*cs*ms"};
  for (size_t t = 0; t < names.size(); ++t) {
    EXPECT_NEAR(stored.at(names[t]), b[t + 2], 1e-12 * (1 + std::fabs(b[t + 2]))) << names[t];
  }
  double sse = 0, mean = 0, sst = 0;
  for (double v : y) mean += v / y.size();
  for (size_t r = 0; r < y.size(); ++r) {
    double fit = 0;
    for (size_t j = 0; j < b.size(); ++j) fit += x[r][j] * b[j];
    sse += (y[r] - fit) * (y[r] - fit);
    sst += (y[r] - mean) * (y[r] - mean);
  }
  EXPECT_NEAR(doe["responses"][0]["summary"]["r_squared"].get<double>(), 1 - sse / sst, 1e-9);
  EXPECT_TRUE(doe["optimum"].is_object());
}

TEST(StudyTypes, SweepTopsisDecisionThroughTheCliMatchesAHandComputation) {
  ASSERT_NE(Cluster(), nullptr);
  // Ref. 004's sweeps, coarse: ks at cs = 1000, cs at ks = 100 kN/m; 50 mm step.
  auto metric = [](const std::string& name, const std::string& output) {
    return json{{"name", name}, {"output", output}, {"kind", "max_abs"}};
  };
  const json criteria_spec = {{{"name", "wheel_disp"}}, {{"name", "body_disp"}},
                              {{"name", "body_acc"}}, {{"name", "wheel_acc"}}};
  const json spec = {
      {"name", "sweep"},
      {"model", {{"topology", "quarter_car"}}},
      {"scenarios", {Scenario("step", {{"type", "step"}, {"parameters", {{"height", 0.05}}}}, 2)}},
      {"objectives", {{{"name", "body_acc"}, {"metric", {{"output", "body_acc"}, {"kind", "max_abs"}}}}}},
      {"metrics", {metric("wheel_disp", "wheel_disp"), metric("body_disp", "body_disp"),
                   metric("wheel_acc", "wheel_acc")}},
      {"algorithm", {{"sweep", {{"axes", {{{"parameter", "ks"}, {"start", 10000}, {"stop", 200000},
                                           {"step", 38000}, {"hold", {{"cs", 1000}}}},
                                          {{"parameter", "cs"}, {"start", 500}, {"stop", 3000},
                                           {"count", 6}, {"hold", {{"ks", 100000}}}}}},
                                {"decision", {{"criteria", criteria_spec},
                                              {"weighting", "ENTROPY"}}}}}}}};
  const std::string id = SubmitAndWatch("sweep", spec);
  ASSERT_FALSE(id.empty());
  const json decision = CliJson({"decide", id, "--topsis", "--criteria", "wheel_disp:cost",
                                 "body_disp:cost", "body_acc:cost", "wheel_acc:cost",
                                 "--weights", "entropy", "--axis", "ks"});
  const json evaluations = CliJson({"evaluations", id});
  std::vector<std::vector<double>> m;
  std::vector<int64_t> ids;
  for (const auto& e : evaluations) {
    if (e["island"] != 0) continue;  // the ks axis
    ids.push_back(e["eval_id"]);
    m.push_back({});
    for (const auto& c : criteria_spec) m.back().push_back(e["metrics"][c["name"].get<std::string>()]);
  }
  ASSERT_EQ(m.size(), 6u);  // 10k, 48k, 86k, 124k, 162k, 200k
  const size_t n = 4, rows = m.size();
  std::vector<double> w(n), norm(n);
  double wsum = 0;
  for (size_t j = 0; j < n; ++j) {
    double sum = 0, e = 0;
    for (const auto& r : m) sum += r[j], norm[j] += r[j] * r[j];
    for (const auto& r : m) e -= r[j] / sum * std::log(r[j] / sum);
    w[j] = 1 - e / std::log(static_cast<double>(rows));
    wsum += w[j];
    norm[j] = std::sqrt(norm[j]);
  }
  std::vector<double> best(n, INFINITY), worst(n, -INFINITY);
  for (const auto& r : m) {
    for (size_t j = 0; j < n; ++j) {
      best[j] = std::min(best[j], w[j] / wsum * r[j] / norm[j]);
      worst[j] = std::max(worst[j], w[j] / wsum * r[j] / norm[j]);
    }
  }
  ASSERT_EQ(decision["alternatives"].size(), rows);
  size_t pick = 0;
  std::vector<double> closeness(rows);
  for (size_t i = 0; i < rows; ++i) {
    double dp = 0, dm = 0;
    for (size_t j = 0; j < n; ++j) {
      const double v = w[j] / wsum * m[i][j] / norm[j];
      dp += (v - best[j]) * (v - best[j]);
      dm += (v - worst[j]) * (v - worst[j]);
    }
    closeness[i] = std::sqrt(dm) / (std::sqrt(dp) + std::sqrt(dm));
    if (closeness[i] > closeness[pick]) pick = i;
    EXPECT_NEAR(decision["alternatives"][i]["closeness"].get<double>(), closeness[i], 1e-12);
  }
  EXPECT_EQ(decision["pick"]["eval_id"].get<int64_t>(), ids[pick]);
  // The spec's decision ran once per axis at the end, and `decide` added a third.
  const json results = CliJson({"results", id});
  ASSERT_EQ(results["decisions"].size(), 3u);
  EXPECT_EQ(results["decisions"][0]["ranking"]["pick"]["eval_id"], decision["pick"]["eval_id"]);
  EXPECT_EQ(Analysis(results, "sweep")["rows"].size(), 12u);
}

TEST(StudyTypes, BadStudyTypeSpecsAreRefusedNamingTheFieldAndNothingIsStored) {
  ASSERT_NE(Cluster(), nullptr);
  const size_t before = CliJson({"studies"}).size();
  json spec = WeightingSpec(2);
  spec["algorithm"]["weighting"]["weights"].push_back({{"values", {1, 1}}});
  const testing::CommandResult r = Cli({"submit", WriteSpec("bad", spec)});
  EXPECT_EQ(r.exit.code, 2);
  EXPECT_THAT(r.stderr_text,
              HasSubstr("algorithm.weighting.weights[2].values: has 2 weights for 3 objectives"));
  const testing::CommandResult d = Cli({"decide", "st-nope", "--topsis", "--criteria", "x:cost"});
  EXPECT_EQ(d.exit.code, 1);
  EXPECT_THAT(d.stderr_text, HasSubstr("st-nope"));
  EXPECT_EQ(CliJson({"studies"}).size(), before);
}

}  // namespace
}  // namespace sprung
