// The probabilistic (normalized Gaussian) RBF network that holds V(x)
// (paper eq. 5):
//
//   V(x) = sum_p y_p g_p(x) / sum_p g_p(x),   g_p(x) = exp(-w_p |x - x_p|^2),
//   w_p  = 1 / (2 sigma_p^2),  sigma_p = sigma_positive if y_p > 0 else sigma_negative.
//
// The centres and the spatial index are a NetworkStructure, immutable and
// shared by every run on a map; a PrbfNetwork adds one run's own state: the
// y_p and the widths that follow their signs.
//
// value() sums only the neurons within structure().cutoff() of x (a radius
// query on the index); value_dense() sums all of them. truncation.hpp gives
// the bound: |value(x) - value_dense(x)| <= tolerance * max_p |y_p| for x in
// the lattice's hull (the map's bounds).
//
// Thread safety: const members may run concurrently, each thread with its own
// EvalWorkspace; set_y() needs exclusive access.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "rbfnav/neuron_layout.hpp"
#include "rbfnav/spatial_index.hpp"

namespace rbfnav {

/// The shared, immutable part of a network.
class NetworkStructure {
 public:
  /// sigma_negative, sigma_positive: widths (map units, > 0) of neurons with
  /// y <= 0 and y > 0; tolerance: the relative truncation error eps.
  NetworkStructure(NeuronLayout layout, double sigma_negative, double sigma_positive,
                   double tolerance);

  const NeuronLayout& layout() const { return layout_; }
  const SpatialIndex& index() const { return *index_; }
  double w_negative() const { return w_negative_; }
  double w_positive() const { return w_positive_; }
  double tolerance() const { return tolerance_; }
  /// The radius (map units) beyond which neurons are left out of the sums.
  double cutoff() const { return cutoff_; }

 private:
  NeuronLayout layout_;
  std::unique_ptr<SpatialIndex> index_;
  double w_negative_;
  double w_positive_;
  double tolerance_;
  double cutoff_;
};

/// Scratch space for evaluations; reuse one per thread to avoid allocation.
struct EvalWorkspace {
  std::vector<Neighbour> hits;
  std::vector<std::uint32_t> index;   ///< the support of the last gather
  std::vector<double> cx, cy, w, y;   ///< its SoA copy, as the kernels take it
  std::vector<double> phi;            ///< normalized weights, from support()
};

class PrbfNetwork {
 public:
  /// y: one initial value per neuron of structure->layout().
  PrbfNetwork(std::shared_ptr<const NetworkStructure> structure, std::vector<double> y);

  const NetworkStructure& structure() const { return *structure_; }
  const std::shared_ptr<const NetworkStructure>& shared_structure() const { return structure_; }
  std::size_t size() const { return y_.size(); }

  double y(std::size_t i) const { return y_[i]; }
  std::span<const double> ys() const { return y_; }
  /// The width w_p currently in use (it follows the sign of y_p).
  double w(std::size_t i) const { return w_[i]; }
  /// Sets y_p, and w_p from its sign.
  void set_y(std::size_t i, double value);
  double max_abs_y() const;

  /// V(x), truncated to the neurons within cutoff(). If none is (x far
  /// outside the bounds), the y of the nearest neuron.
  double value(Vec2 x, EvalWorkspace& ws) const;
  /// V at many points: out[i] = value(xs[i]).
  void values(std::span<const Vec2> xs, std::span<double> out, EvalWorkspace& ws) const;
  /// V(x) summed over every neuron: the reference for value().
  double value_dense(Vec2 x) const;
  /// The index of the neuron nearest to x.
  std::uint32_t nearest(Vec2 x) const { return structure_->index().nearest(x); }
  /// Gathers the truncated support of x into ws.index, with the normalized
  /// weights phi_p = g_p / sum g in ws.phi (the gradient of V in y); returns V(x).
  double support(Vec2 x, EvalWorkspace& ws) const;

 private:
  void gather(Vec2 x, EvalWorkspace& ws) const;

  std::shared_ptr<const NetworkStructure> structure_;
  std::vector<double> y_;
  std::vector<double> w_;
};

/// Paper eq. 6: y_p = peak * exp(-|x_p - target|^2 / (2 sigma_target^2)).
std::vector<double> bump_initial_values(const NeuronLayout& layout, Vec2 target, double peak,
                                        double sigma_target);

/// Optimistic values: y_p = v_target * gamma^(|x_p - target| / step), the
/// discounted value of a straight, unobstructed path to the target.
std::vector<double> optimistic_initial_values(const NeuronLayout& layout, Vec2 target,
                                              double v_target, double gamma, double step);

}  // namespace rbfnav
