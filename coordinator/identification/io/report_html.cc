#include "coordinator/identification/io/report_html.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace sprung::coordinator::identification {
namespace {

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::vector<double> Times(std::size_t n, double fs, double t0 = 0.0) {
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = t0 + static_cast<double>(k) / fs;
  return t;
}

}  // namespace

std::string SvgPlot(const std::string& title, const std::string& x_label,
                    const std::string& y_label, const std::vector<PlotSeries>& series, bool log_y,
                    int width, int height) {
  const double left = 70, right = 15, top = 28, bottom = 42;
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  const auto yv = [&](double y) { return log_y ? std::log10(y) : y; };
  for (const PlotSeries& s : series) {
    for (std::size_t k = 0; k < std::min(s.x.size(), s.y.size()); ++k) {
      if (log_y && !(s.y[k] > 0)) continue;
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      x0 = std::min(x0, s.x[k]);
      x1 = std::max(x1, s.x[k]);
      y0 = std::min(y0, yv(s.y[k]));
      y1 = std::max(y1, yv(s.y[k]));
    }
  }
  if (!(x1 > x0)) { x0 = 0; x1 = 1; }
  if (!(y1 > y0)) { y0 -= 1; y1 += 1; }
  const double pw = width - left - right, ph = height - top - bottom;
  const auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  const auto py = [&](double y) { return top + (1.0 - (yv(y) - y0) / (y1 - y0)) * ph; };
  std::string svg = absl::StrFormat(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
      "font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%%\" height=\"100%%\" "
      "fill=\"white\"/>\n<text x=\"%g\" y=\"16\" font-size=\"13\">%s</text>\n"
      "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" stroke=\"#888\"/>\n",
      width, height, left, Escape(title), left, top, pw, ph);
  for (int i = 0; i <= 4; ++i) {
    const double xv = x0 + (x1 - x0) * i / 4.0, yvv = y0 + (y1 - y0) * i / 4.0;
    absl::StrAppendFormat(&svg, "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%.3g</text>\n",
                          left + pw * i / 4.0, top + ph + 14, xv);
    absl::StrAppendFormat(&svg, "<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%s</text>\n",
                          left - 4, top + ph * (1 - i / 4.0) + 4,
                          log_y ? absl::StrFormat("1e%.1f", yvv) : absl::StrFormat("%.3g", yvv));
  }
  absl::StrAppendFormat(&svg, "<text x=\"%g\" y=\"%d\" text-anchor=\"middle\">%s</text>\n",
                        left + pw / 2, height - 6, Escape(x_label));
  absl::StrAppendFormat(&svg,
                        "<text x=\"12\" y=\"%g\" text-anchor=\"middle\" "
                        "transform=\"rotate(-90 12 %g)\">%s</text>\n",
                        top + ph / 2, top + ph / 2, Escape(y_label));
  int legend = 0;
  for (const PlotSeries& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    const std::size_t stride = std::max<std::size_t>(1, n / (s.points ? 1500 : 2000));
    std::string path;
    for (std::size_t k = 0; k < n; k += stride) {
      if ((log_y && !(s.y[k] > 0)) || !std::isfinite(s.y[k]) || !std::isfinite(s.x[k])) continue;
      if (s.points) {
        absl::StrAppendFormat(&path, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"1.2\"/>", px(s.x[k]),
                              py(s.y[k]));
      } else {
        absl::StrAppendFormat(&path, "%s%.1f,%.1f ", path.empty() ? "M" : "L", px(s.x[k]),
                              py(s.y[k]));
      }
    }
    if (s.points) {
      absl::StrAppendFormat(&svg, "<g fill=\"%s\" fill-opacity=\"0.5\">%s</g>\n", s.color, path);
    } else {
      absl::StrAppendFormat(&svg, "<path d=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"1\"/>\n",
                            path, s.color);
    }
    absl::StrAppendFormat(&svg,
                          "<rect x=\"%g\" y=\"%g\" width=\"10\" height=\"3\" fill=\"%s\"/>"
                          "<text x=\"%g\" y=\"%g\">%s</text>\n",
                          left + pw - 170, top + 10 + 14 * legend, s.color, left + pw - 155,
                          top + 14 + 14 * legend, Escape(s.label));
    ++legend;
  }
  svg += "</svg>\n";
  return svg;
}

