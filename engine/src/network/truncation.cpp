#include "rbfnav/network/truncation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rbfnav/base/csv_format.hpp"

namespace rbfnav {

double lattice_tail_integral_bound(double r, double h, double s) {
  const double a = h / std::numbers::sqrt2;
  const double u0 = r - 2.0 * a;
  if (u0 < 0.0) return INFINITY;  // the integral bound needs r >= 2a
  return 2.0 * std::numbers::pi / (h * h) *
         (s * s * std::exp(-u0 * u0 / (2.0 * s * s)) +
          a * s * std::sqrt(std::numbers::pi / 2.0) * std::erfc(u0 / (s * std::numbers::sqrt2)));
}

double lattice_tail_bound(double r, double h, double s) {
  auto f = [s](double d) { return std::exp(-d * d / (2.0 * s * s)); };
  // The query x lies in some lattice cell; by symmetry take C = [0, h]^2 and
  // the lattice points p = (i h, j h). p can be in the tail only if its
  // farthest distance to C reaches r; it then adds at most f(max(r, its
  // nearest distance to C)). Points outside the window |i|, |j| <= m are
  // farther than (m - 1) h from all of C: the integral bound covers them.
  const long m = static_cast<long>(std::ceil(r / h)) + 8;
  double sum = 0.0;
  for (long i = -m; i <= m; ++i)
    for (long j = -m; j <= m; ++j) {
      const double px = i * h, py = j * h;
      const double nx = std::max({0.0 - px, 0.0, px - h}), ny = std::max({0.0 - py, 0.0, py - h});
      const double fx = std::max(std::abs(px), std::abs(px - h)), fy = std::max(std::abs(py), std::abs(py - h));
      if (std::hypot(fx, fy) < r) continue;
      sum += f(std::max(r, std::hypot(nx, ny)));
    }
  return sum + lattice_tail_integral_bound((m - 1) * h, h, s) + f(r);  // + the extra neuron
}

double lattice_min_denominator(double h, double s_min, int ring) {
  // The lattice points of the (2 ring) x (2 ring) block around x's cell
  // (ring 1: its four corners) alone give D(x) >= S(x) = the sum of their
  // exp(-w |x - c|^2), w = 1 / (2 s_min^2) the narrowest width. S's minimum
  // over the cell: on a G x G grid, less its Lipschitz bound times the
  // largest distance to a grid point. A term at distance d has |grad| =
  // 2 w d exp(-w d^2), at most sqrt(2 w / e) (at d = 1 / sqrt(2 w)), and
  // decreasing beyond: for a point at least d_near from the cell, the value
  // at max(d_near, 1 / sqrt(2 w)).
  const double w = 1.0 / (2.0 * s_min * s_min);
  const int g = 200;
  double lowest = INFINITY;
  for (int a = 0; a <= g; ++a)
    for (int b = 0; b <= g; ++b) {
      const double x = h * a / g, y = h * b / g;
      double sum = 0.0;
      for (int i = 1 - ring; i <= ring; ++i)
        for (int j = 1 - ring; j <= ring; ++j) {
          const double dx = x - i * h, dy = y - j * h;
          sum += std::exp(-w * (dx * dx + dy * dy));
        }
      lowest = std::min(lowest, sum);
    }
  double lipschitz = 0.0;
  for (int i = 1 - ring; i <= ring; ++i)
    for (int j = 1 - ring; j <= ring; ++j) {
      const double nx = std::max({-i * h, 0.0, i * h - h}), ny = std::max({-j * h, 0.0, j * h - h});
      const double d = std::max(std::hypot(nx, ny), 1.0 / std::sqrt(2.0 * w));
      lipschitz += 2.0 * w * d * std::exp(-w * d * d);
    }
  const double gap = h / g / std::numbers::sqrt2;
  return std::max(lowest - lipschitz * gap, std::exp(-h * h / (4.0 * s_min * s_min)));
}

double cutoff_for_tolerance(double eps, double h, double s_min, double s_max) {
  if (!(eps > 0.0 && eps < 1.0)) throw std::invalid_argument("tolerance must be in (0, 1)");
  if (!(h > 0.0 && s_min > 0.0 && s_max >= s_min)) throw std::invalid_argument("bad widths");
  // The search is bounded: past kMaxCells lattice cells a sum would hold
  // millions of neurons (the widths are far too wide for the spacing), and
  // a denominator that underflows (far too narrow) bounds nothing.
  constexpr double kMaxCells = 512.0;
  auto smallest = [&](double d_min) {
    if (!(d_min > 0.0) || !std::isfinite(d_min))
      throw std::domain_error("the narrowest width " + format_double(s_min) + " is too narrow for lattice spacing " +
                              format_double(h) + ": between the lattice points the sum of the Gaussians underflows, "
                              "so no cutoff bounds the truncation error");
    auto ok = [&](double r) { return 2.0 * lattice_tail_bound(r, h, s_max) / d_min <= eps; };
    double hi = 2.0 * h;
    while (!ok(hi)) {
      if (hi > kMaxCells * h)
        throw std::domain_error("no cutoff within " + std::to_string(static_cast<int>(kMaxCells)) +
                                " lattice cells keeps the truncation error below " + format_double(eps) +
                                " with the widest width " + format_double(s_max) + " on lattice spacing " +
                                format_double(h) + ": the widths are too wide for the spacing");
      hi *= 2.0;
    }
    double lo = h;
    while (hi - lo > 1e-3 * h) {
      const double mid = 0.5 * (lo + hi);
      (ok(mid) ? hi : lo) = mid;
    }
    return hi;
  };
  // The 4 x 4 block's bound holds where the cutoff keeps all of it (every
  // point within 2 sqrt(2) h); else the four corners' (within sqrt(2) h).
  const double r2 = smallest(lattice_min_denominator(h, s_min, 2));
  if (r2 >= 2.0 * std::numbers::sqrt2 * h) return r2;
  return std::max(smallest(lattice_min_denominator(h, s_min, 1)), std::numbers::sqrt2 * h);
}

}  // namespace rbfnav
