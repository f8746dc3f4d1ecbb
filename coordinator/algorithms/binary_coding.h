// The binary chromosome of the multi-island GA: each variable is a gene of bits, decoded to
// a value of its domain. Continuous variables get `gene_size` bits spread evenly over
// [lower, upper] (both ends reachable); integer and level variables get just enough bits to
// index their values, mapped proportionally so every value is reachable. Optional Gray coding
// makes neighbouring values one bit flip apart. Immutable after construction; thread-safe.
#ifndef SPRUNG_COORDINATOR_ALGORITHMS_BINARY_CODING_H_
#define SPRUNG_COORDINATOR_ALGORITHMS_BINARY_CODING_H_

#include <cstdint>
#include <string>
#include <vector>

#include "coordinator/algorithms/algorithm.h"

namespace sprung::coordinator {

using Chromosome = std::vector<uint8_t>;  // one 0/1 per bit

class BinaryCoding {
 public:
  // REQUIRES: ValidateProblem(variables) is OK and 1 <= gene_size <= 52.
  BinaryCoding(const std::vector<Variable>& variables, int gene_size, bool gray);

  int num_bits() const { return total_bits_; }

  // The design point a chromosome stands for. REQUIRES: c.size() == num_bits().
  std::vector<double> Decode(const Chromosome& c) const;

  static std::string ToString(const Chromosome& c);    // "0110..."
  static Chromosome FromString(const std::string& s);  // throws std::invalid_argument

 private:
  struct Gene {
    int offset = 0;
    int bits = 0;
    uint64_t count = 0;  // number of values of a discrete gene, 0 for a continuous one
  };

  const std::vector<Variable> variables_;
  const bool gray_;
  std::vector<Gene> genes_;
  int total_bits_ = 0;
};

}  // namespace sprung::coordinator

#endif  // SPRUNG_COORDINATOR_ALGORITHMS_BINARY_CODING_H_
