#include "rbfnav/learning/candidate_search.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/tsan_handoff.hpp"

namespace rbfnav {

CandidateSearch::CandidateSearch(int k, double radius, bool reachable_only, SearchOptions options, double reach)
    : radius_(radius), reach_(std::max(radius, reach)), reachable_only_(reachable_only), options_(options) {
  for (int i = 0; i < k; ++i) {
    const double a = 2.0 * std::numbers::pi * i / k;
    angles_.push_back(a);
    directions_.push_back(direction(a));
  }
}

void CandidateSearch::evaluate_shared(const PrbfNetwork& net, Vec2 pos, EvalWorkspace& ws) const {
  Neighbourhood& nb = ws.search;
  const double need = radius_ + net.structure().cutoff();
  const bool cached = options_.cache_margin > 0.0 && nb.network_id == net.id() &&
                      distance(pos, nb.origin) + need <= nb.radius;
  if (!cached)
    net.gather(pos, need + options_.cache_margin, nb, ws);
  else if (nb.version != net.version())
    net.refresh(nb);
  const std::size_t k = ws.candidate.size();
  ws.qx.resize(k);
  ws.qy.resize(k);
  ws.num.resize(k);
  ws.den.resize(k);
  for (std::size_t j = 0; j < k; ++j) {
    const Vec2 c = pos + radius_ * directions_[ws.candidate[j]];
    ws.qx[j] = static_cast<float>(c.x - nb.origin.x);
    ws.qy[j] = static_cast<float>(c.y - nb.origin.y);
  }
  const std::size_t n = nb.size();
  const std::size_t scratch = PrbfNetwork::sums_scratch_floats(nb);
  ws.extra_num.resize(k);
  ws.extra_den.resize(k);
  auto block = [&](std::size_t b, std::size_t e, std::vector<float>& scratch_space) {
    net.sums_in(nb, e - b, ws.qx.data() + b, ws.qy.data() + b, ws.num.data() + b, ws.den.data() + b,
                ws.extra_num.data() + b, ws.extra_den.data() + b, scratch_space.data());
  };
  const auto threshold = static_cast<std::size_t>(options_.parallel_threshold);
  if (threshold > 0 && k * n >= threshold && k >= 4) {
    detail::TsanHandoff handoff;
    handoff.before_loop();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, k, 2), [&](const tbb::blocked_range<std::size_t>& r) {
      handoff.enter_body();
      std::vector<float> own(scratch);
      block(r.begin(), r.end(), own);
      handoff.leave_body();
    });
    handoff.after_loop();
  } else {
    // Grown, never shrunk: support_in shares it (a resize each way would
    // zero the difference every step).
    if (ws.lattice_scratch.size() < scratch) ws.lattice_scratch.resize(scratch);
    block(0, k, ws.lattice_scratch);
  }
}

void CandidateSearch::admissible(const RangeSensor& sensor, Vec2 pos, EvalWorkspace& ws,
                                 double clearance_hint) const {
  const Box bounds = sensor.bounds();
  const bool all_clear = clearance_hint > reach_ * (1.0 + 1e-9);
  ws.candidate.clear();
  for (std::size_t i = 0; i < directions_.size(); ++i) {
    if (!all_clear) {
      const Vec2 c = pos + radius_ * directions_[i];
      if (!bounds.contains(c)) continue;
      if (reachable_only_ && !sensor.reaches(pos, reach_ == radius_ ? c : pos + reach_ * directions_[i])) continue;
    }
    ws.candidate.push_back(static_cast<int>(i));
  }
}

CandidateChoice CandidateSearch::choose_admissible(const PrbfNetwork& net, Vec2 pos, EvalWorkspace& ws) const {
  CandidateChoice best;
  if (ws.candidate.empty()) return best;
  const std::size_t k = ws.candidate.size();
  std::vector<double>& values = ws.num;  // num / den, or the values themselves
  if (options_.shared_gather) {
    evaluate_shared(net, pos, ws);
    for (std::size_t j = 0; j < k; ++j) {
      const Vec2 c = pos + radius_ * directions_[ws.candidate[j]];
      values[j] = ws.den[j] > 0.0 ? ws.num[j] / ws.den[j] : net.y(net.nearest(c));
    }
  } else {
    values.resize(k);
    for (std::size_t j = 0; j < k; ++j)
      values[j] = net.value(pos + radius_ * directions_[ws.candidate[j]], ws);
  }
  for (std::size_t j = 0; j < k; ++j) {
    if (!best.found || values[j] > best.value) {
      best.found = true;
      best.candidate = ws.candidate[j];
      best.value = values[j];
    }
  }
  best.point = pos + radius_ * directions_[best.candidate];
  best.heading = angles_[best.candidate];
  return best;
}

}  // namespace rbfnav
