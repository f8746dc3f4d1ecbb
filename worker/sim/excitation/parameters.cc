#include "worker/sim/excitation/parameters.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/field_error.h"
#include "common/status_macros.h"
#include "common/text/suggest.h"

namespace sprung::sim {

absl::StatusOr<Parameters> Parameters::Parse(const std::map<std::string, double>& given,
                                             const std::vector<ParameterInfo>& infos,
                                             std::string_view type, std::string_view field) {
  Parameters p;
  p.field_ = std::string(field);
  for (const ParameterInfo& info : infos) p.defaults_[info.name] = info.default_value;
  for (const auto& [name, value] : given) {
    const std::string path = p.Path(name);
    auto it = std::find_if(infos.begin(), infos.end(),
                           // Captures the key by name: clang 14 (the fuzz build) cannot
                           // capture a structured binding.
                           [&key = name](const ParameterInfo& i) { return i.name == key; });
    if (it == infos.end()) {
      std::vector<std::string> known;
      for (const ParameterInfo& i : infos) known.push_back(i.name);
      return FieldError(path,
                        absl::StrCat("unknown parameter for excitation type '", std::string(type),
                                     "' ", text::KnownNamesHint(name, known)));
    }
    if (!std::isfinite(value)) return FieldError(path, "must be finite");
    if (value < it->min || value > it->max) {
      return FieldError(path, absl::StrCat("must be in [", it->min, ", ", it->max, "] ", it->unit,
                                           " (got ", value, ")"));
    }
    p.given_[name] = value;
  }
  return p;
}

bool Parameters::Has(std::string_view name) const { return given_.contains(name); }

double Parameters::Get(std::string_view name) const {
  if (auto it = given_.find(name); it != given_.end()) return it->second;
  auto it = defaults_.find(name);
  SPRUNG_CHECK(it != defaults_.end());
  return it->second;
}

std::string Parameters::Path(std::string_view name) const {
  return absl::StrCat(field_, ".parameters.", std::string(name));
}

ParameterInfo Param(std::string name, std::string unit, std::string description,
                    double default_value, double min, double max) {
  ParameterInfo p;
  p.name = std::move(name);
  p.unit = std::move(unit);
  p.description = std::move(description);
  p.default_value = default_value;
  p.min = min;
  p.max = max;
  return p;
}

}  // namespace sprung::sim
