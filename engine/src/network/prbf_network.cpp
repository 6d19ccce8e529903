#include "rbfnav/network/prbf_network.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "rbfnav/kernels/gaussian_sums.hpp"
#include "rbfnav/kernels/lattice_gaussian_sums.hpp"
#include "rbfnav/network/truncation.hpp"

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

namespace {
// A run of neurons f .. f + count - 1: their indices, and their values as
// floats. Its own function so that the restrict promises hold (no store can
// change count) and the loop vectorizes.
void copy_values(std::uint32_t f, std::uint32_t count, const double* __restrict y, std::uint32_t* __restrict index,
                 float* __restrict out) {
  const double* __restrict src = y + f;  // not y[f + t]: 32-bit f + t might wrap, which blocks contiguous loads
  for (std::size_t t = 0; t < count; ++t) {
    index[t] = f + static_cast<std::uint32_t>(t);
    out[t] = static_cast<float>(src[t]);
  }
}
// Whether the spans can become lattice rows: the lattice neurons' spans in
// index order (the lattice index gives one per row segment; the KD-tree,
// on a pruned layout, runs of consecutive neurons), then the off-lattice
// ones (the target's, if near). Spans in any other order (the KD-tree on a
// complete layout) take the general form. n: the neurons they hold.
bool spans_form_rows(const std::vector<IndexSpan>& spans, std::uint32_t target, std::size_t& n) {
  bool rows = true;
  n = 0;
  std::uint32_t next = 0;  // lattice spans must start at or after it
  bool off_lattice_seen = false;
  for (const IndexSpan& s : spans) {
    n += s.count;
    const bool off = s.first >= target;
    if (!off && (off_lattice_seen || s.first < next)) rows = false;
    if (!off) next = s.first + s.count;
    off_lattice_seen = off_lattice_seen || off;
  }
  return rows;
}

// Sized for n neurons, rows cleared.
void reset_neighbourhood(Neighbourhood& nb, std::size_t n) {
  nb.index.resize(n);
  nb.cx.resize(n);
  nb.cy.resize(n);
  nb.w.resize(n);
  nb.y.resize(n);
  nb.row.clear();
  nb.col.clear();
  nb.len.clear();
  nb.lattice_count = 0;
  nb.columns = 0;
}

// Splits lattice spans into rows of consecutive columns (relative to the
// lattice cell (ib, jb)) and appends them to nb, tracking the columns they
// cover.
class RowRuns {
 public:
  RowRuns(const NeuronLayout& layout, std::int64_t ib, std::int64_t jb)
      : layout_(layout), l_(layout.lattice()), ib_(ib), jb_(jb) {}

  // A lattice span: neurons start .. start + left - 1.
  void add(std::uint32_t start, std::uint32_t left, Neighbourhood& nb) {
    while (left > 0) {
      // A run: neurons of consecutive columns of one row (a span breaks
      // where a pruned layout left slots out, or where it crosses rows).
      std::int64_t i, j;
      std::uint32_t m = left;
      if (layout_.complete()) {
        // The lattice index's spans are rows, in order: the row after the
        // last run's, most often (else one division).
        j = last_row_ + 1;
        i = static_cast<std::int64_t>(start) - j * l_.nx;
        if (i < 0 || i >= static_cast<std::int64_t>(l_.nx)) {
          j = start / l_.nx;
          i = start - j * l_.nx;
        }
        last_row_ = j;
        m = std::min<std::uint32_t>(left, l_.nx - static_cast<std::uint32_t>(i));
      } else {
        std::tie(i, j) = cell(start);
        const auto [il, jl] = cell(start + left - 1);
        if (jl != j || il - i + 1 != static_cast<std::int64_t>(left)) {
          m = 1;
          while (m < left && cell(start + m) == std::pair{i + m, j}) ++m;
        }
      }
      nb.row.push_back(static_cast<std::int32_t>(j - jb_));
      nb.col.push_back(static_cast<std::int32_t>(i - ib_));
      nb.len.push_back(m);
      c0_ = nb.lattice_count == 0 ? i - ib_ : std::min(c0_, i - ib_);
      c1_ = std::max(nb.lattice_count == 0 ? i - ib_ : c1_, i - ib_ + static_cast<std::int64_t>(m));
      nb.lattice_count += m;
      start += m;
      left -= m;
    }
  }

  // The columns the rows cover.
  std::size_t columns() const { return static_cast<std::size_t>(c1_ - c0_); }

