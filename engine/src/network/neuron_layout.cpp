#include "rbfnav/network/neuron_layout.hpp"

#include <cmath>
#include <stdexcept>

namespace rbfnav {

namespace {
double lattice_columns(double side, double spacing) { return std::ceil(side / spacing - 1e-9) + 1.0; }
}  // namespace

double NeuronLayout::lattice_size_for(const Box& bounds, double spacing) {
  return lattice_columns(bounds.width(), spacing) * lattice_columns(bounds.height(), spacing);
}

NeuronLayout NeuronLayout::lattice_with_target(const Box& bounds, double spacing, Vec2 target,
                                               const std::function<bool(Vec2)>& keep) {
  if (!(spacing > 0.0)) throw std::invalid_argument("lattice spacing must be > 0");
  const double nx = lattice_columns(bounds.width(), spacing);
  const double ny = lattice_columns(bounds.height(), spacing);
  if (nx * ny >= kMaxLatticeSize)
    throw std::invalid_argument("lattice too large: " + std::to_string(nx * ny) + " neurons");
  NeuronLayout l;
  l.lattice_ = {bounds.lo, spacing, static_cast<std::uint32_t>(nx), static_cast<std::uint32_t>(ny)};
  const std::size_t n = l.lattice_size() + 1;
  if (keep) {
    l.slot_rank_.reserve(l.lattice_size() + 1);
  } else {
    l.cx_.reserve(n);
    l.cy_.reserve(n);
  }
  for (std::uint32_t j = 0; j < l.lattice_.ny; ++j)
    for (std::uint32_t i = 0; i < l.lattice_.nx; ++i) {
      const Vec2 c{bounds.lo.x + i * spacing, bounds.lo.y + j * spacing};
      if (keep) l.slot_rank_.push_back(static_cast<std::uint32_t>(l.cx_.size()));
      if (keep && !keep(c)) continue;
      l.cx_.push_back(c.x);
      l.cy_.push_back(c.y);
    }
  if (keep) l.slot_rank_.push_back(static_cast<std::uint32_t>(l.cx_.size()));
  l.cx_.push_back(target.x);
  l.cy_.push_back(target.y);
  if (keep) {
    l.cx_.shrink_to_fit();
    l.cy_.shrink_to_fit();
  }
  return l;
}

}  // namespace rbfnav
