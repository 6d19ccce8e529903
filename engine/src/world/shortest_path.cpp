#include "rbfnav/world/shortest_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>

namespace rbfnav {

namespace {

constexpr double kSqrt2 = std::numbers::sqrt2;
constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};

struct QueueEntry {
  double key;
  double g;  // ties on key: larger g first (deeper nodes), fewer expansions
  std::uint32_t node;
  friend bool operator<(const QueueEntry& a, const QueueEntry& b) {
    return a.key != b.key ? a.key > b.key : a.g < b.g;
  }
};

// Octile length of a move by (di, dj) cells.
double octile(int di, int dj) {
  const int a = std::abs(di), b = std::abs(dj);
  return std::max(a, b) + (kSqrt2 - 1.0) * std::min(a, b);
}

}  // namespace

OctileSearch::OctileSearch(const GridWorld& grid) : grid_(grid) {
  const std::size_t n = static_cast<std::size_t>(grid.width()) * grid.height();
  g_.resize(n);
  seen_.assign(n, 0);
  closed_.assign(n, 0);
  dir_.resize(n);
}

bool OctileSearch::begin(Cell start, Cell goal) {
  expanded_ = 0;
  if (grid_.cell_blocked(start.i, start.j) || grid_.cell_blocked(goal.i, goal.j)) return false;
  if (++generation_ == 0) {  // stamps wrapped: clear them once
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  return true;
}

// Moves (i, j) along (di, dj) from its neighbour on, to the next jump point:
// the goal, or a cell where a shortest path may turn. False if the line
// ends at an obstacle first. No corner cutting: a diagonal step needs both
// side cells free, which removes the diagonal forced neighbours, and a
// straight move stops where a side opens up that was closed behind it.
bool OctileSearch::jump(int& i, int& j, int di, int dj, Cell goal) const {
  while (true) {
    i += di;
    j += dj;
    if (!free(i, j)) return false;
    if (i == goal.i && j == goal.j) return true;
    if (di != 0 && dj != 0) {
      int a = i, b = j;
      if (jump(a, b, di, 0, goal)) return true;
      a = i, b = j;
      if (jump(a, b, 0, dj, goal)) return true;
      if (!free(i + di, j) || !free(i, j + dj)) return false;
    } else if (di != 0) {
      if ((free(i, j - 1) && !free(i - di, j - 1)) || (free(i, j + 1) && !free(i - di, j + 1))) return true;
    } else {
      if ((free(i - 1, j) && !free(i - 1, j - dj)) || (free(i + 1, j) && !free(i + 1, j - dj))) return true;
    }
  }
}

// Best-first search from start to goal with the octile heuristic (A*, its
// heuristic consistent). successors(i, j, direction of arrival, relax) calls
// relax(a, b, cost, di, dj) for each cell it reaches from (i, j) at that
// cost, arriving along (di, dj).
template <class Successors>
double OctileSearch::best_first(Cell start, Cell goal, Successors&& successors) {
  if (!begin(start, goal)) return std::numeric_limits<double>::infinity();
  const int w = grid_.width();
  auto index = [w](int i, int j) { return static_cast<std::uint32_t>(j) * w + static_cast<std::uint32_t>(i); };
  const std::uint32_t s = index(start.i, start.j), t = index(goal.i, goal.j);
  std::priority_queue<QueueEntry> open;
  g_[s] = 0.0;
  seen_[s] = generation_;
  dir_[s] = {0, 0};
  open.push({octile(start.i - goal.i, start.j - goal.j), 0.0, s});
  double g = 0.0;
  auto relax = [&](int a, int b, double cost, int di, int dj) {
    const std::uint32_t m = index(a, b);
    if (closed_[m] == generation_) return;
    const double ng = g + cost;
    if (seen_[m] != generation_ || ng < g_[m]) {
      g_[m] = ng;
      seen_[m] = generation_;
      dir_[m] = {static_cast<std::int8_t>(di), static_cast<std::int8_t>(dj)};
      open.push({ng + octile(a - goal.i, b - goal.j), ng, m});
    }
  };
  while (!open.empty()) {
    const QueueEntry e = open.top();
    open.pop();
    if (closed_[e.node] == generation_ || e.g != g_[e.node]) continue;
    closed_[e.node] = generation_;
    ++expanded_;
    if (e.node == t) return e.g;
    g = e.g;
    successors(static_cast<int>(e.node % w), static_cast<int>(e.node / w), dir_[e.node], relax);
  }
  return std::numeric_limits<double>::infinity();
}

double OctileSearch::distance(Cell start, Cell goal) {
  return best_first(start, goal, [&](int i, int j, std::pair<std::int8_t, std::int8_t> arrival, auto& relax) {
    const int di = arrival.first, dj = arrival.second;
    std::pair<int, int> dirs[8];
    int n = 0;
    if (di == 0 && dj == 0) {  // the start: every direction
      for (int d = 0; d < 8; ++d) dirs[n++] = {kDi[d], kDj[d]};
    } else if (di != 0 && dj != 0) {  // arrived diagonally: its two straights and itself
      dirs[n++] = {di, 0};
      dirs[n++] = {0, dj};
      dirs[n++] = {di, dj};
    } else if (di != 0) {  // arrived along a row: ahead, and a side only where forced
      dirs[n++] = {di, 0};
      for (const int side : {1, -1})
        if (!free(i - di, j + side)) {  // else the parent reaches it as short directly
          dirs[n++] = {0, side};
          dirs[n++] = {di, side};
        }
    } else {
      dirs[n++] = {0, dj};
      for (const int side : {1, -1})
        if (!free(i + side, j - dj)) {
          dirs[n++] = {side, 0};
          dirs[n++] = {side, dj};
        }
    }
    for (int d = 0; d < n; ++d) {
      const auto [ddi, ddj] = dirs[d];
      if (ddi != 0 && ddj != 0 && (!free(i + ddi, j) || !free(i, j + ddj))) continue;
      int a = i, b = j;
      if (jump(a, b, ddi, ddj, goal)) relax(a, b, octile(a - i, b - j), ddi, ddj);
    }
  });
}

double OctileSearch::distance_reference(Cell start, Cell goal) {
  return best_first(start, goal, [&](int i, int j, std::pair<std::int8_t, std::int8_t>, auto& relax) {
    for (int d = 0; d < 8; ++d) {
      const int a = i + kDi[d], b = j + kDj[d];
      if (!free(a, b)) continue;
      const bool diagonal = d >= 4;
      if (diagonal && (!free(a, j) || !free(i, b))) continue;
      relax(a, b, diagonal ? kSqrt2 : 1.0, kDi[d], kDj[d]);
    }
  });
}

template <class F>
void AnyAngleField::for_block_around(Vec2 p, F&& f) const {
  const int ci = static_cast<int>(std::floor((p.x - raster_.origin.x) / raster_.spacing));
  const int cj = static_cast<int>(std::floor((p.y - raster_.origin.y) / raster_.spacing));
  for (int j = std::max(cj - 1, 0); j <= std::min(cj + 2, raster_.ny - 1); ++j)
    for (int i = std::max(ci - 1, 0); i <= std::min(ci + 2, raster_.nx - 1); ++i)
      f(static_cast<std::uint32_t>(static_cast<std::size_t>(j) * raster_.nx + i));
}

AnyAngleField::AnyAngleField(const World& world, Vec2 target, const Raster& raster, NodeTest usable,
                             LineOfSight line_of_sight)
    : world_(world), target_(target), raster_(raster), line_of_sight_(std::move(line_of_sight)) {
  const std::size_t n = static_cast<std::size_t>(raster.nx) * raster.ny;
  g_.assign(n, kUnreachable);
  parent_.assign(n, 0);
  std::vector<std::uint8_t> state(n, 0);  // 0 unknown, 1 usable, 2 not usable, 3 closed
  auto is_usable = [&](std::uint32_t k) {
    if (state[k] == 0) state[k] = usable(static_cast<int>(k % raster.nx), static_cast<int>(k / raster.nx)) ? 1 : 2;
    return state[k] != 2;
  };
  auto g_of = [&](std::uint32_t k) { return k == target_node() ? 0.0 : g_[k]; };
  auto los = [&](std::uint32_t a, std::uint32_t b) {
    ++los_checks_;
    return line_of_sight_(point(a), point(b));
  };
  if (world_.blocked(target)) return;
  std::priority_queue<QueueEntry> open;
  for_block_around(target, [&](std::uint32_t k) {
    if (!is_usable(k) || !los(target_node(), k)) return;
    g_[k] = rbfnav::distance(target, point(k));
    parent_[k] = target_node();
    open.push({g_[k], g_[k], k});
  });
  while (!open.empty()) {
    const QueueEntry e = open.top();
    open.pop();
    const std::uint32_t k = e.node;
    if (state[k] == 3 || e.g != g_[k]) continue;
    const int i = static_cast<int>(k % raster.nx), j = static_cast<int>(k / raster.nx);
    // Lazy Theta*: the parent was assumed visible when k was queued; check
    // it now, else take the best expanded neighbour that k sees.
    if (!los(parent_[k], k)) {
      double best = kUnreachable;
      std::uint32_t best_parent = 0;
      for (int d = 0; d < 8; ++d) {
        const int a = i + kDi[d], b = j + kDj[d];
        if (a < 0 || b < 0 || a >= raster.nx || b >= raster.ny) continue;
        const auto m = static_cast<std::uint32_t>(static_cast<std::size_t>(b) * raster.nx + a);
        if (state[m] != 3) continue;
        const double c = g_[m] + (d >= 4 ? kSqrt2 : 1.0) * raster.spacing;
        if (c < best && los(m, k)) {
          best = c;
          best_parent = m;
        }
      }
      if (best == kUnreachable) {  // no visible expanded neighbour: drop this entry
        g_[k] = kUnreachable;
        continue;
      }
      g_[k] = best;
      parent_[k] = best_parent;
    }
    state[k] = 3;
    ++reached_;
    const std::uint32_t p = parent_[k];
    const Vec2 pp = point(p);
    for (int d = 0; d < 8; ++d) {
      const int a = i + kDi[d], b = j + kDj[d];
      if (a < 0 || b < 0 || a >= raster.nx || b >= raster.ny) continue;
      const auto m = static_cast<std::uint32_t>(static_cast<std::size_t>(b) * raster.nx + a);
      if (state[m] == 3 || !is_usable(m)) continue;
      const double c = g_of(p) + rbfnav::distance(pp, point(m));
      if (c < g_[m]) {
        g_[m] = c;
        parent_[m] = p;
        open.push({c, c, m});
      }
    }
  }
  // Nodes queued but never closed keep a tentative g: unreachable.
  for (std::size_t k = 0; k < n; ++k)
    if (state[k] != 3) g_[k] = kUnreachable;
}

Vec2 AnyAngleField::point(std::uint32_t node) const {
  if (node == target_node()) return target_;
  const int i = static_cast<int>(node % raster_.nx), j = static_cast<int>(node / raster_.nx);
  return {raster_.origin.x + i * raster_.spacing, raster_.origin.y + j * raster_.spacing};
}

AnyAngleField AnyAngleField::for_map(const MapSpec& map) {
  if (const auto* grid = dynamic_cast<const GridWorld*>(map.world.get())) {
    // Cell corners; a corner is usable if one of its four cells is free,
    // and not where only two diagonal cells are free (a path bending there
    // would squeeze through it).
    auto usable = [grid](int i, int j) {
      const bool a = !grid->cell_blocked(i - 1, j - 1), b = !grid->cell_blocked(i, j - 1);
      const bool c = !grid->cell_blocked(i - 1, j), d = !grid->cell_blocked(i, j);
      const int free = a + b + c + d;
      return free > 0 && !(free == 2 && a == d);
    };
    auto los = [grid](Vec2 a, Vec2 b) { return grid->segment_clear(a, b); };
    return AnyAngleField(*grid, map.target,
                         Raster{grid->origin(), grid->cell_size(), grid->width() + 1, grid->height() + 1}, usable, los);
  }
  const Box b = map.world->bounds();
  const double h = std::max(b.width(), b.height()) / 400.0;
  const Raster raster{{b.lo.x + 0.5 * h, b.lo.y + 0.5 * h}, h, static_cast<int>(std::ceil(b.width() / h - 1e-9)),
                      static_cast<int>(std::ceil(b.height() / h - 1e-9))};
  const World* world = map.world.get();
  auto usable = [world, raster](int i, int j) {
    return !world->blocked({raster.origin.x + i * raster.spacing, raster.origin.y + j * raster.spacing});
  };
  auto los = [world](Vec2 a, Vec2 c) { return world->segment_free(a, c); };
  return AnyAngleField(*world, map.target, raster, usable, los);
}

double AnyAngleField::distance(Vec2 p) const {
  if (world_.blocked(p)) return kUnreachable;
  if (line_of_sight_(p, target_)) return rbfnav::distance(p, target_);
  double best = kUnreachable;
  for_block_around(p, [&](std::uint32_t k) {
    if (g_[k] == kUnreachable) return;
    const std::uint32_t parent = parent_[k];
    const double gp = parent == target_node() ? 0.0 : g_[parent];
    if (line_of_sight_(p, point(parent))) {
      best = std::min(best, rbfnav::distance(p, point(parent)) + gp);
    } else if (line_of_sight_(p, point(k))) {
      best = std::min(best, rbfnav::distance(p, point(k)) + g_[k]);
    }
  });
  return best;
}

}  // namespace rbfnav