 private:
  // The (column, row) of lattice neuron k of a pruned layout, from its centre.
  std::pair<std::int64_t, std::int64_t> cell(std::uint32_t k) const {
    return {std::llround((layout_.cx()[k] - l_.origin.x) / l_.spacing),
            std::llround((layout_.cy()[k] - l_.origin.y) / l_.spacing)};
  }

  const NeuronLayout& layout_;
  const Lattice& l_;
  std::int64_t ib_, jb_;
  std::int64_t c0_ = 0, c1_ = 0;
  std::int64_t last_row_ = -2;  // the row of the last run (complete layouts)
};

}  // namespace

void PrbfNetwork::gather(Vec2 origin, double radius, Neighbourhood& nb, EvalWorkspace& ws) const {
  structure_->index().radius_spans(origin, radius * radius, ws.spans);
  const NeuronLayout& layout = structure_->layout();
  // Lattice rows need no centre copies; either form gives the same sums
  // (they depend only on the neurons gathered, not on the index: the
  // pruning tests).
  const std::uint32_t target = layout.target_index();
  std::size_t n = 0;
  const bool rows = spans_form_rows(ws.spans, target, n);
  nb.network_id = id_;
  static std::atomic<std::uint64_t> gathers{0};
  nb.gathered = gathers.fetch_add(1, std::memory_order_relaxed) + 1;
  nb.origin = origin;
  nb.radius = radius;
  reset_neighbourhood(nb, n);
  const Lattice& l = layout.lattice();
  std::int64_t ib = 0, jb = 0;
  if (rows) {
    const double bi = std::round((origin.x - l.origin.x) / l.spacing), bj = std::round((origin.y - l.origin.y) / l.spacing);
    nb.lattice_base = {l.origin.x + bi * l.spacing, l.origin.y + bj * l.spacing};
    ib = static_cast<std::int64_t>(bi);
    jb = static_cast<std::int64_t>(bj);
  }
  RowRuns runs(layout, ib, jb);
  const double* __restrict cx = layout.cx();
  const double* __restrict cy = layout.cy();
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
    if (rows && f < target) {  // row runs: values only
      runs.add(f, s.count, nb);
      copy_values(f, s.count, y, out_index + k, out_y + k);
    } else {
      for (std::uint32_t t = 0; t < s.count; ++t) {
        out_index[k + t] = f + t;
        out_cx[k + t] = static_cast<float>(cx[f + t] - ox);
        out_cy[k + t] = static_cast<float>(cy[f + t] - oy);
        out_y[k + t] = static_cast<float>(y[f + t]);
        out_w[k + t] = y[f + t] > 0.0 ? wp : wn;
      }
    }
    k += s.count;
  }
  nb.columns = rows ? runs.columns() : 0;
  nb.version = version_;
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
    if (k >= nb.lattice_count) nb.w[k] = v > 0.0 ? wp : wn;  // rows take their width from y
  }
  nb.version = version_;
}

namespace {
// Scratch for one query's lattice terms: on the stack unless the rows are
// unusually wide (huge cutoffs).
class TermsScratch {
 public:
  explicit TermsScratch(const Neighbourhood& nb)
      : need_(kernels::lattice_gaussian_terms_scratch_floats(nb.columns, nb.row.size())) {
    if (need_ > kStack) heap_.resize(need_);
  }
  float* data() { return need_ > kStack ? heap_.data() : stack_; }

 private:
  static constexpr std::size_t kStack = 2048;
  std::size_t need_;
  float stack_[kStack];
  std::vector<float> heap_;
};
}  // namespace

double PrbfNetwork::lattice_terms(const Neighbourhood& nb, Vec2 x, float* g, double* num, float* scratch) const {
  return kernels::lattice_gaussian_terms_f32(
      static_cast<float>(x.x - nb.lattice_base.x), static_cast<float>(x.y - nb.lattice_base.y),
      static_cast<float>(structure_->layout().lattice().spacing), nb.row.size(), nb.row.data(), nb.col.data(),
      nb.len.data(), nb.y.data(), static_cast<float>(structure_->w_positive()),
      static_cast<float>(structure_->w_negative()), g, num, scratch);
}

std::size_t PrbfNetwork::sums_scratch_floats(const Neighbourhood& nb) {
  return nb.lattice_count > 0 ? kernels::lattice_gaussian_scratch_floats(nb.columns) : 0;
}

