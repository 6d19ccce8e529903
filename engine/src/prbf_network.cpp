#include "rbfnav/prbf_network.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include "rbfnav/kernels/gaussian_sums.hpp"
#include "rbfnav/truncation.hpp"

namespace rbfnav {

NetworkStructure::NetworkStructure(NeuronLayout layout, double sigma_negative,
                                   double sigma_positive, double tolerance, IndexKind index)
    : layout_(std::move(layout)),
      index_kind_(index),
      index_(index == IndexKind::Lattice ? make_lattice_index(layout_) : make_kdtree_index(layout_)),
      w_negative_(1.0 / (2.0 * sigma_negative * sigma_negative)),
      w_positive_(1.0 / (2.0 * sigma_positive * sigma_positive)),
      tolerance_(tolerance),
      cutoff_(cutoff_for(tolerance, layout_.lattice().spacing, sigma_negative, sigma_positive)) {}

double NetworkStructure::cutoff_for(double tolerance, double spacing, double sigma_negative, double sigma_positive) {
  return cutoff_for_tolerance(tolerance, spacing, std::min(sigma_negative, sigma_positive),
                              std::max(sigma_negative, sigma_positive));
}

std::size_t NetworkStructure::memory_bytes() const {
  return layout_.memory_bytes() + index_->memory_bytes();
}

namespace {
std::uint64_t new_network_id() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

PrbfNetwork::PrbfNetwork(const PrbfNetwork& other)
    : structure_(other.structure_), y_(other.y_), version_(other.version_), id_(new_network_id()) {}

PrbfNetwork& PrbfNetwork::operator=(const PrbfNetwork& other) {
  structure_ = other.structure_;
  y_ = other.y_;
  version_ = other.version_;
  id_ = new_network_id();
  return *this;
}

PrbfNetwork::PrbfNetwork(std::shared_ptr<const NetworkStructure> structure, std::vector<double> y)
    : structure_(std::move(structure)), y_(std::move(y)), id_(new_network_id()) {
  if (y_.size() != structure_->layout().size())
    throw std::invalid_argument("PrbfNetwork: " + std::to_string(y_.size()) + " values for " +
                                std::to_string(structure_->layout().size()) + " neurons");
}

double PrbfNetwork::max_abs_y() const {
  double m = 0.0;
  for (double v : y_) m = std::max(m, std::abs(v));
  return m;
}

void PrbfNetwork::gather(Vec2 origin, double radius, Neighbourhood& nb, EvalWorkspace& ws) const {
  structure_->index().radius_spans(origin, radius * radius, ws.spans);
  std::size_t n = 0;
  for (const IndexSpan& s : ws.spans) n += s.count;
  nb.network_id = id_;
  nb.origin = origin;
  nb.radius = radius;
  nb.index.resize(n);
  nb.cx.resize(n);
  nb.cy.resize(n);
  nb.w.resize(n);
  nb.y.resize(n);
  const double* __restrict cx = structure_->layout().cx();
  const double* __restrict cy = structure_->layout().cy();
  const double* __restrict y = y_.data();
  std::uint32_t* __restrict out_index = nb.index.data();
  float* __restrict out_cx = nb.cx.data();
  float* __restrict out_cy = nb.cy.data();
  float* __restrict out_w = nb.w.data();
  float* __restrict out_y = nb.y.data();
  const float wp = static_cast<float>(structure_->w_positive());
  const float wn = static_cast<float>(structure_->w_negative());
  const double ox = origin.x, oy = origin.y;
  std::size_t k = 0;
  for (const IndexSpan& s : ws.spans) {
    const std::uint32_t f = s.first;
    for (std::uint32_t t = 0; t < s.count; ++t) {  // contiguous: vectorizes
      out_index[k + t] = f + t;
      out_cx[k + t] = static_cast<float>(cx[f + t] - ox);
      out_cy[k + t] = static_cast<float>(cy[f + t] - oy);
      out_y[k + t] = static_cast<float>(y[f + t]);
      out_w[k + t] = y[f + t] > 0.0 ? wp : wn;
    }
    k += s.count;
  }
  nb.version = version_;
  // Lattice rows: the lattice index of a complete layout gives one span per
  // row segment (then the target's).
  nb.row.clear();
  nb.col.clear();
  nb.len.clear();
  nb.lattice_count = 0;
  nb.columns = 0;
  const NeuronLayout& layout = structure_->layout();
  if (structure_->index_kind() != IndexKind::Lattice || !layout.complete()) return;
  const Lattice& l = layout.lattice();
  const double bi = std::round((origin.x - l.origin.x) / l.spacing), bj = std::round((origin.y - l.origin.y) / l.spacing);
  nb.lattice_base = {l.origin.x + bi * l.spacing, l.origin.y + bj * l.spacing};
  const auto ib = static_cast<std::int64_t>(bi), jb = static_cast<std::int64_t>(bj);
  std::int64_t c0 = 0, c1 = 0;
  bool off_lattice_seen = false;
  for (const IndexSpan& s : ws.spans) {
    if (s.first >= layout.lattice_size()) {  // the target
      off_lattice_seen = true;
      continue;
    }
    if (off_lattice_seen) {  // the rows must come first: else no row form
      nb.row.clear(), nb.col.clear(), nb.len.clear();
      nb.lattice_count = 0;
      return;
    }
    const std::int64_t j = s.first / l.nx, i = s.first % l.nx;
    nb.row.push_back(static_cast<std::int32_t>(j - jb));
    nb.col.push_back(static_cast<std::int32_t>(i - ib));
    nb.len.push_back(s.count);
    c0 = nb.lattice_count == 0 ? i - ib : std::min(c0, i - ib);
    c1 = nb.lattice_count == 0 ? i - ib + s.count : std::max(c1, i - ib + static_cast<std::int64_t>(s.count));
    nb.lattice_count += s.count;
  }
  nb.columns = static_cast<std::size_t>(c1 - c0);
}

void PrbfNetwork::refresh(Neighbourhood& nb) const {
  const std::size_t n = nb.index.size();
  nb.w.resize(n);
  nb.y.resize(n);
  const float wp = static_cast<float>(structure_->w_positive());
  const float wn = static_cast<float>(structure_->w_negative());
  for (std::size_t k = 0; k < n; ++k) {
    const double v = y_[nb.index[k]];
    nb.y[k] = static_cast<float>(v);
    nb.w[k] = v > 0.0 ? wp : wn;
  }
  nb.version = version_;
}

double PrbfNetwork::value(Vec2 x, EvalWorkspace& ws) const {
  gather(x, structure_->cutoff(), ws.near, ws);
  return value_in(ws.near, x);
}

bool PrbfNetwork::covers(const Neighbourhood& nb, Vec2 x) const {
  return nb.network_id == id_ && nb.version == version_ &&
         distance(x, nb.origin) + structure_->cutoff() <= nb.radius;
}

double PrbfNetwork::value_in(const Neighbourhood& nb, Vec2 x) const {
  const auto s = kernels::gaussian_sums_f32(static_cast<float>(x.x - nb.origin.x), static_cast<float>(x.y - nb.origin.y),
                                            nb.size(), nb.cx.data(), nb.cy.data(), nb.w.data(), nb.y.data());
  if (!(s.den > 0.0)) return y_[nearest(x)];
  return s.num / s.den;
}

void PrbfNetwork::values(std::span<const Vec2> xs, std::span<double> out, EvalWorkspace& ws) const {
  for (std::size_t i = 0; i < xs.size(); ++i) out[i] = value(xs[i], ws);
}

double PrbfNetwork::value_truncated_f64(Vec2 x, EvalWorkspace& ws) const {
  const double r = structure_->cutoff();
  structure_->index().radius_query(x, r * r, ws.hits);
  const NeuronLayout& layout = structure_->layout();
  double num = 0.0, den = 0.0;
  for (const Neighbour& h : ws.hits) {
    const double g = std::exp(-w(h.index) * norm_sq(layout.centre(h.index) - x));
    num += y_[h.index] * g;
    den += g;
  }
  if (!(den > 0.0)) return y_[nearest(x)];
  return num / den;
}

double PrbfNetwork::value_dense(Vec2 x) const {
  const NeuronLayout& layout = structure_->layout();
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < y_.size(); ++i) {
    const double g = std::exp(-w(i) * norm_sq(layout.centre(i) - x));
    num += y_[i] * g;
    den += g;
  }
  if (!(den > 0.0)) return y_[nearest(x)];
  return num / den;
}

double PrbfNetwork::support(Vec2 x, EvalWorkspace& ws) const {
  gather(x, structure_->cutoff(), ws.near, ws);
  return support_in(ws.near, x, ws);
}

double PrbfNetwork::support_in(const Neighbourhood& nb, Vec2 x, EvalWorkspace& ws) const {
  const std::size_t n = nb.size();
  ws.g.resize(n);
  kernels::gaussian_terms_f32(static_cast<float>(x.x - nb.origin.x), static_cast<float>(x.y - nb.origin.y), n,
                              nb.cx.data(), nb.cy.data(), nb.w.data(), ws.g.data());
  double den = 0.0;  // in double, so that the phi sum to 1 to double precision
  for (float g : ws.g) den += g;
  if (!(den > 0.0)) {  // no support: the nearest neuron alone
    ws.index.assign(1, nearest(x));
    ws.phi.assign(1, 1.0);
    return y_[ws.index[0]];
  }
  ws.index.assign(nb.index.begin(), nb.index.end());
  ws.phi.resize(n);
  double num = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    ws.phi[k] = ws.g[k] / den;
    num += y_[nb.index[k]] * ws.g[k];
  }
  return num / den;
}

std::vector<double> bump_initial_values(const NeuronLayout& layout, Vec2 target, double peak,
                                        double sigma_target) {
  std::vector<double> y(layout.size());
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = peak * std::exp(-norm_sq(layout.centre(i) - target) / (2.0 * sigma_target * sigma_target));
  return y;
}

std::vector<double> optimistic_initial_values(const NeuronLayout& layout, Vec2 target,
                                              double v_target, double gamma, double step) {
  std::vector<double> y(layout.size());
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = v_target * std::pow(gamma, distance(layout.centre(i), target) / step);
  return y;
}

}  // namespace rbfnav
