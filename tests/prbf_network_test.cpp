// The PRBF network: eq. 5 on small cases by hand, widths that follow the
// sign of y, the truncation bound itself, and truncated against dense
// evaluation within that bound (initial bump, optimistic and learned values).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "rbfnav/base/error.hpp"
#include "rbfnav/learning/learner.hpp"
#include "rbfnav/network/prbf_network.hpp"
#include "rbfnav/base/rng.hpp"
#include "rbfnav/world/text_map.hpp"
#include "rbfnav/network/truncation.hpp"

namespace rbfnav {
namespace {

// value()'s float rounding on top of the truncation bound: the kernel's
// (|e| + 4 + n / L) 2^-23 per term, with the exponents that matter (|e| of a
// few) and about 200 neighbours over >= 4 lanes: well below 2e-5 relative.
constexpr double kFloatSlack = 2e-5;

std::shared_ptr<const NetworkStructure> small_structure(double h = 1.0, double sigma = 0.5,
                                                        double ratio = 2.0, double eps = 1e-6) {
  return std::make_shared<const NetworkStructure>(
      NeuronLayout::lattice_with_target({{0, 0}, {8, 6}}, h, {4.5, 3.5}), sigma, sigma * ratio, eps);
}

TEST(PrbfNetwork, WidthFollowsSignOfY) {
  const auto s = small_structure();
  PrbfNetwork net(s, std::vector<double>(s->layout().size(), 1.0));
  EXPECT_DOUBLE_EQ(s->w_positive(), 1.0 / (2 * 1.0 * 1.0));  // sigma 1.0
  EXPECT_DOUBLE_EQ(s->w_negative(), 1.0 / (2 * 0.5 * 0.5));  // sigma 0.5: twice as narrow
  EXPECT_EQ(net.w(3), s->w_positive());
  net.set_y(3, -0.2);
  EXPECT_EQ(net.w(3), s->w_negative());
  net.set_y(3, 0.0);  // y <= 0 is "negative"
  EXPECT_EQ(net.w(3), s->w_negative());
  net.set_y(3, 0.1);
  EXPECT_EQ(net.w(3), s->w_positive());
}

TEST(PrbfNetwork, ValueByHand) {
  // Point (0.5, 0): neurons (0,0) and (1,0) at distance 0.5, (0,1) and (1,1)
  // at sqrt(1.25), etc. Check eq. 5 against a sum written out here.
  const auto s = small_structure();
  std::vector<double> y(s->layout().size(), 0.0);
  y[0] = 2.0;   // (0, 0), positive: w = 0.5
  y[1] = -1.0;  // (1, 0), negative: w = 2
  PrbfNetwork net(s, y);
  const Vec2 x{0.5, 0.0};
  double num = 0, den = 0;
  for (std::size_t i = 0; i < s->layout().size(); ++i) {
    const double w = y[i] > 0 ? 0.5 : 2.0;
    const double g = std::exp(-w * norm_sq(s->layout().centre(i) - x));
    num += y[i] * g;
    den += g;
  }
  EXPECT_NEAR(net.value_dense(x), num / den, 1e-14);
  EvalWorkspace ws;
  EXPECT_NEAR(net.value_truncated_f64(x, ws), num / den, 1e-6 * net.max_abs_y());
  EXPECT_NEAR(net.value(x, ws), num / den, (1e-6 + kFloatSlack) * net.max_abs_y());
  // A constant y gives that constant everywhere.
  PrbfNetwork flat(s, std::vector<double>(s->layout().size(), 4.25));
  EXPECT_NEAR(flat.value({3.3, 2.1}, ws), 4.25, 4.25 * 1e-6);  // float sums
  // values() is value() at each point.
  const std::vector<Vec2> xs{{0.5, 0}, {2, 2}, {7.9, 5.9}};
  std::vector<double> out(3);
  net.values(xs, out, ws);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out[i], net.value(xs[i], ws));
}

// A network of the small structure with values uniform in [-3, 3] from rng.
PrbfNetwork random_sign_network(Rng& rng, std::shared_ptr<const NetworkStructure> s = small_structure()) {
  std::vector<double> y(s->layout().size());
  for (double& v : y) v = rng.uniform(-3, 3);
  return PrbfNetwork(s, std::move(y));
}

TEST(PrbfNetwork, SupportWeightsAreNormalizedAndGiveV) {
  Rng rng(2);
  const PrbfNetwork net = random_sign_network(rng);
  EvalWorkspace ws;
  const Vec2 x{3.7, 2.2};
  const double v = net.support(x, ws);
  double sum = 0, dot = 0;
  for (std::size_t k = 0; k < ws.index.size(); ++k) {
    sum += ws.phi[k];
    dot += ws.phi[k] * net.y(ws.index[k]);
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR(dot, v, 1e-12);
  EXPECT_NEAR(v, net.value(x, ws), kFloatSlack * net.max_abs_y());
}

TEST(PrbfNetwork, SupportAboveAThresholdKeepsExactlyThoseEntries) {
  // A TD update with traces asks only for phi >= min_phi: the same entries,
  // bit for bit, in the same order, as the whole support filtered, and the
  // same V.
  Rng rng(5);
  const PrbfNetwork net = random_sign_network(rng);
  EvalWorkspace ws;
  for (int q = 0; q < 50; ++q) {
    const Vec2 x{rng.uniform(1, 8), rng.uniform(1, 5)};
    const double v_all = net.support(x, ws);
    const std::vector<std::uint32_t> index = ws.index;
    const std::vector<double> phi = ws.phi;
    for (double min_phi : {1e-3, 0.02, 0.1}) {
      std::vector<std::uint32_t> want_index;
      std::vector<double> want_phi;
      for (std::size_t k = 0; k < index.size(); ++k)
        if (phi[k] >= min_phi) {
          want_index.push_back(index[k]);
          want_phi.push_back(phi[k]);
        }
      ASSERT_FALSE(want_index.empty());
      ASSERT_LT(want_index.size(), index.size());
      EXPECT_EQ(net.support(x, ws, min_phi), v_all);
      EXPECT_EQ(ws.index, want_index);
      EXPECT_EQ(ws.phi, want_phi);
    }
  }
}

// A larger lattice (41 x 31 and the target neuron) with random values of
// both signs, and a gather around (20, 15) that covers the cutoff balls of
// every point within 4 of it: what batched replay evaluates its groups in.
PrbfNetwork random_wide_network(Rng& rng) {
  return random_sign_network(rng, std::make_shared<const NetworkStructure>(
                                      NeuronLayout::lattice_with_target({{0, 0}, {40, 30}}, 1.0, {20.5, 15.5}), 0.5,
                                      1.0, 1e-6));
}

TEST(PrbfNetwork, BatchedSumsOverAGatherGiveTheOnePointValues) {
  Rng rng(7);
  const PrbfNetwork net = random_wide_network(rng);
  EvalWorkspace ws;
  Neighbourhood nb;
  const Vec2 c{20.0, 15.0};
  net.gather(c, 4.0 + net.structure().cutoff(), nb, ws);
  ASSERT_GT(nb.lattice_count, 0u);
  ASSERT_LT(nb.lattice_count, nb.size());  // the target neuron too
  const std::size_t k = 70;  // (more than one block of the kernel's)
  std::vector<Vec2> xs;
  std::vector<float> qx, qy;
  for (std::size_t j = 0; j < k; ++j) {
    const double a = rng.uniform(0, 6.283), r = rng.uniform(0, 4);
    xs.push_back(c + r * direction(a));
    qx.push_back(static_cast<float>(xs.back().x - nb.origin.x));
    qy.push_back(static_cast<float>(xs.back().y - nb.origin.y));
  }
  std::vector<double> num(k), den(k), extra_num(k), extra_den(k);
  std::vector<float> scratch(PrbfNetwork::sums_scratch_floats(nb));
  net.sums_in(nb, k, qx.data(), qy.data(), num.data(), den.data(), extra_num.data(), extra_den.data(), scratch.data());
  for (std::size_t j = 0; j < k; ++j) {
    ASSERT_TRUE(net.covers(nb, xs[j]));
    EXPECT_NEAR(num[j] / den[j], net.value_in(nb, xs[j]), kFloatSlack * net.max_abs_y()) << j;
    EXPECT_NEAR(num[j] / den[j], net.value_truncated_f64(xs[j], ws), (1e-6 + kFloatSlack) * net.max_abs_y()) << j;
  }
}

TEST(PrbfNetwork, FloatSupportOverAGatherKeepsTheNeuronsAboveEps) {
  Rng rng(8);
  const PrbfNetwork net = random_wide_network(rng);
  const double eps = net.structure().tolerance();
  EvalWorkspace ws, own;
  Neighbourhood nb;
  const Vec2 c{20.0, 15.0};
  net.gather(c, 4.0 + net.structure().cutoff(), nb, ws);
  for (int q = 0; q < 50; ++q) {
    const Vec2 x = c + rng.uniform(0, 4) * direction(rng.uniform(0, 6.283));
    // The reference: the point's own cutoff ball, in double.
    const double v = net.support(x, own);
    std::vector<std::pair<std::uint32_t, double>> want;
    for (std::size_t k = 0; k < own.index.size(); ++k) want.emplace_back(own.index[k], own.phi[k]);
    const double v_f32 = net.support_in_f32(nb, x, ws, eps);
    EXPECT_NEAR(v_f32, v, kFloatSlack * net.max_abs_y());
    ASSERT_EQ(ws.slot.size(), ws.index.size());
    std::map<std::uint32_t, double> got;
    for (std::size_t k = 0; k < ws.index.size(); ++k) {
      EXPECT_EQ(nb.index[ws.slot[k]], ws.index[k]);
      EXPECT_LE(distance(net.structure().layout().centre(ws.index[k]), x), net.structure().cutoff());
      got[ws.index[k]] = ws.phi[k];
    }
    // Every neuron of the ball above eps is kept (and some below it, on
    // the disc where either width could be above), each with its phi to
    // float accuracy; none beyond the cutoff.
    std::size_t above = 0;
    for (const auto& [i, phi] : want) {
      if (got.count(i)) {
        EXPECT_NEAR(got[i], phi, 1e-5 * phi + 1e-12) << "neuron " << i;
      }
      if (phi >= eps) {
        ++above;
        ASSERT_TRUE(got.count(i)) << "neuron " << i << " phi " << phi;
      }
    }
    EXPECT_LT(got.size(), want.size());  // fewer than the whole ball
    EXPECT_GE(got.size(), above);
  }
}

TEST(PrbfNetwork, AStepInAGatherKeepsTheGatherCurrent) {
  Rng rng(9);
  PrbfNetwork net = random_wide_network(rng);
  EvalWorkspace ws, fresh_ws;
  Neighbourhood nb, fresh;
  const Vec2 c{20.0, 15.0};
  const double radius = 4.0 + net.structure().cutoff();
  net.gather(c, radius, nb, ws);
  for (int q = 0; q < 20; ++q) {
    const Vec2 x = c + rng.uniform(0, 4) * direction(rng.uniform(0, 6.283));
    const std::vector<double> before(net.ys().begin(), net.ys().end());
    net.support_in_f32(nb, x, ws, net.structure().tolerance());
    const double step = q % 2 == 0 ? 4.0 : -6.0;  // big enough to turn signs, and so widths
    net.step_in(nb, ws, step);
    for (std::size_t k = 0; k < ws.index.size(); ++k)
      EXPECT_EQ(net.y(ws.index[k]), before[ws.index[k]] + step * ws.phi[k]);
    ASSERT_TRUE(net.covers(nb, x)) << q;
    // The same values as a gather made now.
    net.gather(c, radius, fresh, fresh_ws);
    ASSERT_EQ(nb.y, fresh.y) << q;
    ASSERT_EQ(std::vector<float>(nb.w.begin() + static_cast<long>(nb.lattice_count), nb.w.end()),
              std::vector<float>(fresh.w.begin() + static_cast<long>(fresh.lattice_count), fresh.w.end()));
    const Vec2 z = c + rng.uniform(0, 4) * direction(rng.uniform(0, 6.283));
    EXPECT_EQ(net.value_in(nb, z), net.value_in(fresh, z));
  }
  // A support from another gather: nb goes stale (and covers() says so).
  net.support(c, ws);
  net.step_in(nb, ws, 1.0);
  EXPECT_FALSE(net.covers(nb, c));
}

TEST(Truncation, TailBoundHoldsOnALattice) {
  // Sum the tail of a large lattice by brute force from points in one cell.
  // The bound must hold, and be tight: the radius at which the bound falls to
  // the true tail is within h of r.
  const double h = 1.0;
  for (double s : {0.5, 1.0, 1.7}) {
    for (double r : {3.0, 5.0, 8.0}) {
      double worst = 0;
      Rng rng(9);
      for (int q = 0; q < 20; ++q) {
        const Vec2 x{rng.uniform(0, h), rng.uniform(0, h)};
        double tail = 0;
        for (int i = -60; i <= 60; ++i)
          for (int j = -60; j <= 60; ++j) {
            const double d2 = norm_sq(Vec2{i * h, j * h} - x);
            if (d2 >= r * r) tail += std::exp(-d2 / (2 * s * s));
          }
        worst = std::max(worst, tail);
      }
      EXPECT_LE(worst, lattice_tail_bound(r, h, s)) << "s=" << s << " r=" << r;
      EXPECT_LE(lattice_tail_bound(r + h, h, s), worst) << "s=" << s << " r=" << r;
    }
  }
}

TEST(Truncation, MinDenominatorHoldsOnALattice) {
  // The smallest denominator over many points of a cell, by brute force with
  // the narrowest width everywhere: at least the bound, and not far above it.
  for (double s : {0.3, 0.5, 1.0}) {
    const double w = 1 / (2 * s * s);
    double lowest = INFINITY;
    for (int a = 0; a <= 50; ++a)
      for (int b = 0; b <= 50; ++b) {
        const Vec2 x{a / 50.0, b / 50.0};
        double d = 0;
        for (int i = -8; i <= 8; ++i)
          for (int j = -8; j <= 8; ++j) d += std::exp(-w * norm_sq(Vec2{double(i), double(j)} - x));
        lowest = std::min(lowest, d);
      }
    for (int ring : {1, 2}) {
      const double bound = lattice_min_denominator(1.0, s, ring);
      EXPECT_LE(bound, lowest) << "s=" << s << " ring " << ring;
      EXPECT_GE(bound, std::exp(-1 / (4 * s * s))) << "s=" << s;  // never below one neuron's
    }
    EXPECT_GE(lattice_min_denominator(1.0, s, 2), 0.75 * lowest) << "s=" << s;
  }
}

TEST(Truncation, CutoffIsTheSmallestRadiusMeetingTheTolerance) {
  for (double eps : {1e-3, 1e-6, 1e-9}) {
    const double r = cutoff_for_tolerance(eps, 1.0, 0.5, 1.0);
    ASSERT_GE(r, 2 * std::sqrt(2.0));  // so the 4 x 4 block's denominator bound applies
    const double d_min = lattice_min_denominator(1.0, 0.5, 2);
    EXPECT_LE(2 * lattice_tail_bound(r, 1.0, 1.0) / d_min, eps);
    EXPECT_GT(2 * lattice_tail_bound(r - 0.01, 1.0, 1.0) / d_min, eps);
  }
  // Tighter tolerance, wider neurons: larger cutoff.
  EXPECT_LT(cutoff_for_tolerance(1e-3, 1, 0.5, 1), cutoff_for_tolerance(1e-9, 1, 0.5, 1));
  EXPECT_LT(cutoff_for_tolerance(1e-6, 1, 0.5, 1), cutoff_for_tolerance(1e-6, 1, 0.5, 2));
}

// Widths far too narrow or too wide for the spacing: the search ends with
// a domain_error at once (issue 21 found it looping for ever: spacing 16
// with width 0.25 underflows the denominator's bound to 0, a width of 1e10
// doubled the radius without end), and a run names the key.
TEST(Truncation, ImpossibleWidthsEndTheSearchWithAnError) {
  EXPECT_THROW(cutoff_for_tolerance(1e-6, 16.0, 0.25, 0.5), std::domain_error);
  EXPECT_THROW(cutoff_for_tolerance(1e-6, 0.5, 1e10, 2e10), std::domain_error);
  EXPECT_NO_THROW(cutoff_for_tolerance(1e-6, 12.0, 0.25, 0.5));  // underflows nowhere yet
  const MapSpec map = parse_text_map("name room\nbounds 0 0 40 40\ntarget 30 20\n", "room");
  ExperimentOptions o = preset_options("mapping");
  o.network.lattice_spacing = 16.0;
  try {
    make_network_structure(map, o);
    ADD_FAILURE() << "spacing 16 with width 0.25 built a network";
  } catch (const OptionError& e) {
    EXPECT_EQ(e.key(), "network.sigma_negative");
    EXPECT_NE(std::string(e.what()).find("network.lattice_spacing 16"), std::string::npos) << e.what();
  }
}

// Worst |truncated - dense| over random points, relative to max |y|: for the
// double truncated sum (the truncation error alone) and for value() (float).
struct Worst {
  double f64 = 0, f32 = 0;
};
Worst worst_relative_error(const PrbfNetwork& net, Box b, int points, std::uint64_t seed) {
  Rng rng(seed);
  EvalWorkspace ws;
  Worst w;
  for (int i = 0; i < points; ++i) {
    const Vec2 x{rng.uniform(b.lo.x, b.hi.x), rng.uniform(b.lo.y, b.hi.y)};
    const double dense = net.value_dense(x);
    w.f64 = std::max(w.f64, std::abs(net.value_truncated_f64(x, ws) - dense));
    w.f32 = std::max(w.f32, std::abs(net.value(x, ws) - dense));
  }
  w.f64 /= net.max_abs_y();
  w.f32 /= net.max_abs_y();
  return w;
}



TEST(Truncation, TruncatedMatchesDenseWithinBound) {
  const MapSpec map = parse_text_map("bounds 0 0 30 24\ntarget 25 20\nrect 10 5 12 18\n", "t.map");
  for (double eps : {1e-3, 1e-6}) {
    ExperimentOptions o = preset_options("paper");
    o.network.truncation_tolerance = eps;
    o.network.lattice_spacing = 0.8;
    const auto s = make_network_structure(map, o);
    // Initial (bump) network: every y > 0, widest neurons everywhere.
    const PrbfNetwork bump = make_initial_network(s, map, o);
    const Worst e_bump = worst_relative_error(bump, map.world->bounds(), 2000, 1);
    EXPECT_LE(e_bump.f64, eps) << "eps " << eps;
    EXPECT_LE(e_bump.f32, eps + kFloatSlack) << "eps " << eps;
    // The truncation must matter at the loose tolerance: not all neurons are summed.
    EXPECT_LT(s->cutoff(), 30.0);
    // Mixed signs (a "learned" shape): random y in [-5, 10].
    Rng rng(4);
    std::vector<double> y(s->layout().size());
    for (double& v : y) v = rng.uniform(-5, 10);
    const PrbfNetwork mixed(s, y);
    const Worst e_mixed = worst_relative_error(mixed, map.world->bounds(), 2000, 2);
    EXPECT_LE(e_mixed.f64, eps) << "eps " << eps;
    EXPECT_LE(e_mixed.f32, eps + kFloatSlack) << "eps " << eps;
    // Optimistic values.
    ExperimentOptions d = preset_options("default");
    d.network = o.network;
    d.network.init = InitRule::Optimistic;
    const PrbfNetwork opt = make_initial_network(s, map, d);
    const Worst e_opt = worst_relative_error(opt, map.world->bounds(), 2000, 3);
    EXPECT_LE(e_opt.f64, eps) << "eps " << eps;
    EXPECT_LE(e_opt.f32, eps + kFloatSlack) << "eps " << eps;
  }
}

TEST(Truncation, TruncatedMatchesDenseOnALearnedNetwork) {
  const MapSpec map = parse_text_map("bounds 0 0 20 20\ntarget 17 10\nrect 11 5 13 15\n", "t.map");
  for (const char* preset : {"paper", "default"}) {
    ExperimentOptions o = preset_options(preset);
    o.network.truncation_tolerance = 1e-4;
    Learner learner(map, make_network_structure(map, o), o);
    for (int e = 0; e < 5; ++e) learner.run_epoch();
    const PrbfNetwork& net = learner.network();
    const PrbfNetwork initial = make_initial_network(net.shared_structure(), map, o);
    double changed = 0;
    for (std::size_t i = 0; i < net.size(); ++i) changed = std::max(changed, std::abs(net.y(i) - initial.y(i)));
    EXPECT_GT(changed, 1e-3) << preset << ": learning changed nothing";
    const Worst e = worst_relative_error(net, map.world->bounds(), 2000, 5);
    EXPECT_LE(e.f64, 1e-4) << preset;
    EXPECT_LE(e.f32, 1e-4 + kFloatSlack) << preset;
  }
}

TEST(PrbfNetwork, InitialValues) {
  const NeuronLayout l = NeuronLayout::lattice_with_target({{0, 0}, {4, 4}}, 1.0, {2, 2});
  const auto bump = bump_initial_values(l, {2, 2}, 10.0, 2.0);
  EXPECT_DOUBLE_EQ(bump[l.target_index()], 10.0);
  EXPECT_DOUBLE_EQ(bump[0], 10.0 * std::exp(-8.0 / 8.0));  // (0,0): |d|^2 = 8
  const auto opt = optimistic_initial_values(l, {2, 2}, 25.0, 0.9, 1.0);
  EXPECT_DOUBLE_EQ(opt[l.target_index()], 25.0);
  EXPECT_NEAR(opt[2], 25.0 * std::pow(0.9, 2.0), 1e-12);  // (2,0): distance 2
}

}  // namespace
}  // namespace rbfnav
