// The determinism contract (docs/reliability.md, "Determinism"), tested as it is stated:
//   1. on one machine, one build: the same request gives the same bits in this process
//      (`sprung simulate`) and through a real worker with several threads (`sprung evaluate`);
//   2. on a CPU with other features (here: glibc told to ignore FMA and AVX2, so its libm takes
//      the code paths a CPU without them takes) every metric agrees within kRelativeTolerance,
//      and not necessarily bit for bit.
// Every model of the catalogue is driven by an ISO 8608 road, with default metrics (the RMS of
// every output) and the ISO 2631-1 ones where the model has a seat or body acceleration.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "nlohmann/json.hpp"
#include "tests/support/binaries.h"
#include "tests/support/child_process.h"
#include "tests/support/worker_process.h"

namespace sprung {
namespace {

// What glibc's libm may differ by between CPU feature sets (each function within an ulp or
// so of the exact result, its rounding not always the same), carried through a simulation's
// arithmetic: measured at most 1.1e-15 (docs/reliability.md); the bound leaves room for
// longer records and stiffer models.
constexpr double kRelativeTolerance = 1e-9;

// glibc's tunable that hides CPU features from its ifunc dispatch (glibc.cpu.hwcaps).
constexpr char kWithoutFmaAndAvx2[] = "glibc.cpu.hwcaps=-AVX2,-FMA";

struct Case {
  std::string model;
  std::vector<std::string> metrics;  // --metric flags beyond the defaults
};

const std::vector<Case>& Cases() {
  static const auto* cases = new std::vector<Case>{
      {"quarter_car", {"body_acc:weighted_rms:Wk", "body_acc:vdv:Wk", "body_acc:psd_band:0.5:20"}},
      {"half_car", {}},
      {"quarter_car_top_mount", {}},
      {"cab_3dof", {}},
      {"cab_6dof", {}},
  };
  return *cases;
}

std::vector<std::string> Flags(const Case& c) {
  std::vector<std::string> flags = {"--model", c.model, "--excitation", "iso8608",
                                    "--road-class", "C", "--speed", "20", "--duration", "4",
                                    "--rate", "500", "--json"};
  for (const std::string& m : c.metrics) {
    flags.push_back("--metric");
    flags.push_back(m);
  }
  return flags;
}

// The candidate's metrics from `sprung simulate|evaluate ... --json`.
std::map<std::string, double> Metrics(const std::vector<std::string>& args,
                                      const std::map<std::string, std::string>& env) {
  absl::StatusOr<std::string> cli = testing::CliBinary();
  EXPECT_TRUE(cli.ok()) << cli.status();
  testing::ChildProcessOptions options;
  options.binary = cli.ok() ? *cli : "";
  options.args = args;
  options.env = env;
  options.unset_env = {"SPRUNG_WORKER", "SPRUNG_COORDINATOR"};
  absl::StatusOr<testing::CommandResult> r = testing::RunCommand(options, absl::Minutes(2));
  EXPECT_TRUE(r.ok()) << r.status();
  std::map<std::string, double> out;
  if (!r.ok()) return out;
  EXPECT_TRUE(r->exit.success()) << r->exit.ToString() << "\n" << r->stderr_text;
  const nlohmann::json json = nlohmann::json::parse(r->stdout_text, nullptr, false);
  EXPECT_FALSE(json.is_discarded()) << r->stdout_text;
  if (json.is_discarded()) return out;
  for (const auto& [name, value] : json["evaluations"][0]["metrics"].items()) {
    out[name] = value.get<double>();
  }
  EXPECT_FALSE(out.empty()) << r->stdout_text;
  return out;
}

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(Determinism, OnOneMachineThisProcessAndAWorkerWithTwoThreadsGiveTheSameBits) {
  testing::WorkerProcessOptions options;
  options.threads = 2;
  absl::StatusOr<std::unique_ptr<testing::WorkerProcess>> worker =
      testing::WorkerProcess::Start(options);
  ASSERT_TRUE(worker.ok()) << worker.status();
  for (const Case& c : Cases()) {
    const std::map<std::string, double> local = Metrics(Concat({"simulate"}, Flags(c)), {});
    const std::map<std::string, double> remote = Metrics(
        Concat({"evaluate", "--worker", (*worker)->address()}, Flags(c)), {});
    ASSERT_EQ(local.size(), remote.size()) << c.model;
    for (const auto& [name, value] : local) {
      // Bit for bit: the same binary code on the same libm, whatever the thread or process.
      EXPECT_EQ(value, remote.at(name)) << c.model << " " << name;
    }
  }
}

TEST(Determinism, ACpuWithoutFmaAndAvx2AgreesWithinTheStatedTolerance) {
  int metrics = 0, differing = 0;
  double worst = 0.0;
  for (const Case& c : Cases()) {
    const std::map<std::string, double> here = Metrics(Concat({"simulate"}, Flags(c)), {});
    const std::map<std::string, double> other = Metrics(
        Concat({"simulate"}, Flags(c)), {{"GLIBC_TUNABLES", kWithoutFmaAndAvx2}});
    ASSERT_EQ(here.size(), other.size()) << c.model;
    for (const auto& [name, value] : here) {
      const double o = other.at(name);
      ASSERT_TRUE(std::isfinite(value) && std::isfinite(o)) << c.model << " " << name;
      const double relative = std::abs(value - o) / std::max(std::abs(value), 1e-300);
      EXPECT_LE(relative, kRelativeTolerance) << c.model << " " << name << ": " << value
                                              << " vs " << o;
      worst = std::max(worst, relative);
      ++metrics;
      if (value != o) ++differing;
    }
  }
  std::printf("%d metrics, %d differ in their bits, worst relative difference %.3g\n", metrics,
              differing, worst);
}

}  // namespace
}  // namespace sprung
