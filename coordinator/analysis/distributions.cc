#include "coordinator/analysis/distributions.h"

#include <cmath>
#include <exception>
#include <limits>

#include "boost/math/distributions/fisher_f.hpp"
#include "boost/math/distributions/students_t.hpp"

namespace sprung::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// boost/math reports domain errors by throwing; the arguments are checked first so that
// should not happen, and the catch keeps any exception from crossing our interface.
double StudentTwoSidedP(double t, int df) {
  if (df < 1 || std::isnan(t)) return kNaN;
  if (std::isinf(t)) return 0.0;
  try {
    const boost::math::students_t dist(df);
    return 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(t)));
  } catch (const std::exception&) {
    return kNaN;
  }
}

double StudentQuantile(double p, int df) {
  if (df < 1 || !(p > 0 && p < 1)) return kNaN;
  try {
    return boost::math::quantile(boost::math::students_t(df), p);
  } catch (const std::exception&) {
    return kNaN;
  }
}

double FisherUpperP(double f, int df1, int df2) {
  if (df1 < 1 || df2 < 1 || std::isnan(f) || f < 0) return kNaN;
  if (std::isinf(f)) return 0.0;
  try {
    const boost::math::fisher_f dist(df1, df2);
    return boost::math::cdf(boost::math::complement(dist, f));
  } catch (const std::exception&) {
    return kNaN;
  }
}

}  // namespace sprung::analysis
