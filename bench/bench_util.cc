#include "bench/bench_util.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numeric>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "worker/sim/catalogue.h"

namespace sprung::bench {

double TimeSeconds(const std::function<void()>& fn) {
  const auto start = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double CpuSeconds(const std::function<void()>& fn) {
  timespec a{}, b{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
  fn();
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
  return static_cast<double>(b.tv_sec - a.tv_sec) +
         1e-9 * static_cast<double>(b.tv_nsec - a.tv_nsec);
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double Mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double StdDev(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const double m = Mean(values);
  double ss = 0.0;
  for (double v : values) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(values.size() - 1));
}

LinearFit FitLine(const std::vector<double>& x, const std::vector<double>& y) {
  LinearFit fit;
  const double mx = Mean(x), my = Mean(y);
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0.0) return fit;
  fit.slope = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  fit.r2 = syy > 0.0 ? sxy * sxy / (sxx * syy) : 1.0;
  return fit;
}

void PrintTable(const std::vector<std::string>& header,
                const std::vector<std::vector<std::string>>& rows) {
  std::cout << "| " << absl::StrJoin(header, " | ") << " |\n|";
  for (size_t i = 0; i < header.size(); ++i) std::cout << "---|";
  std::cout << "\n";
  for (const auto& row : rows) std::cout << "| " << absl::StrJoin(row, " | ") << " |\n";
  std::cout << "\n";
}

std::string Fixed(double value, int decimals) { return absl::StrFormat("%.*f", decimals, value); }

v1::EvaluateRequest RoadRequest(const std::string& topology, double duration, double rate,
                                int candidates, const std::string& output,
                                const std::vector<std::string>& vary) {
  v1::EvaluateRequest request;
  request.mutable_model()->set_topology(topology);
  v1::Scenario* road = request.add_scenarios();
  road->set_name("road");
  road->set_duration(duration);
  road->set_sample_rate(rate);
  road->set_speed(20.0);
  road->mutable_excitation()->set_type("iso8608");
  road->mutable_excitation()->set_road_class("C");
  std::string metric_output = output;
  std::vector<std::pair<std::string, double>> varied;
  for (const sim::ModelInfo& m : sim::GetCatalogue().models) {
    if (m.name != topology) continue;
    if (metric_output.empty() && !m.outputs.empty()) metric_output = m.outputs[0].name;
    for (const std::string& name : vary) {
      for (const sim::ParameterInfo& p : m.parameters) {
        if (p.name == name) varied.push_back({name, p.default_value});
      }
    }
  }
  v1::Metric* rms = request.add_metrics();
  rms->set_output(metric_output);
  rms->set_kind("rms");
  for (int i = 0; i < candidates; ++i) {
    v1::Candidate* c = request.add_candidates();
    c->set_id(std::to_string(i));
    // Within +-5 % of the defaults, so every candidate is a valid, stable design.
    const double shift = 1.0 + 0.05 * (static_cast<double>(i % 21) - 10.0) / 10.0;
    for (const auto& [name, value] : varied) (*c->mutable_parameters())[name] = value * shift;
  }
  return request;
}

void Progress(const std::string& line) { std::cerr << "[bench] " << line << std::endl; }

absl::StatusOr<LocalWorkers> StartLocalWorkers(int count) {
  LocalWorkers workers;
  for (int i = 0; i < count; ++i) {
    auto started = testing::WorkerProcess::Start({});
    if (!started.ok()) return started.status();
    workers.addresses.push_back((*started)->address());
    workers.processes.push_back(*std::move(started));
  }
  return workers;
}

absl::StatusOr<nlohmann::json> RunJsonCommand(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return absl::InternalError("cannot run " + command);
  std::string out;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof(buffer), pipe)) out.append(buffer, n);
  const int rc = pclose(pipe);
  if (rc != 0) return absl::InternalError(absl::StrCat(command, " exited with ", rc));
  try {
    return nlohmann::json::parse(out);
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat("output of ", command, " '", out, "': ", e.what()));
  }
}

}  // namespace sprung::bench
