// SpatialIndex by index arithmetic on a lattice layout: the rows a disc
// crosses, and in each row the columns of its chord; the target neuron is
// checked on its own. No tree: O(1) memory, and neighbours come out in
// row-major order. On a pruned lattice the layout's slot ranks turn each
// row's chord into the contiguous run of the neurons kept in it.
#include <algorithm>
#include <cmath>

#include "rbfnav/network/neuron_layout.hpp"
#include "rbfnav/network/spatial_index.hpp"

namespace rbfnav {

namespace {

class LatticeIndex final : public SpatialIndex {
 public:
  explicit LatticeIndex(const NeuronLayout& layout)
      : layout_(layout), lat_(layout.lattice()), rank_(layout.slot_rank()) {}

  void radius_query(Vec2 p, double radius_sq, std::vector<Neighbour>& out) const override {
    thread_local std::vector<IndexSpan> spans;
    radius_spans(p, radius_sq, spans);
    out.clear();
    for (const IndexSpan& s : spans)  // the spans' slack removed by the exact test
      for (std::uint32_t k = s.first; k < s.first + s.count; ++k) {
        const double d2 = norm_sq(layout_.centre(k) - p);
        if (d2 <= radius_sq) out.push_back({k, d2});
      }
  }

  void radius_spans(Vec2 p, double radius_sq, std::vector<IndexSpan>& out) const override {
    out.clear();
    const double h = lat_.spacing;
    const double r = std::sqrt(radius_sq);
    const long ny = lat_.ny, nx = lat_.nx;
    const long j0 = std::max(0L, static_cast<long>(std::ceil((p.y - r - lat_.origin.y) / h)));
    const long j1 = std::min(ny - 1, static_cast<long>(std::floor((p.y + r - lat_.origin.y) / h)));
    const double slack = 1e-9 * h;  // rounding may only add centres, never drop one
    for (long j = j0; j <= j1; ++j) {
      const double dy = lat_.origin.y + j * h - p.y;
      const double half = std::sqrt(std::max(0.0, radius_sq - dy * dy)) + slack;
      const long i0 = std::max(0L, static_cast<long>(std::ceil((p.x - half - lat_.origin.x) / h)));
      const long i1 = std::min(nx - 1, static_cast<long>(std::floor((p.x + half - lat_.origin.x) / h)));
      if (i1 < i0) continue;
      const auto s0 = static_cast<std::uint32_t>(j * nx + i0), count = static_cast<std::uint32_t>(i1 - i0 + 1);
      if (!rank_) {
        out.push_back({s0, count});
      } else if (rank_[s0 + count] > rank_[s0]) {
        out.push_back({rank_[s0], rank_[s0 + count] - rank_[s0]});
      }
    }
    const std::uint32_t t = layout_.target_index();
    if (norm_sq(layout_.centre(t) - p) <= radius_sq) out.push_back({t, 1});
  }

  std::uint32_t nearest(Vec2 p) const override {
    const double h = lat_.spacing;
    const long i = std::clamp(std::lround((p.x - lat_.origin.x) / h), 0L, static_cast<long>(lat_.nx) - 1);
    const long j = std::clamp(std::lround((p.y - lat_.origin.y) / h), 0L, static_cast<long>(lat_.ny) - 1);
    std::uint32_t k = static_cast<std::uint32_t>(j * lat_.nx + i);
    if (rank_) k = nearest_kept(p, i, j);
    const std::uint32_t t = layout_.target_index();
    return norm_sq(layout_.centre(t) - p) < norm_sq(layout_.centre(k) - p) ? t : k;
  }

 std::size_t memory_bytes() const override { return sizeof(*this); }

 private:
  // The kept neuron nearest p on a pruned lattice, (i, j) p's nearest slot:
  // squares of slots around it, growing until one holds a kept neuron, then
  // one square more (a nearer one may sit just outside the first square).
  // Pruned slots are deep inside obstacles, so this is rare and short.
  std::uint32_t nearest_kept(Vec2 p, long i, long j) const {
    const long nx = lat_.nx, ny = lat_.ny;
    long found_at = -1;
    std::uint32_t best = layout_.target_index();
    double best_d2 = norm_sq(layout_.centre(best) - p);
    for (long q = 0; q <= std::max(nx, ny); ++q) {
      for (long b = std::max(0L, j - q); b <= std::min(ny - 1, j + q); ++b)
        for (long a = std::max(0L, i - q); a <= std::min(nx - 1, i + q); ++a) {
          if (std::max(std::abs(a - i), std::abs(b - j)) != q) continue;  // the square's rim only
          const auto s = static_cast<std::size_t>(b * nx + a);
          if (rank_[s + 1] == rank_[s]) continue;
          const double d2 = norm_sq(layout_.centre(rank_[s]) - p);
          if (d2 < best_d2) best_d2 = d2, best = rank_[s];
          if (found_at < 0) found_at = q;
        }
      if (found_at >= 0 && q >= found_at + 1) break;
    }
    return best;
  }

  const NeuronLayout& layout_;
  Lattice lat_;
  const std::uint32_t* rank_;  // null: complete lattice
};

}  // namespace

std::unique_ptr<SpatialIndex> make_lattice_index(const NeuronLayout& layout) {
  return std::make_unique<LatticeIndex>(layout);
}

}  // namespace rbfnav
