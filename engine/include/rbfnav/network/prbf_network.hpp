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
//
// Accuracy of value(): the truncation bound above plus the float kernel's
// rounding (kernels/gaussian_sums.hpp), about 1e-6 * max |y| with the
// default widths; value_truncated_f64() has the truncation error alone.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "rbfnav/base/geometry.hpp"
#include "rbfnav/network/neuron_layout.hpp"
#include "rbfnav/network/spatial_index.hpp"

namespace rbfnav {

/// The shared, immutable part of a network: the centres, the spatial index
/// over them, the two widths and the truncation radius.
class NetworkStructure {
 public:
  /// sigma_negative, sigma_positive: widths (map units, > 0) of neurons with
  /// y <= 0 and y > 0; tolerance: the relative truncation error eps; index:
  /// IndexKind::Lattice needs a lattice layout (it has one here). Takes the
  /// layout (moved in); the index refers to the structure's own copy, so a
  /// structure is neither copied nor moved: it is used in place
  /// (make_network_structure gives a shared_ptr).
  /// Throws std::invalid_argument unless 0 < tolerance < 1 and the widths
  /// and spacing are > 0 (cutoff_for_tolerance).
  NetworkStructure(NeuronLayout layout, double sigma_negative, double sigma_positive,
                   double tolerance, IndexKind index = IndexKind::Lattice);
  NetworkStructure(const NetworkStructure&) = delete;
  NetworkStructure& operator=(const NetworkStructure&) = delete;

  /// layout() and index(): valid while the structure lives.
  const NeuronLayout& layout() const { return layout_; }
  const SpatialIndex& index() const { return *index_; }
  IndexKind index_kind() const { return index_kind_; }
  /// w = 1 / (2 sigma^2), per map unit^2.
  double w_negative() const { return w_negative_; }
  double w_positive() const { return w_positive_; }
  double tolerance() const { return tolerance_; }
  /// The radius (map units) beyond which neurons are left out of the sums.
  double cutoff() const { return cutoff_; }
  /// The cutoff a structure with these widths, tolerance and lattice
  /// spacing gets (truncation.hpp), before building one. Map units.
  static double cutoff_for(double tolerance, double spacing, double sigma_negative, double sigma_positive);
  /// Bytes held: centres plus index (the part every run on the map shares).
  std::size_t memory_bytes() const;

 private:
  NeuronLayout layout_;
  IndexKind index_kind_;
  std::unique_ptr<SpatialIndex> index_;
  double w_negative_;
  double w_positive_;
  double tolerance_;
  double cutoff_;
};

/// Neurons gathered around an origin, laid out as the float kernels take
/// them: coordinates relative to the origin (so float keeps them exact to
/// about 1e-6 map units), widths and values.
struct Neighbourhood {
  std::uint64_t network_id = 0;       ///< the PrbfNetwork it was gathered from (0: none)
  /// Map units.
  Vec2 origin;
  /// Map units.
  double radius = 0.0;                ///< every neuron within it of origin
  std::uint64_t version = 0;          ///< the network's version when y and w were copied
  std::vector<std::uint32_t> index;   ///< neuron indices
  /// Copies: cx, cy in map units relative to origin, w per map unit^2.
  std::vector<float> cx, cy, w, y;    ///< SoA, index.size() each
  /// The same neurons as lattice rows, where the gather came from the
  /// lattice index of a complete layout (else lattice_count = 0): the first
  /// lattice_count entries above are rows row[r], from column col[r], len[r]
  /// long, in lattice cells relative to the lattice point lattice_base (map
  /// units); columns: the span of columns they cover. Those entries have
  /// index and y only (their cx, cy and w are not filled: the lattice
  /// kernels (lattice_gaussian_sums.hpp) take positions from the rows and
  /// widths from y's sign). The rest (the target neuron) are off the lattice.
  std::vector<std::int32_t> row, col;
  std::vector<std::uint32_t> len;
  Vec2 lattice_base;
  std::size_t lattice_count = 0;
  std::size_t columns = 0;
  /// Which gather filled it: unique in the process (0: none), so that a
  /// support's slots (EvalWorkspace::slot) are known to be its positions.
  std::uint64_t gathered = 0;
  std::size_t size() const { return index.size(); }
};

/// Scratch space for evaluations; reuse one per thread to avoid allocation.
/// Each call that takes one overwrites the fields it uses; what a call leaves
/// in it (support()'s index and phi) is valid until ws is used again.
struct EvalWorkspace {
  std::vector<Neighbour> hits;
  std::vector<IndexSpan> spans;
  Neighbourhood near;          ///< value() and support(): the cutoff ball of one point
  std::vector<std::uint32_t> index;  ///< support(): the neurons ...
  std::vector<double> phi;           ///< ... and their normalized weights
  std::vector<double> chord;         ///< support_in_f32(): each row's half chord ...
  std::vector<std::int64_t> span;    ///< ... and its first and last column within it
  std::vector<std::uint32_t> slot;   ///< support_in_f32(): each entry's position in the neighbourhood (support_in() empties it)
  std::uint64_t slot_gather = 0;     ///< the Neighbourhood::gathered that slot refers to
  std::size_t slot_size = 0;         ///< and its size then
  std::vector<float> g;
  Neighbourhood search;        ///< CandidateSearch: the shared gather, kept as a cache
  std::vector<float> qx, qy;   ///< CandidateSearch: admissible candidates, local coordinates
  std::vector<double> num, den;
  std::vector<double> extra_num, extra_den;  ///< CandidateSearch: the off-lattice neurons' part
  std::vector<float> lattice_scratch;        ///< the lattice kernels' scratch (the search's, support's; at least what each needs)
  std::vector<int> candidate;
};

class PrbfNetwork {
 public:
  /// y: one initial value per neuron of structure->layout() (else
  /// std::invalid_argument). The network owns y and shares the structure.
  PrbfNetwork(std::shared_ptr<const NetworkStructure> structure, std::vector<double> y);
  /// A copy is a distinct network: it gets its own id, so gathers of the
  /// original are never mistaken for its own. It copies y and shares the
  /// structure.
  PrbfNetwork(const PrbfNetwork& other);
  PrbfNetwork& operator=(const PrbfNetwork& other);
  PrbfNetwork(PrbfNetwork&&) noexcept = default;
  PrbfNetwork& operator=(PrbfNetwork&&) noexcept = default;

