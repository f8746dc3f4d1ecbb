#include "cli/study_output.h"

#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "proto/json/study_json.h"
#include "worker/service/convert.h"

namespace sprung::cli {
namespace {

// CSV field: quoted when it holds a comma, quote or newline.
std::string Csv(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string Num(double v) { return absl::StrFormat("%.10g", v); }

template <typename Map>
std::set<std::string> Keys(const Map& m) {
  std::set<std::string> out;
  for (const auto& [k, v] : m) out.insert(k);
  return out;
}

// A study's generation for people: -1 (none finished yet) is shown as "-".
std::string GenerationText(int generation) {
  return generation < 0 ? "-" : absl::StrCat(generation);
}

}  // namespace

void PrintStudyTable(const std::vector<v1::Study>& studies, std::ostream& out) {
  out << absl::StrFormat("%-20s %-10s %-24s %12s %6s\n", "ID", "STATE", "NAME", "EVALUATIONS",
                         "GEN");
  for (const auto& s : studies) {
    out << absl::StrFormat("%-20s %-10s %-24s %12s %6s\n", s.id(), study_json::StateName(s.state()),
                           s.name().substr(0, 24),
                           absl::StrFormat("%d/%d", s.evaluations_done(), s.evaluations_total()),
                           GenerationText(s.generation()));
  }
}

void PrintStudyDetails(const v1::Study& s, std::ostream& out) {
  out << "study        " << s.id() << "\n"
      << "name         " << s.name() << "\n"
      << "owner        " << s.owner() << "\n"
      << "state        " << study_json::StateName(s.state()) << " (" << s.message() << ")\n"
      << "model        " << worker::ModelName(s.spec().model()) << "\n"
      << "evaluations  " << s.evaluations_done() << " of " << s.evaluations_total() << ", "
      << s.evaluations_failed() << " failed\n"
      << "generation   " << GenerationText(s.generation()) << "\n";
  out << "variables   ";
  for (const auto& v : s.spec().variables()) {
    out << " " << v.name() << " [" << Num(v.lower()) << ", " << Num(v.upper()) << "]";
  }
  out << "\nobjectives  ";
  for (const auto& o : s.spec().objectives()) {
    out << " " << o.name() << " (" << (o.sense() == v1::Objective::MAXIMIZE ? "max" : "min")
        << " " << o.metric().kind() << " of " << o.metric().output() << ")";
  }
  out << "\n";
}

std::string ProgressLine(const v1::ProgressEvent& e) {
  std::ostringstream line;
  line << study_json::StateName(e.state()) << "  gen " << GenerationText(e.generation()) << "  "
       << e.evaluations_done()
       << "/" << e.evaluations_total() << " evals";
  if (e.evaluations_failed() > 0) line << "  " << e.evaluations_failed() << " failed";
  if (e.has_best_objective()) line << "  best " << Num(e.best_objective());
  if (e.front_size() > 0 && !e.has_best_objective()) {
    line << "  front " << e.front_size() << "  hv " << Num(e.hypervolume());
  }
  if (e.evaluations_per_second() > 0) {
    line << "  " << absl::StrFormat("%.0f", e.evaluations_per_second()) << " eval/s  eta "
         << absl::StrFormat("%.0f", e.eta_seconds()) << "s";
  }
  if (!e.message().empty()) line << "  " << e.message();
  return line.str();
}

void PrintFrontCsv(const v1::ParetoFront& f, std::ostream& out) {
  std::set<std::string> params, metrics;
  for (const auto& p : f.points()) {
    for (const auto& k : Keys(p.params())) params.insert(k);
    for (const auto& k : Keys(p.metrics())) metrics.insert(k);
  }
  out << "eval_id";
  for (const auto& k : params) out << "," << Csv(k);
  for (const auto& k : metrics) out << "," << Csv(k);
  out << "\n";
  for (const auto& p : f.points()) {
    out << p.eval_id();
    for (const auto& k : params) out << "," << (p.params().count(k) ? Num(p.params().at(k)) : "");
    for (const auto& k : metrics) {
      out << "," << (p.metrics().count(k) ? Num(p.metrics().at(k)) : "");
    }
    out << "\n";
  }
}

void PrintFrontTable(const v1::ParetoFront& f, std::ostream& out) {
  out << "generation " << f.generation() << ", " << f.points_size() << " points";
  if (f.objective_names_size() > 1) out << ", hypervolume " << Num(f.hypervolume());
  out << "\n";
  std::set<std::string> params;
  for (const auto& p : f.points()) {
    for (const auto& k : Keys(p.params())) params.insert(k);
  }
  out << absl::StrFormat("%8s", "EVAL");
  for (const auto& k : params) out << absl::StrFormat(" %14s", k.substr(0, 14));
  for (const auto& k : f.objective_names()) out << absl::StrFormat(" %14s", k.substr(0, 14));
  out << "\n";
  for (const auto& p : f.points()) {
    out << absl::StrFormat("%8d", p.eval_id());
    for (const auto& k : params) {
      out << absl::StrFormat(" %14s", p.params().count(k) ? Num(p.params().at(k)) : "");
    }
    for (double v : p.objectives()) out << absl::StrFormat(" %14s", Num(v));
    out << "\n";
  }
}

void PrintEvaluationsCsv(const std::vector<v1::StoredEvaluation>& evaluations,
                         std::ostream& out) {
  std::set<std::string> params, metrics;
  for (const auto& e : evaluations) {
    for (const auto& k : Keys(e.params())) params.insert(k);
    for (const auto& k : Keys(e.metrics())) metrics.insert(k);
  }
  out << "eval_id,generation,island,status";
  for (const auto& k : params) out << "," << Csv(k);
  for (const auto& k : metrics) out << "," << Csv(k);
  out << ",worker,sim_ms,error\n";
  for (const auto& e : evaluations) {
    out << e.eval_id() << "," << e.generation() << "," << e.island() << "," << e.status();
    for (const auto& k : params) out << "," << (e.params().count(k) ? Num(e.params().at(k)) : "");
    for (const auto& k : metrics) {
      out << "," << (e.metrics().count(k) ? Num(e.metrics().at(k)) : "");
    }
    out << "," << Csv(e.worker()) << "," << Num(e.sim_ms()) << "," << Csv(e.error()) << "\n";
  }
}

}  // namespace sprung::cli
