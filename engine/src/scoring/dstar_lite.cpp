#include "rbfnav/scoring/dstar_lite.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rbfnav {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Directions 0-7, counter-clockwise from east; odd ones are diagonals.
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

}  // namespace

DStarLite::DStarLite(std::uint32_t nx, std::uint32_t ny, std::uint32_t goal) : nx_(nx), ny_(ny), goal_(goal) {
  const std::uint64_t cells = static_cast<std::uint64_t>(nx) * ny;
  if (cells == 0 || cells > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("D* Lite: a grid of 1 to 2^32 - 1 cells");
  if (goal >= cells) throw std::invalid_argument("D* Lite: the goal is off the grid");
  g_.assign(cells, kInf);
  rhs_.assign(cells, kInf);
  queued_key_.assign(cells, Key{kInf, kInf});
  in_queue_.assign(cells, 0);
  blocked_.assign(cells, 0);
}

double DStarLite::heuristic(std::uint32_t a, std::uint32_t b) const {
  const double dx = std::abs(static_cast<double>(a % nx_) - static_cast<double>(b % nx_));
  const double dy = std::abs(static_cast<double>(a / nx_) - static_cast<double>(b / nx_));
  return std::max(dx, dy) + (std::numbers::sqrt2 - 1.0) * std::min(dx, dy);
}

std::int64_t DStarLite::neighbour(std::uint32_t u, int k) const {
  const std::int64_t x = static_cast<std::int64_t>(u % nx_) + kDx[k], y = static_cast<std::int64_t>(u / nx_) + kDy[k];
  if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return -1;
  return y * nx_ + x;
}

double DStarLite::edge_cost(std::uint32_t u, int k) const {
  const std::int64_t v = neighbour(u, k);
  if (v < 0 || blocked_[static_cast<std::size_t>(v)]) return kInf;
  if ((k & 1) == 0) return 1.0;
  // A diagonal: both cells beside it free (they are on the grid: v is).
  const std::int64_t side_x = static_cast<std::int64_t>(u) + kDx[k];
  const std::int64_t side_y = static_cast<std::int64_t>(u) + kDy[k] * static_cast<std::int64_t>(nx_);
  if (blocked_[static_cast<std::size_t>(side_x)] || blocked_[static_cast<std::size_t>(side_y)]) return kInf;
  return std::numbers::sqrt2;
}

DStarLite::Key DStarLite::key_of(std::uint32_t s) const {
  const double m = std::min(g_[s], rhs_[s]);
  return {m + heuristic(last_, s) + km_, m};
}

double DStarLite::best_successor_cost(std::uint32_t u) const {
  double best = kInf;
  for (int k = 0; k < 8; ++k) {
    const double c = edge_cost(u, k);
    if (c < kInf) best = std::min(best, c + g_[static_cast<std::size_t>(neighbour(u, k))]);
  }
  return best;
}

void DStarLite::push(std::uint32_t u, Key k) {
  queued_key_[u] = k;
  in_queue_[u] = 1;
  heap_.push_back({k, u});
  auto later = [](const Entry& a, const Entry& b) { return b.key < a.key || (!(a.key < b.key) && b.cell < a.cell); };
  std::push_heap(heap_.begin(), heap_.end(), later);
  // Stale entries pile up where keys rise often: compact to the live ones.
  if (heap_.size() > 2 * g_.size() + 1024) {
    heap_.clear();
    for (std::uint32_t c = 0; c < g_.size(); ++c)
      if (in_queue_[c]) heap_.push_back({queued_key_[c], c});
    std::make_heap(heap_.begin(), heap_.end(), later);
  }
}

bool DStarLite::top(Entry& e) {
  auto later = [](const Entry& a, const Entry& b) { return b.key < a.key || (!(a.key < b.key) && b.cell < a.cell); };
  while (!heap_.empty()) {
    const Entry& f = heap_.front();
    const Key& q = queued_key_[f.cell];
    if (in_queue_[f.cell] && q.k1 == f.key.k1 && q.k2 == f.key.k2) {
      e = f;
      return true;
    }
    std::pop_heap(heap_.begin(), heap_.end(), later);
    heap_.pop_back();
  }
  return false;
}

void DStarLite::update_vertex(std::uint32_t u) {
  if (g_[u] != rhs_[u]) {
    const Key k = key_of(u);
    if (!in_queue_[u] || queued_key_[u].k1 != k.k1 || queued_key_[u].k2 != k.k2) push(u, k);
  } else {
    in_queue_[u] = 0;
  }
}

bool DStarLite::block(std::uint32_t cell) {
  if (cell == goal_ || blocked_[cell]) return false;
  blocked_[cell] = 1;
  pending_.push_back(cell);
  return true;
}

void DStarLite::plan(std::uint32_t start) {
  if (!planned_) {
    planned_ = true;
    last_ = start;
    rhs_[goal_] = 0.0;
    push(goal_, key_of(goal_));
  } else {
    // The start moved (along a path, or to a new episode's start): keys
    // queued since stay lower bounds once km grows by the move's heuristic.
    km_ += heuristic(last_, start);
    last_ = start;
  }
  // Edges into a new blocked cell and the diagonals beside it: their
  // sources are its neighbours.
  for (const std::uint32_t w : pending_)
    for_each_predecessor(w, [&](std::uint32_t u, int) {
      rhs_[u] = best_successor_cost(u);
      update_vertex(u);
    });
  pending_.clear();
  Entry e;
  while (top(e)) {
    // The paper stops at TopKey >= key(start); in floating point a vertex
    // on a shortest path ties with the start (g + h = g(start), summed in
    // another order) and may round either way: ties within the tolerance are
    // expanded too, which costs a few vertices and is never wrong.
    const Key ks = key_of(start);
    const double tie = 1e-9 * std::max(1.0, std::abs(ks.k1));
    if (!(e.key.k1 <= ks.k1 + tie) && rhs_[start] == g_[start]) break;
    const std::uint32_t u = e.cell;
    ++expansions_;
    const Key k_new = key_of(u);
    if (e.key < k_new) {
      push(u, k_new);
    } else if (g_[u] > rhs_[u]) {
      g_[u] = rhs_[u];
      in_queue_[u] = 0;
      for_each_predecessor(u, [&](std::uint32_t p, int k) {
        const double c = edge_cost(p, (k + 4) % 8);
        if (c < kInf && c + g_[u] < rhs_[p]) {
          rhs_[p] = c + g_[u];
          update_vertex(p);
        }
      });
    } else {
      g_[u] = kInf;
      if (u != goal_) rhs_[u] = best_successor_cost(u);
      update_vertex(u);
      for_each_predecessor(u, [&](std::uint32_t p, int) {
        rhs_[p] = best_successor_cost(p);
        update_vertex(p);
      });
    }
  }
}

std::int64_t DStarLite::next(std::uint32_t cell) const {
  double best = kInf;
  std::int64_t at = -1;
  for (int k = 0; k < 8; ++k) {
    const double c = edge_cost(cell, k);
    if (c == kInf) continue;
    const auto v = static_cast<std::size_t>(neighbour(cell, k));
    if (c + g_[v] < best) {
      best = c + g_[v];
      at = static_cast<std::int64_t>(v);
    }
  }
  return at;
}

}  // namespace rbfnav