void PrbfNetwork::sums_in(const Neighbourhood& nb, std::size_t k, const float* qx, const float* qy, double* num,
                          double* den, double* extra_num, double* extra_den, float* scratch) const {
  const std::size_t n = nb.size();
  const std::size_t lat = nb.lattice_count;  // the lattice rows first, then the rest
  if (lat == 0) {
    kernels::gaussian_sums_batch_f32(k, qx, qy, n, nb.cx.data(), nb.cy.data(), nb.w.data(), nb.y.data(), num, den);
    return;
  }
  const float h = static_cast<float>(structure_->layout().lattice().spacing);
  const float wp = static_cast<float>(structure_->w_positive());
  const float wn = static_cast<float>(structure_->w_negative());
  // Lattice-row queries: relative to the rows' lattice point.
  const Vec2 shift = nb.origin - nb.lattice_base;
  constexpr std::size_t kBlock = 64;
  float lx[kBlock], ly[kBlock];
  for (std::size_t j0 = 0; j0 < k; j0 += kBlock) {
    const std::size_t m = std::min(kBlock, k - j0);
    for (std::size_t t = 0; t < m; ++t) {
      lx[t] = static_cast<float>(qx[j0 + t] + shift.x);
      ly[t] = static_cast<float>(qy[j0 + t] + shift.y);
    }
    kernels::lattice_gaussian_sums_batch_f32(m, lx, ly, h, nb.row.size(), nb.row.data(), nb.col.data(), nb.len.data(),
                                             nb.y.data(), wp, wn, num + j0, den + j0, scratch);
  }
  if (lat < n) {  // the target neuron
    kernels::gaussian_sums_batch_f32(k, qx, qy, n - lat, nb.cx.data() + lat, nb.cy.data() + lat, nb.w.data() + lat,
                                     nb.y.data() + lat, extra_num, extra_den);
    for (std::size_t j = 0; j < k; ++j) {
      num[j] += extra_num[j];
      den[j] += extra_den[j];
    }
  }
}

void PrbfNetwork::step_in(Neighbourhood& nb, const EvalWorkspace& ws, double step) {
  const std::size_t n = ws.index.size();
  // Where each entry sits in nb: ws.slot, where support_in_f32 took the
  // support from this very gather (its stamp and size), or every entry in
  // nb's order (support_in with min_phi = 0), checked entry by entry, so
  // that a support of another gather only makes nb stale.
  const bool slots =
      ws.slot.size() == n && nb.gathered != 0 && ws.slot_gather == nb.gathered && ws.slot_size == nb.size();
  bool current = nb.network_id == id_ && nb.version == version_;
  if (current && !slots) {
    current = n == nb.size();
    for (std::size_t k = 0; k < n && current; ++k) current = nb.index[k] == ws.index[k];
  }
  const float wp = static_cast<float>(structure_->w_positive());
  const float wn = static_cast<float>(structure_->w_negative());
  for (std::size_t k = 0; k < n; ++k) {
    double& v = y_[ws.index[k]];
    v += step * ws.phi[k];
    if (!current) continue;
    const std::size_t s = slots ? ws.slot[k] : k;
    nb.y[s] = static_cast<float>(v);
    if (s >= nb.lattice_count) nb.w[s] = v > 0.0 ? wp : wn;  // rows take their width from y
  }
  ++version_;
  if (current) nb.version = version_;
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
  const std::size_t lat = nb.lattice_count;
  auto s = kernels::gaussian_sums_f32(static_cast<float>(x.x - nb.origin.x), static_cast<float>(x.y - nb.origin.y),
                                      nb.size() - lat, nb.cx.data() + lat, nb.cy.data() + lat, nb.w.data() + lat,
                                      nb.y.data() + lat);
  if (lat > 0) {
    TermsScratch scratch(nb);
    double num = 0.0;
    s.den += lattice_terms(nb, x, nullptr, &num, scratch.data());
    s.num += num;
  }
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

double PrbfNetwork::support(Vec2 x, EvalWorkspace& ws, double min_phi) const {
  gather(x, structure_->cutoff(), ws.near, ws);
  return support_in(ws.near, x, ws, min_phi);
}

double PrbfNetwork::support_in(const Neighbourhood& nb, Vec2 x, EvalWorkspace& ws, double min_phi) const {
  const std::size_t n = nb.size();
  const std::size_t lat = nb.lattice_count;
  ws.g.resize(n);
  kernels::gaussian_terms_f32(static_cast<float>(x.x - nb.origin.x), static_cast<float>(x.y - nb.origin.y), n - lat,
                              nb.cx.data() + lat, nb.cy.data() + lat, nb.w.data() + lat, ws.g.data() + lat);
  if (lat > 0) {
    const std::size_t need = kernels::lattice_gaussian_terms_scratch_floats(nb.columns, nb.row.size());
    if (ws.lattice_scratch.size() < need) ws.lattice_scratch.resize(need);  // (shared with the search: grown only)
    lattice_terms(nb, x, ws.g.data(), nullptr, ws.lattice_scratch.data());
  }
  // In double, so that the phi sum to 1 to double precision.
  const float* __restrict g = ws.g.data();
  const std::uint32_t* __restrict index = nb.index.data();
  const double* __restrict y = y_.data();
  double den = 0.0, num = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    den += g[k];
    num += y[index[k]] * g[k];
  }
  ws.slot.clear();  // (support_in_f32's)
  if (!(den > 0.0)) {  // no support: the nearest neuron alone
    ws.index.assign(1, nearest(x));
    ws.phi.assign(1, 1.0);
    return y_[ws.index[0]];
  }
  if (min_phi > 0.0) {
    // g < min_phi den (1 - 1e-9) gives phi = g / den < min_phi however it
    // rounds: only the rest take the division and the exact test.
    // Both passes without branches (which entries pass is a coin toss).
    const double g_min = min_phi * den * (1.0 - 1e-9);
    ws.index.resize(n);
    ws.phi.resize(n);
    std::uint32_t* __restrict out_index = ws.index.data();
    double* __restrict out_phi = ws.phi.data();
    std::size_t m = 0;
    for (std::size_t k = 0; k < n; ++k) {  // the candidates, their g in out_phi
      out_index[m] = index[k];
      out_phi[m] = g[k];
      m += g[k] >= g_min;
    }
    std::size_t kept = 0;
    for (std::size_t k = 0; k < m; ++k) {
      const double phi = out_phi[k] / den;
      out_index[kept] = out_index[k];
      out_phi[kept] = phi;
      kept += phi >= min_phi;
    }
    ws.index.resize(kept);
    ws.phi.resize(kept);
  } else {
    ws.index.assign(nb.index.begin(), nb.index.end());
    ws.phi.resize(n);
    for (std::size_t k = 0; k < n; ++k) ws.phi[k] = g[k] / den;
  }
  return num / den;
}