  /// Unique among the networks of this process.
  std::uint64_t id() const { return id_; }

  /// Valid while this network (or another owner of the structure) lives.
  const NetworkStructure& structure() const { return *structure_; }
  const std::shared_ptr<const NetworkStructure>& shared_structure() const { return structure_; }
  std::size_t size() const { return y_.size(); }

  double y(std::size_t i) const { return y_[i]; }
  /// size() values; valid until the network is assigned to, moved from or
  /// destroyed (set_y keeps it valid).
  std::span<const double> ys() const { return y_; }
  /// The width w_p in use (per map unit^2): it follows the sign of y_p.
  double w(std::size_t i) const {
    return y_[i] > 0.0 ? structure_->w_positive() : structure_->w_negative();
  }
  /// Sets y_p (and so w_p); bumps version().
  void set_y(std::size_t i, double value) {
    y_[i] = value;
    ++version_;
  }
  /// The values for many writes at once (a planner's): bumps version()
  /// once, now, so that gathers made before are stale; gather nothing
  /// before the writes are done. Valid as ys() is.
  std::span<double> ys_for_writing() {
    ++version_;
    return y_;
  }
  /// Changes with every set_y: gathered copies of y older than it are stale.
  std::uint64_t version() const { return version_; }
  double max_abs_y() const;
  /// Bytes of this run's own state (the y values).
  std::size_t memory_bytes() const { return y_.size() * sizeof(double); }

  /// V(x), x in map units, truncated to the neurons within cutoff(), float
  /// SIMD kernel. If no neuron is that close (x far outside the bounds), the
  /// y of the nearest.
  double value(Vec2 x, EvalWorkspace& ws) const;
  /// V at many points: out[i] = value(xs[i]); out must hold xs.size() values.
  void values(std::span<const Vec2> xs, std::span<double> out, EvalWorkspace& ws) const;
  /// V(x) truncated as value(), but summed in double (scalar): isolates the
  /// truncation error from the float rounding.
  double value_truncated_f64(Vec2 x, EvalWorkspace& ws) const;
  /// V(x) summed over every neuron in double: the reference for both.
  double value_dense(Vec2 x) const;
  /// The index of the neuron nearest to x.
  std::uint32_t nearest(Vec2 x) const { return structure_->index().nearest(x); }
  /// The truncated support of x into ws.index, with the normalized weights
  /// phi_p = g_p / sum g in ws.phi (the gradient of V in y); returns V(x).
  /// ws.index and ws.phi have the same length, and hold until ws is used again.
  double support(Vec2 x, EvalWorkspace& ws, double min_phi = 0.0) const;

