// SpatialIndex by index arithmetic on a lattice layout: the rows a disc
// crosses, and in each row the columns of its chord; the target neuron is
// checked on its own. No tree: O(1) memory, and neighbours come out in
// row-major order.
#include <algorithm>
#include <cmath>

#include "rbfnav/neuron_layout.hpp"
#include "rbfnav/spatial_index.hpp"

namespace rbfnav {

namespace {

class LatticeIndex final : public SpatialIndex {
 public:
  explicit LatticeIndex(const NeuronLayout& layout) : layout_(layout), lat_(layout.lattice()) {}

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
      if (i1 >= i0)
        out.push_back({static_cast<std::uint32_t>(j * nx + i0), static_cast<std::uint32_t>(i1 - i0 + 1)});
    }
    const std::uint32_t t = layout_.target_index();
    if (norm_sq(layout_.centre(t) - p) <= radius_sq) out.push_back({t, 1});
  }

  std::uint32_t nearest(Vec2 p) const override {
    const double h = lat_.spacing;
    const long i = std::clamp(std::lround((p.x - lat_.origin.x) / h), 0L, static_cast<long>(lat_.nx) - 1);
    const long j = std::clamp(std::lround((p.y - lat_.origin.y) / h), 0L, static_cast<long>(lat_.ny) - 1);
    const std::uint32_t k = static_cast<std::uint32_t>(j * lat_.nx + i);
    const std::uint32_t t = layout_.target_index();
    return norm_sq(layout_.centre(t) - p) < norm_sq(layout_.centre(k) - p) ? t : k;
  }

 std::size_t memory_bytes() const override { return sizeof(*this); }

 private:
  const NeuronLayout& layout_;
  Lattice lat_;
};

}  // namespace

std::unique_ptr<SpatialIndex> make_lattice_index(const NeuronLayout& layout) {
  return std::make_unique<LatticeIndex>(layout);
}

}  // namespace rbfnav
