#include "worker/sim/metrics/vibration.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace sprung::sim {

double Rms(std::span<const double> a) {
  double sum = 0.0;
  for (double v : a) sum += v * v;
  return std::sqrt(sum / static_cast<double>(a.size()));
}

std::vector<double> RunningRms(std::span<const double> a, double fs, double tau) {
  const double e = std::exp(-1.0 / (fs * tau));
  std::vector<double> out(a.size());
  double m = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    m = e * m + (1.0 - e) * a[k] * a[k];
    out[k] = std::sqrt(m);
  }
  return out;
}

double Mtvv(std::span<const double> a, double fs) {
  const std::vector<double> running = RunningRms(a, fs);
  return *std::max_element(running.begin(), running.end());
}

double Vdv(std::span<const double> a, double fs) {
  double sum = 0.0;
  for (double v : a) sum += (v * v) * (v * v);
  return std::pow(sum / fs, 0.25);
}

double CrestFactor(std::span<const double> a) {
  double peak = 0.0;
  for (double v : a) peak = std::max(peak, std::abs(v));
  const double rms = Rms(a);
  return rms > 0.0 ? peak / rms : 0.0;
}

absl::StatusOr<TotalValueFactors> ParseTotalValueFactors(std::string_view text_view) {
  const std::string text(text_view);
  if (text.empty() || text == "health") return TotalValueFactors{};
  if (text == "comfort") return TotalValueFactors{1.0, 1.0, 1.0};
  const std::vector<std::string> parts = absl::StrSplit(text, ',');
  double k[3];
  bool ok = parts.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    ok = absl::SimpleAtod(parts[i], &k[i]) && std::isfinite(k[i]) && k[i] >= 0.0;
  }
  if (!ok) {
    return absl::InvalidArgumentError(
        absl::StrCat("total_value factors must be 'health' (1.4, 1.4, 1), 'comfort' (1, 1, 1) "
                     "or three non-negative numbers 'kx,ky,kz' (got '",
                     text, "')"));
  }
  return TotalValueFactors{k[0], k[1], k[2]};
}

}  // namespace sprung::sim
