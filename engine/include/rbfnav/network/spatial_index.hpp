// Spatial queries over a fixed set of centres. The interface lets the
// network use whichever index suits its centres.
//
// Thread safety: queries are const and safe to call concurrently.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "rbfnav/base/geometry.hpp"

namespace rbfnav {

class NeuronLayout;

/// One neighbour: its index and its squared distance to the query (map units^2).
struct Neighbour {
  std::uint32_t index;
  double dist_sq;
};

/// A run of consecutive centre indices [first, first + count).
struct IndexSpan {
  std::uint32_t first;
  std::uint32_t count;
};

class SpatialIndex {
 public:
  virtual ~SpatialIndex() = default;
  /// Both queries: radius_sq in map units^2; `out` is the caller's, reused.
  /// Every centre within sqrt(radius_sq) of p as runs of consecutive
  /// indices, in no particular order; may include centres up to 1e-9
  /// spacing beyond the radius. Clears `out` first. The gathers use this:
  /// a lattice returns one run per row.
  virtual void radius_spans(Vec2 p, double radius_sq, std::vector<IndexSpan>& out) const = 0;
  /// Every centre c with |c - p|^2 <= radius_sq, in no particular order.
  /// Clears `out` first.
  virtual void radius_query(Vec2 p, double radius_sq, std::vector<Neighbour>& out) const = 0;
  /// The index of the centre nearest to p (ties: any one of them).
  virtual std::uint32_t nearest(Vec2 p) const = 0;
  /// Bytes the index holds beyond the layout it refers to.
  virtual std::size_t memory_bytes() const = 0;
};

/// A nanoflann KD-tree over any layout. The layout must outlive the index.
/// Memory: about 4 bytes per centre plus one node per 16.
std::unique_ptr<SpatialIndex> make_kdtree_index(const NeuronLayout& layout);

/// Index arithmetic over a lattice layout (NeuronLayout::lattice_with_target):
/// no memory of its own; neighbours in row-major order, then the target
/// neuron. The layout must outlive the index.
std::unique_ptr<SpatialIndex> make_lattice_index(const NeuronLayout& layout);

/// Which SpatialIndex a network uses.
enum class IndexKind {
  KdTree,   ///< nanoflann: any set of centres
  Lattice,  ///< index arithmetic: lattice layouts only
};

}  // namespace rbfnav
