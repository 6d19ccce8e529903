// How far the RBF sums may be cut off, and what that costs in accuracy.
//
// Setting. Centres on a square lattice of spacing h (plus any one extra
// neuron), every width w_p >= 1 / (2 s_max^2) and <= 1 / (2 s_min^2). The
// truncated value V'(x) sums only the neurons within the cutoff radius r of x.
//
// Tail of the denominator. Each lattice cell (side h, centred on its neuron)
// lies within a = h / sqrt(2) of its centre, so a sum over the centres with
// |x - x_p| >= r is bounded by an integral over the plane outside radius
// r - a, which gives (u0 = r - 2a, valid for u0 >= 0)
//
//   T(r) <= (2 pi / h^2) [ s^2 exp(-u0^2 / (2 s^2)) + a s sqrt(pi/2) erfc(u0 / (s sqrt 2)) ]
//           + exp(-r^2 / (2 s^2))               (the one extra neuron)
//
// with s = s_max.
//
// The error. For x inside the lattice's hull the nearest centre is within a,
// so the denominator D(x) >= D_min = exp(-h^2 / (4 s_min^2)). Writing
// N = N' + T_N and D = D' + T_D (the neglected parts, |T_N| <= Y T_D with
// Y = max_p |y_p|),
//
//   |V(x) - V'(x)| = |T_N - V'(x) T_D| / D(x) <= 2 Y T(r) / D_min.
//
// cutoff_for_tolerance() returns the smallest r (to 1e-3 h) with
// 2 T(r) / D_min <= eps, so that
//
//   |V(x) - V'(x)| <= eps * max_p |y_p|    for every x in the lattice's hull.
#pragma once

namespace rbfnav {

/// Upper bound on the sum of exp(-d^2 / (2 s^2)) over the centres at distance
/// d >= r from any point: a lattice of spacing h plus one extra neuron.
double lattice_tail_bound(double r, double h, double s);

/// Lower bound on the denominator inside the lattice's hull.
double lattice_min_denominator(double h, double s_min);

/// The cutoff radius for a relative tolerance eps (0 < eps < 1), lattice
/// spacing h and widths between s_min and s_max (map units).
double cutoff_for_tolerance(double eps, double h, double s_min, double s_max);

}  // namespace rbfnav
