#include "rbfnav/prbf_network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rbfnav/kernels/gaussian_sums.hpp"
#include "rbfnav/truncation.hpp"

namespace rbfnav {

NetworkStructure::NetworkStructure(NeuronLayout layout, double sigma_negative,
                                   double sigma_positive, double tolerance)
    : layout_(std::move(layout)),
      index_(make_kdtree_index(layout_)),
      w_negative_(1.0 / (2.0 * sigma_negative * sigma_negative)),
      w_positive_(1.0 / (2.0 * sigma_positive * sigma_positive)),
      tolerance_(tolerance),
      cutoff_(cutoff_for_tolerance(tolerance, layout_.lattice().spacing,
                                   std::min(sigma_negative, sigma_positive),
                                   std::max(sigma_negative, sigma_positive))) {}

PrbfNetwork::PrbfNetwork(std::shared_ptr<const NetworkStructure> structure, std::vector<double> y)
    : structure_(std::move(structure)), y_(std::move(y)), w_(y_.size()) {
  if (y_.size() != structure_->layout().size())
    throw std::invalid_argument("PrbfNetwork: " + std::to_string(y_.size()) + " values for " +
                                std::to_string(structure_->layout().size()) + " neurons");
  for (std::size_t i = 0; i < y_.size(); ++i) set_y(i, y_[i]);
}

void PrbfNetwork::set_y(std::size_t i, double value) {
  y_[i] = value;
  w_[i] = value > 0.0 ? structure_->w_positive() : structure_->w_negative();
}

double PrbfNetwork::max_abs_y() const {
  double m = 0.0;
  for (double v : y_) m = std::max(m, std::abs(v));
  return m;
}

void PrbfNetwork::gather(Vec2 x, EvalWorkspace& ws) const {
  const double r = structure_->cutoff();
  structure_->index().radius_query(x, r * r, ws.hits);
  const std::size_t n = ws.hits.size();
  ws.index.resize(n);
  ws.cx.resize(n);
  ws.cy.resize(n);
  ws.w.resize(n);
  ws.y.resize(n);
  const NeuronLayout& layout = structure_->layout();
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = ws.hits[k].index;
    ws.index[k] = i;
    ws.cx[k] = layout.cx()[i];
    ws.cy[k] = layout.cy()[i];
    ws.w[k] = w_[i];
    ws.y[k] = y_[i];
  }
}

double PrbfNetwork::value(Vec2 x, EvalWorkspace& ws) const {
  gather(x, ws);
  const auto s = kernels::gaussian_sums(x.x, x.y, ws.index.size(), ws.cx.data(), ws.cy.data(),
                                        ws.w.data(), ws.y.data());
  if (!(s.den > 0.0)) return y_[nearest(x)];
  return s.num / s.den;
}

void PrbfNetwork::values(std::span<const Vec2> xs, std::span<double> out, EvalWorkspace& ws) const {
  for (std::size_t i = 0; i < xs.size(); ++i) out[i] = value(xs[i], ws);
}

double PrbfNetwork::value_dense(Vec2 x) const {
  const NeuronLayout& layout = structure_->layout();
  const auto s =
      kernels::gaussian_sums(x.x, x.y, size(), layout.cx(), layout.cy(), w_.data(), y_.data());
  if (!(s.den > 0.0)) return y_[nearest(x)];
  return s.num / s.den;
}

double PrbfNetwork::support(Vec2 x, EvalWorkspace& ws) const {
  gather(x, ws);
  const std::size_t n = ws.index.size();
  ws.phi.resize(n);
  const double den = kernels::gaussian_terms_scalar(x.x, x.y, n, ws.cx.data(), ws.cy.data(),
                                                    ws.w.data(), ws.phi.data());
  double num = 0.0;
  for (std::size_t k = 0; k < n; ++k) num += ws.y[k] * ws.phi[k];
  if (!(den > 0.0)) {  // no support: the nearest neuron alone
    ws.index.assign(1, nearest(x));
    ws.phi.assign(1, 1.0);
    return y_[ws.index[0]];
  }
  for (double& p : ws.phi) p /= den;
  return num / den;
}

std::vector<double> bump_initial_values(const NeuronLayout& layout, Vec2 target, double peak,
                                        double sigma_target) {
  std::vector<double> y(layout.size());
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = peak * std::exp(-norm_sq(layout.centre(i) - target) / (2.0 * sigma_target * sigma_target));
  return y;
}

std::vector<double> optimistic_initial_values(const NeuronLayout& layout, Vec2 target,
                                              double v_target, double gamma, double step) {
  std::vector<double> y(layout.size());
  for (std::size_t i = 0; i < y.size(); ++i)
    y[i] = v_target * std::pow(gamma, distance(layout.centre(i), target) / step);
  return y;
}

}  // namespace rbfnav
