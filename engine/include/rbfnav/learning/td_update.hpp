// The TD update of V (paper eqs. 7, 7') and its extensions, on one
// transition x_{t-1} -> x_t with reward r:
//
//   target = r + gamma * v_next                      (v_next: V(x_t), see BootstrapRule)
//   nearest:  y* <- y* + eta (target - y*)            (= (1 - eta) y* + eta target: eq. 7')
//   gradient: y_p <- y_p + eta (target - V(x_{t-1})) phi_p(x_{t-1})  for p in the support
//
// With lambda > 0 the features (one-hot of the nearest neuron, or phi) feed
// sparse eligibility traces e <- gamma lambda e + features (accumulating) or
// max(gamma lambda e, features) (replacing); entries below trace_threshold
// are dropped, after the decay and before entering (a feature that small
// would be dropped at the next step anyway); every traced neuron moves by
// eta * delta * e_p.
//
// The traces are arrays sorted by neuron index, merged with the (sorted)
// features each step: linear, no hashing, no allocation once warm; each
// traced neuron moves as the merge passes it.
//
// Thread safety: a TdUpdate holds one run's traces: one per run, not shared.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "rbfnav/learning/options.hpp"
#include "rbfnav/network/prbf_network.hpp"

namespace rbfnav {

/// The neurons TD updates moved since the last clear(), each listed once,
/// in the order first moved (a bit per neuron: 1.25 MB for 10^7). The graph
/// planner sets exactly these back to their planned values after an epoch.
class MovedNeurons {
 public:
  /// Ready for a network of `neurons`; clears.
  void reset(std::size_t neurons) {
    bits_.assign((neurons + 63) / 64, 0);
    list_.clear();
  }
  void add(std::uint32_t p) {
    std::uint64_t& word = bits_[p >> 6];
    const std::uint64_t bit = std::uint64_t{1} << (p & 63);
    if (word & bit) return;
    word |= bit;
    list_.push_back(p);
  }
  /// reset() for a network (else empty).
  bool tracking() const { return !bits_.empty(); }
  const std::vector<std::uint32_t>& list() const { return list_; }
  void clear() {
    for (const std::uint32_t p : list_) bits_[p >> 6] = 0;  // (a word's other set bits are listed too)
    list_.clear();
  }

 private:
  std::vector<std::uint64_t> bits_;
  std::vector<std::uint32_t> list_;
};

/// The gradient rule's step over the support support() (or support_in())
/// last left in ws: y_p <- y_p + step phi_p(x) for each of its neurons, so
/// V(x) moves by step sum phi_p^2 (step: eta delta, or a replay's share of
/// its delta). moved: if not null, each neuron is added to it.
void gradient_step(PrbfNetwork& net, const EvalWorkspace& ws, double step, MovedNeurons* moved = nullptr);

class TdUpdate {
 public:
  /// Keeps a reference to options: they must outlive the TdUpdate. moved:
  /// if not null, every neuron an update moves is added to it (it must be
  /// reset() for the network's size).
  explicit TdUpdate(const LearnerOptions& options, MovedNeurons* moved = nullptr) : o_(options), moved_(moved) {}

  /// Forgets the traces (the greedy chain broke: epoch start, stuck escape).
  void reset() {
    trace_index_.clear();
    trace_e_.clear();
  }

  /// Applies one update for the transition from `prev` (whose nearest neuron
  /// is `prev_nearest`) with `reward` and bootstrap value `v_next`; returns
  /// the TD error delta. prev is in map units; prev_nearest is used only
  /// with UpdateRule::Nearest. ws is scratch space (its index and phi are
  /// overwritten). covering: a gather that may hold prev's cutoff ball (the
  /// greedy search's); used for the support when net.covers() it, else the
  /// support gathers its own.
  double apply(PrbfNetwork& net, Vec2 prev, std::uint32_t prev_nearest, double reward,
               double v_next, EvalWorkspace& ws, const Neighbourhood* covering = nullptr);

  /// Number of neurons with a live trace.
  std::size_t live_traces() const { return trace_index_.size(); }

 private:
  // The prediction V(prev) and its features into ws.index / ws.phi.
  double features(PrbfNetwork& net, Vec2 prev, std::uint32_t prev_nearest, EvalWorkspace& ws,
                  const Neighbourhood* covering) const;
  // Keeps the features with |phi| >= trace_threshold, sorted by neuron, at
  // the front of ws.index / ws.phi; returns how many.
  std::size_t traced_features(EvalWorkspace& ws);
  // Merges the decayed traces with the nf features and moves every traced
  // neuron by step * e.
  void merge_traces(PrbfNetwork& net, const EvalWorkspace& ws, std::size_t nf, double step);

  const LearnerOptions& o_;
  MovedNeurons* moved_;
  // The traces, sorted by neuron: neuron and e (and the next step's, built
  // by the merge and swapped in).
  std::vector<std::uint32_t> trace_index_, next_index_;
  std::vector<double> trace_e_, next_e_;
  // This step's features when they come unsorted (a KD-tree support).
  std::vector<std::pair<std::uint32_t, double>> sorted_features_;
};

}  // namespace rbfnav
