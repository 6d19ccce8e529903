#include "rbfnav/td_update.hpp"

#include <algorithm>
#include <cmath>

namespace rbfnav {

double TdUpdate::apply(PrbfNetwork& net, Vec2 prev, std::uint32_t prev_nearest, double reward,
                       double v_next, EvalWorkspace& ws) {
  const double target = reward + o_.gamma * v_next;
  double prediction = 0.0;
  if (o_.update == UpdateRule::Nearest) {
    prediction = net.y(prev_nearest);
    ws.index.assign(1, prev_nearest);
    ws.phi.assign(1, 1.0);
  } else {
    prediction = net.support(prev, ws);
  }
  const double delta = target - prediction;
  if (o_.lambda == 0.0) {
    for (std::size_t k = 0; k < ws.index.size(); ++k)
      net.set_y(ws.index[k], net.y(ws.index[k]) + o_.eta * delta * ws.phi[k]);
    return delta;
  }
  const double decay = o_.gamma * o_.lambda;
  for (auto it = traces_.begin(); it != traces_.end();) {
    it->second *= decay;
    it = std::abs(it->second) < o_.trace_threshold ? traces_.erase(it) : std::next(it);
  }
  for (std::size_t k = 0; k < ws.index.size(); ++k) {
    double& e = traces_[ws.index[k]];
    e = o_.traces == TraceRule::Accumulating ? e + ws.phi[k] : std::max(e, ws.phi[k]);
  }
  for (const auto& [i, e] : traces_) net.set_y(i, net.y(i) + o_.eta * delta * e);
  return delta;
}

}  // namespace rbfnav
