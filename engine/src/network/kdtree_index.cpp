// The nanoflann (1.4.3) KD-tree behind SpatialIndex. In this version
// radiusSearch takes the SQUARED radius for L2 metrics and fills
// std::vector<std::pair<Index, Dist>>; unsorted results are asked for, as
// sorting costs more than the search.
#include <nanoflann.hpp>

#include <algorithm>

#include "rbfnav/network/neuron_layout.hpp"
#include "rbfnav/network/spatial_index.hpp"

namespace rbfnav {

namespace {

// Zero-copy nanoflann dataset adaptor over the layout's SoA centres.
struct LayoutAdaptor {
  const NeuronLayout& layout;
  std::size_t kdtree_get_point_count() const { return layout.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const {
    return dim == 0 ? layout.cx()[i] : layout.cy()[i];
  }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, LayoutAdaptor>,
                                                 LayoutAdaptor, 2, std::uint32_t>;

class KdTreeIndex final : public SpatialIndex {
 public:
  explicit KdTreeIndex(const NeuronLayout& layout)
      : adaptor_{layout},
        tree_(2, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(16)),
        index_order_(!layout.complete()) {
    memory_ = sizeof(*this) + tree_.usedMemory(tree_);
  }

  void radius_query(Vec2 p, double radius_sq, std::vector<Neighbour>& out) const override {
    thread_local std::vector<std::pair<std::uint32_t, double>> hits;
    hits.clear();
    const double q[2] = {p.x, p.y};
    tree_.radiusSearch(q, radius_sq, hits, nanoflann::SearchParams(32, 0.0f, false));
    out.resize(hits.size());
    for (std::size_t i = 0; i < hits.size(); ++i) out[i] = {hits[i].first, hits[i].second};
  }

  void radius_spans(Vec2 p, double radius_sq, std::vector<IndexSpan>& out) const override {
    thread_local std::vector<Neighbour> hits;
    radius_query(p, radius_sq, hits);
    if (!index_order_) {
      out.resize(hits.size());
      for (std::size_t i = 0; i < hits.size(); ++i) out[i] = {hits[i].index, 1};
      return;
    }
    // A pruned lattice: in index order, runs merged, as the lattice index
    // gives them on the full lattice, so every sum comes out bit-identical
    // to the unpruned network's. (Costs about 1 us a query: not done for
    // complete layouts, whose sums agree up to float rounding.)
    thread_local std::vector<std::uint32_t> ids;
    ids.resize(hits.size());
    for (std::size_t i = 0; i < hits.size(); ++i) ids[i] = hits[i].index;
    std::sort(ids.begin(), ids.end());
    out.clear();
    for (const std::uint32_t id : ids) {
      if (!out.empty() && out.back().first + out.back().count == id) {
        ++out.back().count;
      } else {
        out.push_back({id, 1});
      }
    }
  }

  std::uint32_t nearest(Vec2 p) const override {
    std::uint32_t index = 0;
    double dist_sq = 0.0;
    const double q[2] = {p.x, p.y};
    tree_.knnSearch(q, 1, &index, &dist_sq);
    return index;
  }

  std::size_t memory_bytes() const override { return memory_; }

 private:
  LayoutAdaptor adaptor_;
  Tree tree_;
  bool index_order_;
  std::size_t memory_ = 0;
};

}  // namespace

std::unique_ptr<SpatialIndex> make_kdtree_index(const NeuronLayout& layout) {
  return std::make_unique<KdTreeIndex>(layout);
}

}  // namespace rbfnav
