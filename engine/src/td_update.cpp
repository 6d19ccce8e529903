#include "rbfnav/td_update.hpp"

#include <algorithm>
#include <cmath>

namespace rbfnav {

double TdUpdate::apply(PrbfNetwork& net, Vec2 prev, std::uint32_t prev_nearest, double reward,
                       double v_next, EvalWorkspace& ws, const Neighbourhood* covering) {
  const double target = reward + o_.gamma * v_next;
  double prediction = 0.0;
  if (o_.update == UpdateRule::Nearest) {
    prediction = net.y(prev_nearest);
    ws.index.assign(1, prev_nearest);
    ws.phi.assign(1, 1.0);
  } else {
    prediction = covering && net.covers(*covering, prev) ? net.support_in(*covering, prev, ws) : net.support(prev, ws);
  }
  const double delta = target - prediction;
  if (o_.lambda == 0.0) {
    for (std::size_t k = 0; k < ws.index.size(); ++k)
      net.set_y(ws.index[k], net.y(ws.index[k]) + o_.eta * delta * ws.phi[k]);
    return delta;
  }
  const double decay = o_.gamma * o_.lambda;
  const double threshold = o_.trace_threshold;
  features_.clear();
  for (std::size_t k = 0; k < ws.index.size(); ++k)
    if (std::abs(ws.phi[k]) >= threshold) features_.emplace_back(ws.index[k], ws.phi[k]);
  if (!std::is_sorted(features_.begin(), features_.end()))
    std::sort(features_.begin(), features_.end());  // a KD-tree support comes unsorted
  // Merge decayed traces with the features, dropping what falls below the
  // threshold, and move every traced neuron in the same pass.
  const double step = o_.eta * delta;
  merged_.clear();
  merged_.reserve(traces_.size() + features_.size());
  auto f = features_.begin();
  const auto f_end = features_.end();
  const bool accumulate = o_.traces == TraceRule::Accumulating;
  auto keep = [&](std::uint32_t p, double e) {
    merged_.emplace_back(p, e);
    net.set_y(p, net.y(p) + step * e);
  };
  for (const Trace& t : traces_) {
    for (; f != f_end && f->first < t.first; ++f) keep(f->first, f->second);
    double e = t.second * decay;
    if (f != f_end && f->first == t.first) {
      e = accumulate ? e + f->second : std::max(e, f->second);
      ++f;
    }
    if (std::abs(e) >= threshold) keep(t.first, e);
  }
  for (; f != f_end; ++f) keep(f->first, f->second);
  std::swap(traces_, merged_);
  return delta;
}

}  // namespace rbfnav
