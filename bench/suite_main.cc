// sprung_bench_suite: the bench suite behind scripts/bench. Prints Markdown (the generated
// block of docs/performance.md) to stdout, progress to stderr.
//
//   sprung_bench_suite [--quick] [--sections sim,accuracy,service,coordinator,replicas,storage,optimiser]
//                      [--models LABEL_PART]  (accuracy: only the cases whose label contains it)
//   sprung_bench_suite --profile-batches cached|uncached
//   sprung_bench_suite --profile-model|--profile-target NAME COUNT
// The second form is for callgrind (scripts/bench): four batches of four quarter-car
// candidates through the worker's path, with or without the prepared-request cache.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "bench/sections.h"
#include "worker/sim/catalogue.h"
#include "worker/service/in_process.h"
#include "worker/service/prepared_cache.h"

namespace sprung::bench {
namespace {

struct Target {
  std::string what, target, measured, verdict;
};
std::vector<Target>& Targets() {
  static std::vector<Target> targets;
  return targets;
}

}  // namespace

void RecordTarget(const std::string& what, const std::string& target, double measured,
                  double threshold, bool higher_is_better, int decimals) {
  const bool met = higher_is_better ? measured >= threshold : measured <= threshold;
  std::string verdict = "met";
  if (!met) {
    const double by = higher_is_better ? 1.0 - measured / threshold : measured / threshold - 1.0;
    verdict = absl::StrFormat("**missed** by %.0f %%", 100.0 * by);
  }
  Targets().push_back({what, target, Fixed(measured, decimals), verdict});
}

void RunTargetSummary() {
  if (Targets().empty()) return;
  std::cout << "### Targets (this run)\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const Target& t : Targets()) rows.push_back({t.what, t.target, t.measured, t.verdict});
  PrintTable({"target", "wanted", "measured", "verdict"}, rows);
}

// Every vehicle model's metrics as exact hex floats, to compare two builds bit for bit
// (scripts/bench does not use it; a solver change is checked with it: see docs/performance.md).
int PrintMetrics() {
  for (const std::string topology :
       {"quarter_car", "half_car", "quarter_car_top_mount", "cab_3dof", "cab_6dof"}) {
    // Every output recorded, three designs around the defaults.
    v1::EvaluateRequest request = RoadRequest(topology, 3.0, 500.0, 3);
    for (const sim::ModelInfo& m : sim::GetCatalogue().models) {
      if (m.name != topology) continue;
      for (const sim::OutputInfo& o : m.outputs) request.add_series()->set_output(o.name);
      for (int c = 0; c < 3; ++c) {
        for (const sim::ParameterInfo& p : m.parameters) {
          (*request.mutable_candidates(c)->mutable_parameters())[p.name] =
              p.default_value * (1.0 + 0.03 * (c - 1));
        }
      }
    }
    auto response = worker::EvaluateInProcess(request);
    if (!response.ok()) return 1;
    for (const v1::Evaluation& e : response->evaluations()) {
      for (const auto& [name, value] : e.metrics()) {
        std::cout << absl::StrFormat("%s %s %s %a\n", topology, e.candidate_id(), name, value);
      }
      for (const v1::TimeSeries& ts : e.series()) {
        uint64_t hash = 1469598103934665603ull;  // FNV-1a over the samples' bytes
        for (double v : ts.values()) {
          uint64_t bits;
          std::memcpy(&bits, &v, sizeof bits);
          for (int k = 0; k < 8; ++k) hash = (hash ^ ((bits >> (8 * k)) & 0xff)) * 1099511628211ull;
        }
        std::cout << absl::StrFormat("%s %s %s %d %016x\n", topology, e.candidate_id(),
                                     ts.output(), ts.values_size(), hash);
      }
      if (e.status() != v1::Evaluation::OK) std::cout << topology << " " << e.message() << "\n";
    }
  }
  return 0;
}

// `count` evaluations of the request's first candidate against one prepared plan.
int ProfileRequest(const v1::EvaluateRequest& request, int count) {
  auto plan = worker::PrepareRequest(request, {});
  if (!plan.ok()) return 1;
  for (int i = 0; i < count; ++i) {
    if (worker::EvaluateCandidate(**plan, request.candidates(0)).status() != v1::Evaluation::OK) {
      return 1;
    }
  }
  return 0;
}

// For callgrind: prepares a one-second road case of `topology` and evaluates it `count` times;
// the difference between two counts gives instructions per evaluation (scripts/bench).
int ProfileModel(const std::string& topology, int count) {
  return ProfileRequest(RoadRequest(topology, 1.0, 500.0, 1), count);
}

// Issue 17's target case for perf: the accuracy section's 10 s request.
int ProfileTarget(const std::string& topology, int count) {
  return ProfileRequest(AccuracyTargetRequest(topology, 10.0), count);
}

// What a worker does for four batches: prepare (or find in the cache), then evaluate.
int ProfileBatches(bool cached) {
  worker::PreparedCache cache({.max_entries = cached ? 16u : 0u});
  int ok = 0;
  for (int batch = 0; batch < 4; ++batch) {
    const v1::EvaluateRequest request =
        RoadRequest("quarter_car", 2.0, 500.0, 4, "body_acc", {"ks", "cs"});
    auto plan = worker::GetOrPrepareRequest(cache, request, {});
    if (!plan.ok()) return 1;
    for (const v1::Candidate& c : request.candidates()) {
      ok += worker::EvaluateCandidate(**plan, c).status() == v1::Evaluation::OK;
    }
  }
  std::cout << ok << " evaluations ok\n";
  return ok == 16 ? 0 : 1;
}

}  // namespace sprung::bench

int main(int argc, char** argv) {
  sprung::bench::SuiteOptions options;
  std::set<std::string> sections = {"sim",      "accuracy", "service",  "coordinator",
                                     "replicas", "storage",  "optimiser"};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") {
      options.quick = true;
    } else if (arg == "--profile-model" && i + 2 < argc) {
      return sprung::bench::ProfileModel(argv[i + 1], std::atoi(argv[i + 2]));
    } else if (arg == "--profile-target" && i + 2 < argc) {
      return sprung::bench::ProfileTarget(argv[i + 1], std::atoi(argv[i + 2]));
    } else if (arg == "--print-metrics") {
      return sprung::bench::PrintMetrics();
    } else if (arg == "--profile-batches" && i + 1 < argc) {
      return sprung::bench::ProfileBatches(std::string(argv[i + 1]) == "cached");
    } else if (arg == "--models" && i + 1 < argc) {
      options.models = argv[++i];
    } else if (arg == "--sections" && i + 1 < argc) {
      sections.clear();
      for (auto s : absl::StrSplit(argv[++i], ',')) sections.insert(std::string(s));
    } else {
      std::cerr << "usage: sprung_bench_suite [--quick] [--sections sim,accuracy,service,coordinator,replicas,storage,optimiser] [--models LABEL_PART]\n";
      return 2;
    }
  }
  options.repetitions = options.quick ? 1 : 5;
  if (sections.count("sim")) sprung::bench::RunSimulationSection(options);
  if (sections.count("accuracy")) sprung::bench::RunAccuracySection(options);
  if (sections.count("service")) sprung::bench::RunServiceSection(options);
  if (sections.count("coordinator")) sprung::bench::RunCoordinatorSection(options);
  if (sections.count("replicas")) sprung::bench::RunReplicaSection(options);
  if (sections.count("storage")) sprung::bench::RunStorageSection(options);
  if (sections.count("optimiser")) sprung::bench::RunOptimiserSection(options);
  sprung::bench::RunTargetSummary();
  return 0;
}
