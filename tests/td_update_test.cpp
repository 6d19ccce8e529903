// The TD update on tiny networks, against numbers computed by hand here.
#include <gtest/gtest.h>

#include <cmath>

#include "rbfnav/learning/td_update.hpp"

namespace rbfnav {
namespace {

// Three neurons: lattice (0,0), (1,0) and the target neuron at (3,0).
// sigma_negative 0.5, sigma_positive 1.0: w = 2 and 0.5.
std::shared_ptr<const NetworkStructure> tiny() {
  return std::make_shared<const NetworkStructure>(
      NeuronLayout::lattice_with_target({{0, 0}, {1, 0}}, 1.0, {3, 0}), 0.5, 1.0, 1e-6);
}

TEST(TdUpdate, NearestIsEquation7Prime) {
  LearnerOptions o;
  o.update = UpdateRule::Nearest;
  o.eta = 0.1;
  o.gamma = 0.9;
  PrbfNetwork net(tiny(), {5.0, 1.0, 2.0});
  TdUpdate td(o);
  EvalWorkspace ws;
  // y* <- (1 - eta) y* + eta (r + gamma V(x_t)) = 0.9 * 5 + 0.1 * (-0.1 + 0.9 * 4) = 4.85
  const double delta = td.apply(net, {0.2, 0}, 0, -0.1, 4.0, ws);
  EXPECT_NEAR(net.y(0), 4.85, 1e-12);
  EXPECT_NEAR(delta, 3.5 - 5.0, 1e-12);
  EXPECT_EQ(net.y(1), 1.0);  // only the nearest neuron moves
  EXPECT_EQ(net.y(2), 2.0);
  // Target reached: r_p = 2.5 with the bootstrap term (the literal formula).
  td.apply(net, {2.9, 0}, 2, 2.5, 10.0, ws);
  EXPECT_NEAR(net.y(2), 0.9 * 2.0 + 0.1 * (2.5 + 9.0), 1e-12);
}

TEST(TdUpdate, SignFlipNarrowsTheNeuron) {
  LearnerOptions o;
  o.eta = 0.5;
  o.gamma = 0.9;
  PrbfNetwork net(tiny(), {0.05, 1.0, 2.0});
  EXPECT_EQ(net.w(0), 0.5);
  TdUpdate td(o);
  EvalWorkspace ws;
  td.apply(net, {0, 0}, 0, -0.1, 0.0, ws);  // 0.05 + 0.5 * (-0.1 - 0.05) = -0.025
  EXPECT_NEAR(net.y(0), -0.025, 1e-15);
  EXPECT_EQ(net.w(0), 2.0);
}

TEST(TdUpdate, GradientMovesTheSupportByPhi) {
  LearnerOptions o;
  o.update = UpdateRule::Gradient;
  o.eta = 0.5;
  o.gamma = 0.9;
  const std::vector<double> y0{2.0, 1.0, 3.0};  // all positive: w = 0.5
  PrbfNetwork net(tiny(), y0);
  TdUpdate td(o);
  EvalWorkspace ws;
  const Vec2 x{0.25, 0};
  const double g[3] = {std::exp(-0.5 * 0.0625), std::exp(-0.5 * 0.5625), std::exp(-0.5 * 2.75 * 2.75)};
  const double den = g[0] + g[1] + g[2];
  const double v = (2.0 * g[0] + 1.0 * g[1] + 3.0 * g[2]) / den;
  const double target = 0.0 + 0.9 * 1.5;
  const double delta = td.apply(net, x, 0, 0.0, 1.5, ws);
  // The support's Gaussians are float (kernels/gaussian_sums.hpp): 1e-6 relative.
  EXPECT_NEAR(delta, target - v, 1e-6 * std::abs(v));
  for (int p = 0; p < 3; ++p)
    EXPECT_NEAR(net.y(p), y0[p] + 0.5 * (target - v) * g[p] / den, 1e-6 * y0[p]) << "neuron " << p;
}

TEST(TdUpdate, AccumulatingAndReplacingTraces) {
  LearnerOptions o;
  o.update = UpdateRule::Nearest;
  o.eta = 0.1;
  o.gamma = 0.9;
  o.lambda = 0.5;
  o.trace_threshold = 1e-6;
  EvalWorkspace ws;
  {
    PrbfNetwork net(tiny(), {5.0, 1.0, 2.0});
    TdUpdate td(o);
    const double d1 = td.apply(net, {0, 0}, 0, 0.0, 4.0, ws);  // e = {0: 1}
    EXPECT_NEAR(net.y(0), 5.0 + 0.1 * d1, 1e-12);
    const double y0_after_1 = net.y(0);
    const double d2 = td.apply(net, {1, 0}, 1, 0.0, 3.0, ws);  // e = {0: 0.45, 1: 1}
    EXPECT_NEAR(d2, 0.9 * 3.0 - 1.0, 1e-12);
    EXPECT_NEAR(net.y(1), 1.0 + 0.1 * d2, 1e-12);
    EXPECT_NEAR(net.y(0), y0_after_1 + 0.1 * d2 * 0.45, 1e-12);
    EXPECT_EQ(td.live_traces(), 2u);
    // The same neuron again: accumulating gives e_1 = 0.45 + 1.
    const double y1 = net.y(1);
    const double d3 = td.apply(net, {1, 0}, 1, 0.0, 3.0, ws);
    EXPECT_NEAR(net.y(1), y1 + 0.1 * d3 * 1.45, 1e-12);
    td.reset();
    EXPECT_EQ(td.live_traces(), 0u);
  }
  {
    o.traces = TraceRule::Replacing;
    PrbfNetwork net(tiny(), {5.0, 1.0, 2.0});
    TdUpdate td(o);
    td.apply(net, {1, 0}, 1, 0.0, 3.0, ws);
    const double y1 = net.y(1);
    const double d = td.apply(net, {1, 0}, 1, 0.0, 3.0, ws);  // replacing: e_1 = max(0.45, 1)
    EXPECT_NEAR(net.y(1), y1 + 0.1 * d * 1.0, 1e-12);
  }
  {
    o.traces = TraceRule::Accumulating;
    o.lambda = 0.1;
    o.trace_threshold = 0.1;  // gamma lambda = 0.09 < 0.1: old traces drop at once
    PrbfNetwork net(tiny(), {5.0, 1.0, 2.0});
    TdUpdate td(o);
    td.apply(net, {0, 0}, 0, 0.0, 4.0, ws);
    const double y0 = net.y(0);
    td.apply(net, {1, 0}, 1, 0.0, 3.0, ws);
    EXPECT_EQ(net.y(0), y0);
    EXPECT_EQ(td.live_traces(), 1u);
  }
}

TEST(MovedNeurons, ListsEachNeuronOnceInTheOrderFirstMoved) {
  MovedNeurons moved;
  EXPECT_FALSE(moved.tracking());
  moved.reset(200);
  ASSERT_TRUE(moved.tracking());
  // 63, 64 and 65 straddle a word of the bit set; 199 is the last neuron.
  for (const std::uint32_t p : {64u, 63u, 64u, 0u, 199u, 65u, 63u, 0u}) moved.add(p);
  EXPECT_EQ(moved.list(), (std::vector<std::uint32_t>{64, 63, 0, 199, 65}));
  // clear() forgets every one, also those sharing a word with another.
  moved.clear();
  EXPECT_TRUE(moved.list().empty());
  for (const std::uint32_t p : {65u, 1u, 65u, 64u}) moved.add(p);
  EXPECT_EQ(moved.list(), (std::vector<std::uint32_t>{65, 1, 64}));
  // reset() for another network clears as well.
  moved.reset(10);
  moved.add(9);
  EXPECT_EQ(moved.list(), (std::vector<std::uint32_t>{9}));
}

}  // namespace
}  // namespace rbfnav
