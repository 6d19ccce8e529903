// The fixed centres of a PRBF network: a uniform lattice over the map's
// bounds plus one neuron at the target (paper, section 3). Immutable once
// built, so every run on a map can share one layout.
//
// Thread safety: immutable once built; share it freely.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "rbfnav/base/geometry.hpp"

namespace rbfnav {

/// Lattice geometry: centre (i, j) sits at origin + (i * spacing, j * spacing),
/// 0 <= i < nx, 0 <= j < ny; its index is j * nx + i.
/// origin and spacing in map units; nx columns, ny rows.
struct Lattice {
  Vec2 origin;
  double spacing = 1.0;
  std::uint32_t nx = 0;
  std::uint32_t ny = 0;
};

class NeuronLayout {
 public:
  /// The most lattice centres a layout holds (indices are 32-bit).
  static constexpr double kMaxLatticeSize = 4.0e9;

  /// How many centres lattice_with_target(bounds, spacing, ...) would put on
  /// the lattice (as a double: it may exceed any integer type).
  static double lattice_size_for(const Box& bounds, double spacing);

  /// A lattice of the given spacing (map units, > 0) whose first centre is
  /// at bounds.lo and whose last row and column reach or pass bounds.hi, so
  /// every point of the bounds is within spacing / sqrt(2) of a centre; then
  /// one neuron at `target` (index size() - 1). keep: if given, only the
  /// lattice centres it accepts are kept (in lattice order), and the layout
  /// is no longer complete (the lattice index needs a complete one). keep is
  /// called once per lattice centre, during the call only. Throws
  /// std::invalid_argument if spacing <= 0 or the lattice would hold
  /// kMaxLatticeSize centres or more.
  static NeuronLayout lattice_with_target(const Box& bounds, double spacing, Vec2 target,
                                          const std::function<bool(Vec2)>& keep = {});

  /// Neurons: the kept lattice centres plus the target.
  std::size_t size() const { return cx_.size(); }
  /// Slots of the lattice, kept or not.
  std::size_t lattice_size() const { return std::size_t{lattice_.nx} * lattice_.ny; }
  /// Every lattice slot holds its neuron: neuron j * nx + i is slot (i, j).
  bool complete() const { return slot_rank_.empty(); }
  /// For a pruned layout, lattice_size() + 1 prefix counts: slot s holds
  /// neuron slot_rank()[s] if slot_rank()[s + 1] > slot_rank()[s], else none.
  /// nullptr for a complete layout. Valid while the layout lives.
  const std::uint32_t* slot_rank() const { return slot_rank_.empty() ? nullptr : slot_rank_.data(); }
  const Lattice& lattice() const { return lattice_; }
  std::uint32_t target_index() const { return static_cast<std::uint32_t>(size() - 1); }
  /// Centre of neuron i < size(), map units.
  Vec2 centre(std::size_t i) const { return {cx_[i], cy_[i]}; }
  /// Structure-of-arrays centre coordinates, size() each, map units; valid
  /// while the layout lives.
  const double* cx() const { return cx_.data(); }
  const double* cy() const { return cy_.data(); }
  /// Bytes held by the centres.
  std::size_t memory_bytes() const {
    return (cx_.capacity() + cy_.capacity()) * sizeof(double) + slot_rank_.capacity() * sizeof(std::uint32_t);
  }

 private:
  Lattice lattice_;
  std::vector<double> cx_;
  std::vector<double> cy_;
  std::vector<std::uint32_t> slot_rank_;  // empty: complete
};

}  // namespace rbfnav