double PrbfNetwork::support_in_f32(const Neighbourhood& nb, Vec2 x, EvalWorkspace& ws, double min_phi) const {
  const std::size_t n = nb.size();
  const std::size_t lat = nb.lattice_count;
  if (ws.g.size() < n) ws.g.resize(n);  // (grown only: no zeroing of what the kernels write)
  float* g = ws.g.data();
  double den = 0.0, num = 0.0;
  if (lat < n) {  // the target neuron
    den = kernels::gaussian_terms_f32(static_cast<float>(x.x - nb.origin.x), static_cast<float>(x.y - nb.origin.y),
                                      n - lat, nb.cx.data() + lat, nb.cy.data() + lat, nb.w.data() + lat, g + lat);
    for (std::size_t k = lat; k < n; ++k) num += static_cast<double>(nb.y[k]) * g[k];
  }
  // The lattice rows within the cutoff of x (in y): with their whole
  // length, a superset of x's cutoff ball, so the truncation bound holds;
  // each maximal run of such rows through one kernel call.
  const double h = structure_->layout().lattice().spacing;
  const double c = structure_->cutoff();
  const double qx = x.x - nb.lattice_base.x, qy = x.y - nb.lattice_base.y;
  const std::size_t rows = nb.row.size();
  const auto near_row = [&](std::size_t r) { return std::abs(nb.row[r] * h - qy) <= c; };
  const std::size_t need = kernels::lattice_gaussian_terms_scratch_floats(nb.columns, rows);
  if (ws.lattice_scratch.size() < need) ws.lattice_scratch.resize(need);
  const float wp = static_cast<float>(structure_->w_positive());
  const float wn = static_cast<float>(structure_->w_negative());
  std::size_t offset = 0;  // of row r's first entry
  for (std::size_t r = 0; r < rows;) {
    if (!near_row(r)) {
      offset += nb.len[r++];
      continue;
    }
    std::size_t e = r, count = 0;
    for (; e < rows && near_row(e); ++e) count += nb.len[e];
    double run_num = 0.0;
    den += kernels::lattice_gaussian_terms_f32(static_cast<float>(qx), static_cast<float>(qy), static_cast<float>(h),
                                               e - r, nb.row.data() + r, nb.col.data() + r, nb.len.data() + r,
                                               nb.y.data() + offset, wp, wn, g + offset, &run_num,
                                               ws.lattice_scratch.data());
    num += run_num;
    r = e;
    offset += count;
  }
  if (!(den > 0.0)) {  // no support: the nearest neuron alone
    ws.index.assign(1, nearest(x));
    ws.phi.assign(1, 1.0);
    ws.slot.clear();
    return y_[ws.index[0]];
  }
  // The support: on the lattice, the neurons within `reach` of x, the
  // radius beyond which g < min_phi den for either width (so phi < min_phi;
  // at most the cutoff, beyond which every phi is below eps / 2, the
  // truncation bound's), each row's within its chord, whole runs at once;
  // the rest (off the lattice) where phi >= min_phi.
  const double inverse = 1.0 / den;
  const double w_wide = std::min(structure_->w_positive(), structure_->w_negative());
  const double floor_g = min_phi * den;
  const double reach =
      floor_g < 1.0 && floor_g > 0.0 ? std::min(c, std::sqrt(-std::log(floor_g) / w_wide) * (1.0 + 1e-6)) : c;
  // (floor without the library call that default x86-64 flags make of
  // std::floor; the values are small lattice column numbers)
  const auto floor_int = [](double v) {
    const auto i = static_cast<std::int64_t>(v);
    return i - (v < static_cast<double>(i));
  };
  const double inv_h = 1.0 / h;
  // Each row's half chord first, in one loop (independent square roots;
  // a negative one: the row is out of reach).
  ws.chord.resize(rows);
  double* __restrict chord = ws.chord.data();
  for (std::size_t r = 0; r < rows; ++r) {
    const double dy = nb.row[r] * h - qy;
    chord[r] = std::abs(dy) <= reach ? std::sqrt(std::max(0.0, reach * reach - dy * dy)) : -1.0;
  }
  // Then each row's columns within its chord (first[r] > last[r]: none),
  // and the support written in one pass, sized once.
  ws.span.resize(2 * rows);
  std::int64_t* __restrict span = ws.span.data();
  std::size_t total = n - lat;  // (the off-lattice neurons, at most)
  for (std::size_t r = 0; r < rows; ++r) {
    const double half = chord[r];
    std::int64_t first = 0, last = -1;
    if (half >= 0.0) {
      const std::int64_t lo = -floor_int((half - qx) * inv_h) - nb.col[r];  // ceil((qx - half) / h)
      const std::int64_t hi = floor_int((qx + half) * inv_h) - nb.col[r];
      first = std::max<std::int64_t>(lo, 0);
      last = std::min<std::int64_t>(hi, static_cast<std::int64_t>(nb.len[r]) - 1);
    }
    span[2 * r] = first;
    span[2 * r + 1] = last;
    if (first <= last) total += static_cast<std::size_t>(last - first + 1);
  }
  ws.index.resize(total);
  ws.phi.resize(total);
  ws.slot.resize(total);
  std::uint32_t* __restrict out_index = ws.index.data();
  double* __restrict out_phi = ws.phi.data();
  std::uint32_t* __restrict out_slot = ws.slot.data();
  const std::uint32_t* __restrict in_index = nb.index.data();
  std::size_t m = 0;
  offset = 0;
  for (std::size_t r = 0; r < rows; offset += nb.len[r++]) {
    if (span[2 * r] > span[2 * r + 1]) continue;
    const std::size_t from = offset + static_cast<std::size_t>(span[2 * r]);
    const auto count = static_cast<std::size_t>(span[2 * r + 1] - span[2 * r] + 1);
    for (std::size_t t = 0; t < count; ++t) {
      out_index[m + t] = in_index[from + t];
      out_phi[m + t] = g[from + t] * inverse;
      out_slot[m + t] = static_cast<std::uint32_t>(from + t);
    }
    m += count;
  }
  for (std::size_t k = lat; k < n; ++k) {
    const double phi = g[k] * inverse;
    if (!(phi >= min_phi)) continue;
    out_index[m] = in_index[k];
    out_phi[m] = phi;
    out_slot[m] = static_cast<std::uint32_t>(k);
    ++m;
  }
  ws.index.resize(m);
  ws.phi.resize(m);
  ws.slot.resize(m);
  ws.slot_gather = nb.gathered;
  ws.slot_size = n;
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
    y[i] = straight_path_value(layout.centre(i), target, v_target, gamma, step);
  return y;
}

}  // namespace rbfnav