std::vector<std::pair<std::string, std::string>> ReportFigures(const IdentificationResult& r,
                                                               const std::string& label) {
  std::vector<std::pair<std::string, std::string>> figures;
  if (r.steps.empty()) return figures;
  const Step& first = r.steps.front();
  const Step& last = r.steps.back();
  const Diagnosis& a = first.diagnosis;
  const Diagnosis& b = last.diagnosis;
  const double fs = a.sample_rate;
  std::vector<PlotSeries> overlay = {
      {"measured", Times(a.validation_measured.size(), fs), a.validation_measured, "#000000"},
      {"nominal model", Times(a.validation_simulated.size(), fs), a.validation_simulated,
       "#d62728"}};
  if (r.steps.size() > 1) {
    overlay.push_back({"final model", Times(b.validation_simulated.size(), fs),
                       b.validation_simulated, "#1f77b4"});
  }
  figures.push_back({"overlay", SvgPlot("Validation window: measured and simulated",
                                        "time in window (s)", label, overlay)});
  std::vector<PlotSeries> spectrum = {{"measured", a.frequency, a.measured_psd, "#000000"},
                                      {"residual, nominal", a.frequency, a.residual_psd, "#d62728"}};
  if (r.steps.size() > 1) {
    spectrum.push_back({"residual, final", b.frequency, b.residual_psd, "#1f77b4"});
  }
  figures.push_back({"spectrum", SvgPlot("Residual spectrum (fit window, Welch)", "frequency (Hz)",
                                         "PSD", spectrum, true)});
  for (const auto& [key, use_velocity] : {std::pair<std::string, bool>{"restoring_deflection", false},
                                          {"restoring_velocity", true}}) {
    if (a.deflection.empty()) continue;
    std::vector<PlotSeries> s = {{"nominal residual", use_velocity ? a.velocity : a.deflection,
                                  a.residual, "#d62728", true}};
    if (r.steps.size() > 1) {
      s.push_back({"final residual", use_velocity ? b.velocity : b.deflection, b.residual,
                   "#1f77b4", true});
    }
    figures.push_back({key, SvgPlot(absl::StrCat("Restoring-force view: residual against ",
                                                 use_velocity ? "velocity" : "deflection"),
                                    use_velocity ? "connection rate (m/s)" : "connection deflection (m)",
                                    absl::StrCat("residual ", label), s)});
  }
  return figures;
}

namespace {

// "(nominal)", the effect added, or "removed effect" for a backward-elimination step.
std::string StepLabel(const Step& s) {
  if (s.effect.empty()) return "(nominal)";
  return s.removed ? absl::StrCat("removed ", s.effect) : s.effect;
}

// The remaining-structure verdict and, when fitted, the force map's node values (N) with its
// profiles along the deflection and the rate.
std::string RemainingHtml(const RemainingStructure& st) {
  if (st.summary.empty()) return "";
  std::string html = absl::StrCat("<h2>What remains</h2>\n<p>", Escape(st.summary), "</p>\n");
  const ResidualForceMap& m = st.map;
  if (!st.mapped || m.force.empty()) return html;
  html += "<p>Non-parametric force at the sites (N), deflection down, rate across; the last "
          "column and row are the profiles weighted by the samples.</p>\n<table><tr><th>x (mm) "
          "\\ v (m/s)</th>";
  for (double v : m.rate) absl::StrAppendFormat(&html, "<th>%.3g</th>", v);
  html += "<th>profile</th></tr>\n";
  for (std::size_t i = 0; i < m.force.size(); ++i) {
    absl::StrAppendFormat(&html, "<tr><th>%.3g</th>", 1e3 * m.deflection[i]);
    for (double f : m.force[i]) absl::StrAppendFormat(&html, "<td>%.0f</td>", f);
    absl::StrAppendFormat(&html, "<td>%.0f</td></tr>\n",
                          i < m.by_deflection.size() ? m.by_deflection[i] : 0.0);
  }
  html += "<tr><th>profile</th>";
  for (double f : m.by_rate) absl::StrAppendFormat(&html, "<td>%.0f</td>", f);
  html += "<td></td></tr>\n</table>\n";
  return html;
}

}  // namespace

