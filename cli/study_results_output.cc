#include "cli/study_results_output.h"

#include <string>
#include <vector>

#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "coordinator/identification/io/result_json.h"

namespace sprung::cli {
namespace {

using nlohmann::json;

std::string Num(const json& v) {
  if (!v.is_number()) return "*";
  return absl::StrFormat("%.6g", v.get<double>());
}

void PrintWeighting(const json& a, std::ostream& out) {
  out << "weighting study: the optimum of each weight vector\n";
  std::vector<std::string> params;
  for (const auto& row : a["rows"]) {
    if (row.contains("params")) {
      for (const auto& [k, v] : row["params"].items()) params.push_back(k);
      break;
    }
  }
  out << absl::StrFormat("%-18s %-24s %8s", "set", "weights", "eval");
  for (const auto& p : params) out << absl::StrFormat(" %12s", p);
  for (const auto& o : a["objectives"]) out << absl::StrFormat(" %12s", o.get<std::string>());
  out << absl::StrFormat(" %10s\n", "fitness");
  for (const auto& row : a["rows"]) {
    std::string w;
    for (const auto& x : row["weights"]) w += (w.empty() ? "" : ",") + Num(x);
    out << absl::StrFormat("%-18s %-24s %8s", row["name"].get<std::string>(), w,
                           row["eval_id"].is_null() ? "-" : Num(row["eval_id"]));
    if (row["eval_id"].is_null()) {
      out << "  (no successful evaluation)\n";
      continue;
    }
    for (const auto& p : params) out << absl::StrFormat(" %12s", Num(row["params"][p]));
    for (const auto& o : a["objectives"]) out << absl::StrFormat(" %12s", Num(row["normalised"][o]));
    out << absl::StrFormat(" %10s\n", Num(row["fitness"]));
  }
  out << "(objectives normalised by the nominal design where asked)\n";
  if (a["nominal"].contains("dynamic_stiffness")) {
    out << "top-mount dynamic stiffness |K*| (N/mm):\n" << absl::StrFormat("%10s %10s", "Hz", "nominal");
    for (const auto& row : a["rows"]) out << absl::StrFormat(" %10s", row["name"].get<std::string>().substr(0, 10));
    out << "\n";
    const json& nominal = a["nominal"]["dynamic_stiffness"];
    for (size_t i = 0; i < nominal.size(); ++i) {
      out << absl::StrFormat("%10s %10s", Num(nominal[i]["frequency_hz"]),
                             Num(nominal[i]["magnitude_n_per_mm"]));
      for (const auto& row : a["rows"]) {
        out << absl::StrFormat(" %10s", row.contains("dynamic_stiffness")
                                            ? Num(row["dynamic_stiffness"][i]["magnitude_n_per_mm"])
                                            : std::string("-"));
      }
      out << "\n";
    }
  }
}

void PrintDoe(const json& a, std::ostream& out) {
  out << "designed experiment: " << a["runs"].size() << " runs";
  if (!a["excluded"].empty()) out << " (" << a["excluded"].size() << " failed, left out)";
  out << "\n";
  for (const auto& fit : a["responses"]) {
    out << "response " << fit["response"].get<std::string>() << "\n";
    out << absl::StrFormat("  %-16s %12s %12s %10s %8s %8s\n", "term", "effect", "coef", "se",
                           "t", "p");
    for (const auto& c : fit["coefficients"]) {
      out << absl::StrFormat("  %-16s %12s %12s %10s %8s %8s\n", c["term"].get<std::string>(),
                             Num(c["effect"]), Num(c["coef"]), Num(c["se"]), Num(c["t"]),
                             Num(c["p"]));
    }
    const json& s = fit["summary"];
    out << "  S " << Num(s["s"]) << "  R-sq " << Num(s["r_squared"]) << "  R-sq(adj) "
        << Num(s["adj_r_squared"]) << "  R-sq(pred) " << Num(s["pred_r_squared"]) << "  PRESS "
        << Num(s["press"]) << "\n";
    out << absl::StrFormat("  %-22s %4s %12s %12s %12s %8s %8s\n", "source", "df", "seq SS",
                           "adj SS", "adj MS", "F", "p");
    for (const auto& r : fit["anova"]) {
      out << absl::StrFormat("  %-22s %4d %12s %12s %12s %8s %8s\n",
                             (r["group"].get<bool>() ? "" : "  ") + r["source"].get<std::string>(),
                             r["df"].get<int>(), Num(r["seq_ss"]), Num(r["adj_ss"]),
                             Num(r["adj_ms"]), Num(r["f"]), Num(r["p"]));
    }
    out << "  Pareto of effects (|t|, critical " << Num(fit["pareto"]["critical_t"]) << "):";
    for (const auto& t : fit["pareto"]["terms"]) out << " " << t.get<std::string>();
    out << "\n";
  }
  if (!a["optimum"].is_null()) {
    out << "response optimiser: D = " << Num(a["optimum"]["composite"]) << " at";
    for (const auto& [k, v] : a["optimum"]["natural"].items()) out << " " << k << "=" << Num(v);
    out << "\n";
  }
}

void PrintSweep(const json& a, std::ostream& out) {
  out << "sweep table\n" << absl::StrFormat("%6s %-10s %12s", "eval", "parameter", "value");
  for (const auto& m : a["metrics"]) out << absl::StrFormat(" %14s", m.get<std::string>());
  out << "\n";
  for (const auto& row : a["rows"]) {
    out << absl::StrFormat("%6s %-10s %12s", Num(row["eval_id"]),
                           row["parameter"].get<std::string>(), Num(row["value"]));
    for (const auto& m : a["metrics"]) {
      out << absl::StrFormat(" %14s", row.contains("metrics") && row["metrics"].contains(m)
                                          ? Num(row["metrics"][m.get<std::string>()])
                                          : std::string(row["status"].get<std::string>()));
    }
    out << "\n";
  }
  for (const auto& d : a["decisions"]) {
    out << "TOPSIS pick along " << d["parameter"].get<std::string>() << ": "
        << Num(d["value"]) << " (eval " << Num(d["eval_id"]) << ", closeness "
        << Num(d["closeness"]) << ")\n";
  }
}

void PrintValidation(const json& a, std::ostream& out) {
  out << "validation on " << a["scenarios"].size() << " scenarios ("
      << (a["all_designs_pass"].get<bool>() ? "every design passes every check"
                                            : "some check fails")
      << ")\n";
  out << absl::StrFormat("%-16s %-20s %12s", "scenario", "metric", "nominal");
  for (size_t d = 1; d < a["designs"].size(); ++d) {
    out << absl::StrFormat(" %12s %8s", a["designs"][d]["label"].get<std::string>(), "change");
  }
  out << "\n";
  for (const auto& row : a["table"]) {
    out << absl::StrFormat("%-16s %-20s %12s", row["scenario"].get<std::string>(),
                           row["metric"].get<std::string>(), Num(row["nominal"]));
    for (size_t d = 0; d < row["designs"].size(); ++d) {
      const json& c = row["change_percent"][d];
      out << absl::StrFormat(" %12s %8s", Num(row["designs"][d]),
                             c.is_number() ? absl::StrFormat("%+.1f%%", c.get<double>()) : "*");
    }
    out << "\n";
  }
  for (const auto& s : a["results"]) {
    for (const auto& d : s["designs"]) {
      for (const auto& [name, c] : d["checks"].items()) {
        if (!c["pass"].get<bool>()) {
          out << "  FAIL " << s["scenario"].get<std::string>() << " "
              << a["designs"][d["design"].get<size_t>()]["label"].get<std::string>() << ": "
              << name << " = " << Num(c["value"]) << "\n";
        }
      }
    }
  }
}

void PrintStoredDecision(const json& spec, const json& r, std::ostream& out) {
  out << "decision topsis (" << r.value("weighting", std::string("?")) << " weights";
  if (spec.contains("sweep_parameter")) out << ", along " << spec["sweep_parameter"].get<std::string>();
  out << "): pick eval " << Num(r["pick"]["eval_id"]) << ", closeness "
      << Num(r["pick"]["closeness"]);
  for (const auto& [k, v] : r["pick"]["params"].items()) out << " " << k << "=" << Num(v);
  out << "\n  weights:";
  for (const auto& c : r["criteria"]) out << " " << c["name"].get<std::string>() << "=" << Num(c["weight"]);
  out << "\n";
}

}  // namespace

json ResultsToJson(const v1::StudyResults& results) {
  json out = {{"study_id", results.study_id()}, {"analyses", json::array()},
              {"decisions", json::array()}};
  for (const auto& a : results.analyses()) {
    out["analyses"].push_back({{"kind", a.kind()}, {"result", json::parse(a.json())}});
  }
  for (const auto& d : results.decisions()) {
    out["decisions"].push_back({{"method", d.method()}, {"spec", json::parse(d.spec_json())},
                                {"ranking", json::parse(d.ranking_json())}});
  }
  return out;
}

namespace {

// One line per stored identification step, and a summary of the result: the series it carries
// are for `sprung identify --study` and its report, not for this listing.
void PrintIdentificationStep(const json& step, std::ostream& out) {
  const json effect = step.is_object() ? step.value("effect", json()) : json();
  out << "identification step " << (step.is_object() ? Num(step.value("index", json())) : "*")
      << " " << (effect.is_string() && !effect.get<std::string>().empty()
                     ? effect.get<std::string>() : "(nominal)")
      << ": fit error " << (step.is_object() ? Num(step.value("fit_error", json())) : "*")
      << ", validation error "
      << (step.is_object() ? Num(step.value("validation_error", json())) : "*") << "\n";
}

void PrintIdentification(const json& j, std::ostream& out) {
  absl::StatusOr<coordinator::identification::IdentificationResult> r =
      coordinator::identification::ResultFromJson(j);
  if (!r.ok()) {
    out << "identification: unreadable (" << r.status().message() << ")\n";
    return;
  }
  out << absl::StrFormat(
      "identification: validation error %.5f -> %.5f; effects: %s; %d steps, %d evaluations "
      "(sprung identify --study ID prints the table and writes the report)\n",
      r->initial_validation_error, r->final_validation_error,
      r->effects.empty() ? "none" : absl::StrJoin(r->effects, ", "),
      static_cast<int>(r->steps.size()), r->evaluations);
}

}  // namespace

void PrintResults(const v1::StudyResults& results, std::ostream& out) {
  for (const auto& a : results.analyses()) {
    // A running identification's state for a restart (docs/identification.md), not a result.
    if (a.kind() == "identification_resume") continue;
    const json j = json::parse(a.json());
    out << "\n";
    if (a.kind() == "weighting") {
      PrintWeighting(j, out);
    } else if (a.kind() == "doe") {
      PrintDoe(j, out);
    } else if (a.kind() == "sweep") {
      PrintSweep(j, out);
    } else if (a.kind() == "validation") {
      PrintValidation(j, out);
    } else if (a.kind() == "identification_step") {
      PrintIdentificationStep(j, out);
    } else if (a.kind() == "identification") {
      PrintIdentification(j, out);
    } else {
      out << a.kind() << ": " << j.dump() << "\n";
    }
  }
  for (const auto& d : results.decisions()) {
    out << "\n";
    PrintStoredDecision(json::parse(d.spec_json()), json::parse(d.ranking_json()), out);
  }
}

void PrintDecision(const v1::Decision& decision, std::ostream& out) {
  out << "TOPSIS weights:";
  for (int j = 0; j < decision.criteria_size(); ++j) {
    out << absl::StrFormat(" %s=%.4f", decision.criteria(j), decision.weights(j));
  }
  out << "\n" << absl::StrFormat("%4s %8s %10s", "rank", "eval", "closeness");
  for (const auto& c : decision.criteria()) out << absl::StrFormat(" %12s", c);
  out << "  parameters\n";
  for (const auto& r : decision.ranking()) {
    out << absl::StrFormat("%4d %8d %10.6f", r.rank(), r.eval_id(), r.closeness());
    for (double v : r.criteria()) out << absl::StrFormat(" %12.6g", v);
    out << " ";
    for (const auto& [k, v] : r.params()) out << " " << k << "=" << absl::StrFormat("%.6g", v);
    out << "\n";
  }
  if (decision.ranking_size() > 0) {
    out << "pick: eval " << decision.ranking(0).eval_id() << "\n";
  }
}

}  // namespace sprung::cli
