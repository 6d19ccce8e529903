#include "rbfnav/learning/replay_memory.hpp"

#include <algorithm>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rbfnav {

ReplayMemory::ReplayMemory(const Lattice& lattice, int directions) : lattice_(lattice), directions_(directions) {
  if (directions < 1) throw std::invalid_argument("a replay memory needs at least 1 direction");
}

std::int64_t ReplayMemory::cell_of(Vec2 p) const {
  const double u = std::floor((p.x - lattice_.origin.x) / lattice_.spacing + 0.5);
  const double v = std::floor((p.y - lattice_.origin.y) / lattice_.spacing + 0.5);
  if (!(u >= 0 && v >= 0 && u < lattice_.nx && v < lattice_.ny)) return -1;
  return static_cast<std::int64_t>(v) * lattice_.nx + static_cast<std::int64_t>(u);
}

std::uint64_t ReplayMemory::key_of(const Transition& t) const {
  const Vec2 d = t.to - t.from;
  double a = std::atan2(d.y, d.x);
  if (a < 0.0) a += 2.0 * std::numbers::pi;
  auto sector = static_cast<std::int64_t>(a / (2.0 * std::numbers::pi) * directions_);
  sector = std::min<std::int64_t>(sector, directions_ - 1);
  const std::int64_t c = cell_of(t.from);  // (off the lattice: one more cell, past the last)
  const auto cell = c < 0 ? std::uint64_t{lattice_.nx} * lattice_.ny : static_cast<std::uint64_t>(c);
  return cell * static_cast<std::uint64_t>(directions_) + static_cast<std::uint64_t>(sector);
}

void ReplayMemory::add(const Transition& t) {
  const auto [it, added] = slot_.try_emplace(key_of(t), static_cast<std::uint32_t>(transitions_.size()));
  if (added) {
    transitions_.push_back(t);
    priority_.push_back(kNew);
  } else {
    transitions_[it->second] = t;
    priority_[it->second] = kNew;
  }
  indexed_ = false;
}

void ReplayMemory::index_arrivals() {
  if (indexed_) return;  // (no add since)
  tiles_x_ = (std::uint64_t{lattice_.nx} + kTile - 1) / kTile;
  numbers_ = tiles_x_ * ((std::uint64_t{lattice_.ny} + kTile - 1) / kTile) * kTileCells;  // (number numbers_: off the lattice)
  const std::size_t n = transitions_.size();
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(n);  // (cell number of x_t, entry)
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t c = cell_of(transitions_[i].to);
    const auto cu = static_cast<std::uint64_t>(c);
    order[i] = {c < 0 ? numbers_ : cell_number(cu % lattice_.nx, cu / lattice_.nx), static_cast<std::uint32_t>(i)};
  }
  std::sort(order.begin(), order.end());  // (by entry within a cell: stable)
  std::vector<Transition> ts(n);
  std::vector<float> pr(n);
  to_x_.resize(n);
  to_y_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    ts[k] = transitions_[order[k].second];
    pr[k] = priority_[order[k].second];
    to_x_[k] = static_cast<float>(ts[k].to.x - lattice_.origin.x);
    to_y_[k] = static_cast<float>(ts[k].to.y - lattice_.origin.y);
    slot_[key_of(ts[k])] = static_cast<std::uint32_t>(k);
  }
  transitions_ = std::move(ts);
  priority_ = std::move(pr);
  tile_start_.resize(numbers_ / kTileCells + 1);
  cell_offset_.resize(numbers_ + 1);
  std::uint32_t k = 0;
  for (std::uint64_t c = 0; c <= numbers_; ++c) {
    while (k < n && order[k].first < c) ++k;
    if (c % kTileCells == 0) tile_start_[c / kTileCells] = k;
    cell_offset_[c] = static_cast<std::uint16_t>(k - tile_start_[c / kTileCells]);
  }
  indexed_ = true;
}

namespace {

// One entry on disk: from.x, from.y, to.x, to.y, reward (float64), priority
// (float32), target (one byte): little-endian, as in memory on the
// platforms rbfnav builds for.
constexpr std::size_t kEntryBytes = 5 * sizeof(double) + sizeof(float) + 1;

}  // namespace

std::string ReplayMemory::bytes() const {
  std::string out(transitions_.size() * kEntryBytes, '\0');
  char* o = out.data();
  for (std::size_t i = 0; i < transitions_.size(); ++i) {
    const Transition& t = transitions_[i];
    const double d[5] = {t.from.x, t.from.y, t.to.x, t.to.y, t.reward};
    std::memcpy(o, d, sizeof d);
    std::memcpy(o + sizeof d, &priority_[i], sizeof(float));
    o[sizeof d + sizeof(float)] = t.target ? 1 : 0;
    o += kEntryBytes;
  }
  return out;
}

void ReplayMemory::restore(const std::string& bytes) {
  if (bytes.size() % kEntryBytes != 0)
    throw std::invalid_argument("a replay memory of " + std::to_string(bytes.size()) + " bytes is not whole entries of " +
                                std::to_string(kEntryBytes));
  transitions_.clear();
  priority_.clear();
  slot_.clear();
  const char* p = bytes.data();
  for (std::size_t k = 0; k < bytes.size() / kEntryBytes; ++k, p += kEntryBytes) {
    double d[5];
    float priority;
    std::memcpy(d, p, sizeof d);
    std::memcpy(&priority, p + sizeof d, sizeof priority);
    const char flag = p[sizeof d + sizeof priority];
    if (flag != 0 && flag != 1) throw std::invalid_argument("replay entry " + std::to_string(k) + ": bad target flag");
    for (const double v : d)
      if (!std::isfinite(v)) throw std::invalid_argument("replay entry " + std::to_string(k) + " is not finite");
    if (!(priority >= 0.0f)) throw std::invalid_argument("replay entry " + std::to_string(k) + ": bad priority");
    const Transition t{{d[0], d[1]}, {d[2], d[3]}, d[4], flag == 1};
    const auto [it, added] = slot_.try_emplace(key_of(t), static_cast<std::uint32_t>(transitions_.size()));
    if (!added) throw std::invalid_argument("replay entry " + std::to_string(k) + " repeats an earlier one's cell and direction");
    transitions_.push_back(t);
    priority_.push_back(priority);
  }
  indexed_ = false;
}

}  // namespace rbfnav