std::string ReportHtml(const IdentificationResult& r, const std::string& label,
                       const std::string& note) {
  std::string html = absl::StrCat(
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Identification: ",
      Escape(r.name),
      "</title><style>body{font-family:sans-serif;max-width:1000px;margin:2em auto}"
      "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;"
      "text-align:right}th{background:#eee}td.l{text-align:left}</style></head><body>\n<h1>"
      "Identification: ",
      Escape(r.name), "</h1>\n<p>", Escape(note), "</p>\n");
  absl::StrAppendFormat(&html,
                        "<p>Validation error %.4f (nominal) &rarr; %.4f (final); effects added: %s; "
                        "%d evaluations.</p>\n",
                        r.initial_validation_error, r.final_validation_error,
                        r.effects.empty() ? "none" : Escape(absl::StrJoin(r.effects, ", ")),
                        r.evaluations);
  html += RemainingHtml(r.structure);
  html += "<h2>Steps</h2>\n<table><tr><th>step</th><th>effect</th><th>fit error</th><th>"
          "validation error</th><th>BIC</th><th>&Delta;BIC</th><th>k</th></tr>\n";
  for (const Step& s : r.steps) {
    absl::StrAppendFormat(&html,
                          "<tr><td>%d</td><td class=l>%s</td><td>%.4f</td><td>%.4f</td><td>%.1f"
                          "</td><td>%.1f</td><td>%d</td></tr>\n",
                          s.index, Escape(StepLabel(s)), s.fit.fit_error, s.fit.validation_error, s.fit.bic, s.delta_bic, s.fit.k);
  }
  html += "</table>\n<h2>Plots</h2>\n";
  for (const auto& [key, svg] : ReportFigures(r, label)) html += absl::StrCat("<div>", svg, "</div>\n");
  for (const Step& s : r.steps) {
    absl::StrAppendFormat(&html, "<h2>Step %d: %s</h2>\n<p>%s</p>\n<table><tr><th>parameter</th>"
                          "<th>value</th><th>std error</th><th>bounds</th><th>moved</th></tr>\n",
                          s.index, s.effect.empty() ? "nominal model" : Escape(StepLabel(s)),
                          Escape(s.description));
    for (const ParameterEstimate& p : s.fit.parameters) {
      std::string moved;
      for (const auto& [name, rel] : s.moved) {
        if (name == p.name) moved = absl::StrFormat("%+.1f %%", 100 * rel);
      }
      absl::StrAppendFormat(&html,
                            "<tr><td class=l>%s</td><td>%.6g</td><td>%.3g</td><td>[%.4g, %.4g]"
                            "</td><td>%s</td></tr>\n",
                            Escape(p.name), p.value, p.std_error, p.lower, p.upper, moved);
    }
    html += "</table>\n";
    if (!s.fit.constraints.empty()) {
      html += "<table><tr><th>constraint</th><th>value</th><th>bound</th><th>violation</th></tr>\n";
      for (const LimitCheck& c : s.fit.constraints) {
        absl::StrAppendFormat(&html,
                              "<tr><td class=l>%s</td><td>%.6g</td><td>%s %.6g</td><td>%.3g</td>"
                              "</tr>\n",
                              Escape(c.name), c.value, c.at_least ? "&ge;" : "&le;", c.bound,
                              c.violation);
      }
      html += "</table>\n";
    }
    for (const std::string& w : s.fit.warnings) html += absl::StrCat("<p>&#9888; ", Escape(w), "</p>\n");
    if (s.candidates.empty()) continue;
    html += "<table><tr><th>candidate</th><th>explained</th><th>refit fit error</th><th>"
            "refit validation</th><th>&Delta;BIC</th><th>verdict</th></tr>\n";
    for (const CandidateScore& c : s.candidates) {
      absl::StrAppendFormat(&html,
                            "<tr><td class=l>%s</td><td>%.1f %%</td><td>%s</td><td>%s</td><td>%s"
                            "</td><td class=l>%s</td></tr>\n",
                            Escape(c.effect), 100 * c.explained,
                            c.refitted ? absl::StrFormat("%.4f", c.fit_error) : "",
                            c.refitted ? absl::StrFormat("%.4f", c.validation_error) : "",
                            c.refitted ? absl::StrFormat("%.1f", c.delta_bic) : "",
                            Escape(c.verdict));
    }
    html += "</table>\n";
  }
  html += "</body></html>\n";
  return html;
}

}  // namespace sprung::coordinator::identification
