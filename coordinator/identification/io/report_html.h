// A self-contained HTML report of an identification run: the error table per step, each
// step's parameters with standard errors and candidate ranking, and inline SVG plots (fit
// overlays on the validation window, residual spectra, restoring-force views). Pure; thread-safe.
#ifndef SPRUNG_COORDINATOR_IDENTIFICATION_IO_REPORT_HTML_H_
#define SPRUNG_COORDINATOR_IDENTIFICATION_IO_REPORT_HTML_H_

#include <string>
#include <vector>

#include "coordinator/identification/identify.h"

namespace sprung::coordinator::identification {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  std::string color;
  bool points = false;  // scatter instead of a line
};

// An SVG plot (width x height px) of the series; log_y plots log10 of positive values.
std::string SvgPlot(const std::string& title, const std::string& x_label,
                    const std::string& y_label, const std::vector<PlotSeries>& series,
                    bool log_y = false, int width = 640, int height = 300);

// The named SVG figures of a run: "overlay", "spectrum", "restoring_deflection",
// "restoring_velocity" (first and last step on each).
std::vector<std::pair<std::string, std::string>> ReportFigures(const IdentificationResult& r,
                                                               const std::string& output_label);

std::string ReportHtml(const IdentificationResult& result, const std::string& output_label,
                       const std::string& note);

}  // namespace sprung::coordinator::identification

#endif  // SPRUNG_COORDINATOR_IDENTIFICATION_IO_REPORT_HTML_H_
