#include "rbfnav/truncation.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rbfnav {

double lattice_tail_bound(double r, double h, double s) {
  const double a = h / std::numbers::sqrt2;
  const double extra = std::exp(-r * r / (2.0 * s * s));
  const double u0 = r - 2.0 * a;
  if (u0 < 0.0) return INFINITY;  // the integral bound needs r >= 2a
  const double lattice = 2.0 * std::numbers::pi / (h * h) *
                         (s * s * std::exp(-u0 * u0 / (2.0 * s * s)) +
                          a * s * std::sqrt(std::numbers::pi / 2.0) *
                              std::erfc(u0 / (s * std::numbers::sqrt2)));
  return lattice + extra;
}

double lattice_min_denominator(double h, double s_min) {
  return std::exp(-h * h / (4.0 * s_min * s_min));
}

double cutoff_for_tolerance(double eps, double h, double s_min, double s_max) {
  if (!(eps > 0.0 && eps < 1.0)) throw std::invalid_argument("tolerance must be in (0, 1)");
  if (!(h > 0.0 && s_min > 0.0 && s_max >= s_min)) throw std::invalid_argument("bad widths");
  const double d_min = lattice_min_denominator(h, s_min);
  auto ok = [&](double r) { return 2.0 * lattice_tail_bound(r, h, s_max) / d_min <= eps; };
  double hi = 2.0 * h;
  while (!ok(hi)) hi *= 2.0;
  double lo = hi / 2.0;
  while (hi - lo > 1e-3 * h) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace rbfnav
