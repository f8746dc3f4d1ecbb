// Checks an excitation's named parameters against its declared ParameterInfo list and hands
// out values with defaults applied. Internal to worker/sim/excitation. Value type.
#ifndef SPRUNG_WORKER_SIM_EXCITATION_PARAMETERS_H_
#define SPRUNG_WORKER_SIM_EXCITATION_PARAMETERS_H_

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "worker/sim/spec.h"

namespace sprung::sim {

class Parameters {
 public:
  // Rejects names not in `infos`, non-finite values and values outside [min, max].
  // Messages read "<field>.parameters.<name>: ...".
  static absl::StatusOr<Parameters> Parse(const std::map<std::string, double>& given,
                                          const std::vector<ParameterInfo>& infos,
                                          std::string_view type, std::string_view field);

  // Whether the caller set `name`.
  bool Has(std::string_view name) const;
  // The given value, else the declared default. REQUIRES: `name` is declared.
  double Get(std::string_view name) const;
  // "<field>.parameters.<name>", for messages about combinations of parameters.
  std::string Path(std::string_view name) const;

 private:
  std::map<std::string, double, std::less<>> given_;
  std::map<std::string, double, std::less<>> defaults_;
  std::string field_;
};

// Shorthand for a ParameterInfo.
ParameterInfo Param(std::string name, std::string unit, std::string description,
                    double default_value, double min, double max);

}  // namespace sprung::sim

#endif  // SPRUNG_WORKER_SIM_EXCITATION_PARAMETERS_H_
