#include "rbfnav/learning/td_update.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace rbfnav {

void gradient_step(PrbfNetwork& net, const EvalWorkspace& ws, double step, MovedNeurons* moved) {
  double* const y = net.ys_for_writing().data();
  for (std::size_t k = 0; k < ws.index.size(); ++k) {
    y[ws.index[k]] += step * ws.phi[k];
    if (moved) moved->add(ws.index[k]);
  }
}

double TdUpdate::features(PrbfNetwork& net, Vec2 prev, std::uint32_t prev_nearest, EvalWorkspace& ws,
                          const Neighbourhood* covering) const {
  if (o_.update == UpdateRule::Nearest) {
    ws.index.assign(1, prev_nearest);
    ws.phi.assign(1, 1.0);
    return net.y(prev_nearest);
  }
  // With traces, only the entries with phi >= trace_threshold are kept (the
  // rest would be dropped before entering).
  const double min_phi = o_.lambda == 0.0 ? 0.0 : o_.trace_threshold;
  return covering && net.covers(*covering, prev) ? net.support_in(*covering, prev, ws, min_phi)
                                                 : net.support(prev, ws, min_phi);
}

double TdUpdate::apply(PrbfNetwork& net, Vec2 prev, std::uint32_t prev_nearest, double reward,
                       double v_next, EvalWorkspace& ws, const Neighbourhood* covering) {
  const double target = reward + o_.gamma * v_next;
  const double delta = target - features(net, prev, prev_nearest, ws, covering);
  if (o_.lambda == 0.0) {
    gradient_step(net, ws, o_.eta * delta, moved_);
    return delta;
  }
  const std::size_t nf = traced_features(ws);
  merge_traces(net, ws, nf, o_.eta * delta);
  return delta;
}

std::size_t TdUpdate::traced_features(EvalWorkspace& ws) {
  // The entries with |phi| >= threshold (support_in left out the rest of a
  // gradient support), sorted by neuron (a KD-tree support comes unsorted).
  const double threshold = o_.trace_threshold;
  std::uint32_t* f_index = ws.index.data();
  double* f_phi = ws.phi.data();
  std::size_t nf = 0;
  for (std::size_t k = 0; k < ws.index.size(); ++k) {
    f_index[nf] = f_index[k];
    f_phi[nf] = f_phi[k];
    nf += std::abs(f_phi[k]) >= threshold;
  }
  if (!std::is_sorted(f_index, f_index + nf)) {
    sorted_features_.clear();
    for (std::size_t k = 0; k < nf; ++k) sorted_features_.emplace_back(f_index[k], f_phi[k]);
    std::sort(sorted_features_.begin(), sorted_features_.end());
    for (std::size_t k = 0; k < nf; ++k) std::tie(ws.index[k], ws.phi[k]) = sorted_features_[k];
  }
  return nf;
}

void TdUpdate::merge_traces(PrbfNetwork& net, const EvalWorkspace& ws, std::size_t nf, double step) {
  // Merge the decayed traces with the features, dropping what falls below
  // the threshold, and move every traced neuron by step e in the same pass
  // (each neuron once). Between two features, the traces only decay: a
  // tight loop.
  const double decay = o_.gamma * o_.lambda;
  const double threshold = o_.trace_threshold;
  const std::uint32_t* f_index = ws.index.data();
  const double* f_phi = ws.phi.data();
  double* const y = net.ys_for_writing().data();
  const std::size_t nt = trace_index_.size();
  next_index_.resize(nt + nf);
  next_e_.resize(nt + nf);
  const std::uint32_t* __restrict t_index = trace_index_.data();
  const double* __restrict t_e = trace_e_.data();
  std::uint32_t* __restrict out_index = next_index_.data();
  double* __restrict out_e = next_e_.data();
  const bool accumulate = o_.traces == TraceRule::Accumulating;
  std::size_t m = 0, t = 0;
  auto emit = [&](std::uint32_t p, double e, bool keep) {
    out_index[m] = p;
    out_e[m] = e;
    const double moved = y[p] + step * e;
    y[p] = keep ? moved : y[p];
    m += keep;
  };
  for (std::size_t f = 0;; ++f) {
    const std::uint32_t bound = f < nf ? f_index[f] : std::numeric_limits<std::uint32_t>::max();
    for (; t < nt && t_index[t] < bound; ++t) {
      const double e = t_e[t] * decay;
      emit(t_index[t], e, std::abs(e) >= threshold);
    }
    if (f == nf) break;
    if (t < nt && t_index[t] == bound) {
      const double decayed = t_e[t] * decay;
      const double e = accumulate ? decayed + f_phi[f] : std::max(decayed, f_phi[f]);
      emit(bound, e, std::abs(e) >= threshold);
      ++t;
    } else {  // a new trace (every neuron the merge moves entered as one: traces start empty)
      emit(bound, f_phi[f], true);
      if (moved_) moved_->add(bound);
    }
  }
  next_index_.resize(m);
  next_e_.resize(m);
  std::swap(trace_index_, next_index_);
  std::swap(trace_e_, next_e_);
}

}  // namespace rbfnav
