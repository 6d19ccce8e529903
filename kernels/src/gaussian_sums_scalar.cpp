#include "rbfnav/kernels/gaussian_sums.hpp"

#include <cmath>

namespace rbfnav::kernels {

GaussianSums gaussian_sums_scalar(double qx, double qy, std::size_t n,
                                  const double* cx, const double* cy,
                                  const double* w, const double* y) noexcept {
  GaussianSums s;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = qx - cx[i];
    const double dy = qy - cy[i];
    const double g = std::exp(-w[i] * (dx * dx + dy * dy));
    s.num += y[i] * g;
    s.den += g;
  }
  return s;
}

double gaussian_terms_scalar(double qx, double qy, std::size_t n, const double* cx,
                             const double* cy, const double* w, double* g) noexcept {
  double den = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = qx - cx[i];
    const double dy = qy - cy[i];
    g[i] = std::exp(-w[i] * (dx * dx + dy * dy));
    den += g[i];
  }
  return den;
}

void gaussian_sums_batch_scalar(std::size_t k, const double* qx,
                                const double* qy, std::size_t n,
                                const double* cx, const double* cy,
                                const double* w, const double* y, double* num,
                                double* den) noexcept {
  for (std::size_t j = 0; j < k; ++j) {
    const GaussianSums s = gaussian_sums_scalar(qx[j], qy[j], n, cx, cy, w, y);
    num[j] = s.num;
    den[j] = s.den;
  }
}

}  // namespace rbfnav::kernels