  /// True if nb was gathered from this network, is current (no set_y
  /// since) and holds x's whole cutoff ball: then value_in and support_in
  /// may use it instead of a gather of their own.
  bool covers(const Neighbourhood& nb, Vec2 x) const;
  /// value(x) over the neurons of nb, which covers(nb, x) (a superset of
  /// x's cutoff ball, so the truncation bound holds): one gather, e.g. the
  /// greedy search's, serves several evaluations.
  double value_in(const Neighbourhood& nb, Vec2 x) const;
  /// support(x) over the neurons of nb, which covers(nb, x); ws.index and
  /// ws.phi as support() leaves them (nb.size() entries), or with
  /// min_phi > 0 only the entries with phi >= min_phi, in nb's order (a TD
  /// update's features: the rest would be dropped; V(x) is over all).
  double support_in(const Neighbourhood& nb, Vec2 x, EvalWorkspace& ws, double min_phi = 0.0) const;
  /// support_in(), with V(x) and the normalization from the float kernels'
  /// sums (value_in()'s accuracy) over nb's lattice rows within the cutoff
  /// of x (and the rest), rather than sums in double over all of nb: about
  /// the cost of one point's kernel call however large nb is (batched
  /// replay's, whose gathers hold a group's cutoff balls). The support
  /// (ws.index, ws.phi, ws.slot): the lattice neurons within the radius
  /// where phi >= min_phi can hold for either width (every one with
  /// phi >= min_phi, and some below), and the others with phi >= min_phi;
  /// min_phi >= the truncation tolerance (smaller ones keep at most the
  /// cutoff ball).
  double support_in_f32(const Neighbourhood& nb, Vec2 x, EvalWorkspace& ws, double min_phi) const;

  /// The PRBF sums of k points over the neurons of nb through the batched
  /// kernels (lattice rows and the rest): num[j] = sum y g, den[j] = sum g
  /// at the point (qx[j], qy[j]), in map units relative to nb.origin, so
  /// V = num / den where nb covers the point (den > 0). extra_num,
  /// extra_den: k doubles of scratch each; scratch: at least
  /// sums_scratch_floats(nb) floats. Reads
  /// only nb and the structure: any number of threads may call it at once,
  /// each with its own scratch.
  void sums_in(const Neighbourhood& nb, std::size_t k, const float* qx, const float* qy, double* num, double* den,
               double* extra_num, double* extra_den, float* scratch) const;
  static std::size_t sums_scratch_floats(const Neighbourhood& nb);
  /// The gradient rule's step over the support support_in(nb, x, ws, ...)
  /// last left in ws: y_p <- y_p + step phi_p(x), and the same in nb's
  /// copies, so nb stays current (covers() holds after it as before; a
  /// support from elsewhere, or nb not current: nb goes stale).
  void step_in(Neighbourhood& nb, const EvalWorkspace& ws, double step);

  /// Gathers every neuron within `radius` (map units) of `origin` into nb,
  /// replacing its contents. nb holds copies (no reference to the network);
  /// they go stale with set_y (see version()).
  void gather(Vec2 origin, double radius, Neighbourhood& nb, EvalWorkspace& ws) const;
  /// Recopies nb's y and w from the current values (after set_y calls).
  void refresh(Neighbourhood& nb) const;

 private:
  // One query's terms over nb's lattice rows (lattice_gaussian_terms_f32
  // with this network's spacing and widths): writes g if not null, *num if
  // not null, returns their sum. scratch: the kernel's, for nb's rows.
  double lattice_terms(const Neighbourhood& nb, Vec2 x, float* g, double* num, float* scratch) const;

  std::shared_ptr<const NetworkStructure> structure_;
  std::vector<double> y_;
  std::uint64_t version_ = 0;
  std::uint64_t id_;
};

/// Paper eq. 6: y_p = peak * exp(-|x_p - target|^2 / (2 sigma_target^2)).
/// layout.size() values, in neuron order; sigma_target in map units.
std::vector<double> bump_initial_values(const NeuronLayout& layout, Vec2 target, double peak,
                                        double sigma_target);

/// v_target * gamma^(|x - target| / step): the discounted value of a
/// straight, unobstructed path from x to the target in steps of `step`
/// (map units), which no path beats.
inline double straight_path_value(Vec2 x, Vec2 target, double v_target, double gamma, double step) {
  return v_target * std::pow(gamma, distance(x, target) / step);
}

/// Optimistic values: y_p = straight_path_value(x_p, ...), the
/// discounted value of a straight, unobstructed path to the target.
/// layout.size() values, in neuron order; step (R) in map units.
std::vector<double> optimistic_initial_values(const NeuronLayout& layout, Vec2 target,
                                              double v_target, double gamma, double step);

}  // namespace rbfnav
