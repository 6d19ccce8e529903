// How far the RBF sums may be cut off, and what that costs in accuracy.
//
// Setting. Centres on a square lattice of spacing h (plus any one extra
// neuron), every width w_p >= 1 / (2 s_max^2) and <= 1 / (2 s_min^2). The
// truncated value V'(x) sums only the neurons within the cutoff radius r of x.
//
// Tail of the denominator. Take x in the lattice cell C = [0, h]^2 (any
// cell, by symmetry). A lattice point p is left out only if |x - p| >= r,
// so only if its farthest distance to C reaches r, and then its term is at
// most f(max(r, its nearest distance to C)), f(d) = exp(-d^2 / (2 s^2)),
// s = s_max. T(r) sums these over the points of a window around C; the
// points beyond it are covered by an integral over the lattice's cells
// (each cell lies within a = h / sqrt(2) of its centre; u0 = rho - 2a):
//
//   T_far(rho) <= (2 pi / h^2) [ s^2 exp(-u0^2 / (2 s^2)) + a s sqrt(pi/2) erfc(u0 / (s sqrt 2)) ]
//
// and the one extra neuron adds at most f(r).
//
// The denominator. For x inside the lattice's hull, the 4 x 4 lattice points
// around its cell are within 2 sqrt(2) h <= r (the four corners within
// sqrt(2) h, for smaller cutoffs), each with a width at most w_max =
// 1 / (2 s_min^2), so D(x) >= D_min = min over the cell of the sum of their
// exp(-w_max |x - c|^2) (taken on a 200 x 200 grid less a Lipschitz margin).
// Writing N = N' + T_N and D = D' + T_D (the neglected parts, |T_N| <= Y T_D
// with Y = max_p |y_p|),
//
//   |V(x) - V'(x)| = |T_N - V'(x) T_D| / D(x) <= 2 Y T(r) / D_min.
//
// cutoff_for_tolerance() returns the smallest r (to 1e-3 h) with
// 2 T(r) / D_min <= eps, so that
//
//   |V(x) - V'(x)| <= eps * max_p |y_p|    for every x in the lattice's hull,
//
// and for any sum over a superset of the cutoff ball (the shared gathers).
//
// Lengths (r, h, s) in map units.
//
// Thread safety: pure functions.
#pragma once

namespace rbfnav {

/// Upper bound on the sum of exp(-d^2 / (2 s^2)) over the centres at distance
/// d >= r from any point: a lattice of spacing h plus one extra neuron.
double lattice_tail_bound(double r, double h, double s);

/// The integral part alone: the lattice points at distance >= r (r >= h sqrt 2).
double lattice_tail_integral_bound(double r, double h, double s);

/// Lower bound on the denominator inside the lattice's hull, from the
/// (2 ring) x (2 ring) lattice points around the query's cell (ring 1: its
/// four corners; those points must lie within the cutoff: sqrt(2) h ring).
double lattice_min_denominator(double h, double s_min, int ring = 1);

/// The cutoff radius for a relative tolerance eps (0 < eps < 1), lattice
/// spacing h and widths between s_min and s_max (map units); returns map
/// units. Throws std::invalid_argument unless 0 < eps < 1, h > 0 and
/// 0 < s_min <= s_max; std::domain_error if no cutoff within 512 lattice
/// cells meets eps, or the denominator's bound underflows (widths far too
/// wide or too narrow for the spacing): the search always ends.
double cutoff_for_tolerance(double eps, double h, double s_min, double s_max);

}  // namespace rbfnav
