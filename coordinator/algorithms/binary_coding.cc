#include "coordinator/algorithms/binary_coding.h"

#include <cmath>
#include <stdexcept>

#include "coordinator/algorithms/variables.h"

namespace sprung::coordinator {

BinaryCoding::BinaryCoding(const std::vector<Variable>& variables, int gene_size, bool gray)
    : variables_(variables), gray_(gray) {
  for (const Variable& v : variables_) {
    Gene g;
    g.offset = total_bits_;
    if (!v.levels.empty()) {
      g.count = v.levels.size();
    } else if (v.integer) {
      g.count = static_cast<uint64_t>(std::floor(v.upper) - std::ceil(v.lower)) + 1;
    }
    if (g.count > 0) {
      while ((uint64_t{1} << g.bits) < g.count) ++g.bits;  // 0 bits for a single value
    } else {
      g.bits = v.upper > v.lower ? gene_size : 0;
    }
    total_bits_ += g.bits;
    genes_.push_back(g);
  }
}

std::vector<double> BinaryCoding::Decode(const Chromosome& c) const {
  std::vector<double> x(variables_.size());
  for (size_t i = 0; i < variables_.size(); ++i) {
    const Gene& g = genes_[i];
    const Variable& v = variables_[i];
    uint64_t k = 0;
    uint8_t previous = 0;  // Gray: each binary bit is the XOR of the Gray bits above it
    for (int b = 0; b < g.bits; ++b) {
      uint8_t bit = c[g.offset + b];
      if (gray_) bit = previous ^= bit;
      k = (k << 1) | bit;
    }
    const double top = g.bits > 0 ? static_cast<double>((uint64_t{1} << g.bits) - 1) : 1.0;
    const double fraction = static_cast<double>(k) / top;  // in [0, 1], both ends reachable
    if (g.count > 0) {
      const auto index =
          static_cast<uint64_t>(std::llround(fraction * static_cast<double>(g.count - 1)));
      x[i] = v.levels.empty() ? std::ceil(v.lower) + static_cast<double>(index) : v.levels[index];
    } else {
      x[i] = v.lower + (v.upper - v.lower) * fraction;
    }
    x[i] = RepairValue(v, x[i]);  // guards the last ulp at the upper bound
  }
  return x;
}

std::string BinaryCoding::ToString(const Chromosome& c) {
  std::string s(c.size(), '0');
  for (size_t i = 0; i < c.size(); ++i) s[i] = c[i] ? '1' : '0';
  return s;
}

Chromosome BinaryCoding::FromString(const std::string& s) {
  Chromosome c(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '0' && s[i] != '1') throw std::invalid_argument("chromosome must be 0s and 1s");
    c[i] = s[i] == '1';
  }
  return c;
}

}  // namespace sprung::coordinator
