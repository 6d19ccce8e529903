// The scalar references of the Gaussian sums (gaussian_sums.hpp).
#include <cmath>

#include "rbfnav/kernels/gaussian_sums.hpp"

namespace rbfnav::kernels {

namespace {
template <class T>
inline double term(double qx, double qy, T cx, T cy, T w) {
  const double dx = qx - static_cast<double>(cx);
  const double dy = qy - static_cast<double>(cy);
  return std::exp(-static_cast<double>(w) * (dx * dx + dy * dy));
}

// One query's sums in double, whatever the input precision.
template <class T>
GaussianSums sums(double qx, double qy, std::size_t n, const T* cx, const T* cy, const T* w,
                  const T* y) {
  GaussianSums s;
  for (std::size_t i = 0; i < n; ++i) {
    const double g = term(qx, qy, cx[i], cy[i], w[i]);
    s.num += static_cast<double>(y[i]) * g;
    s.den += g;
  }
  return s;
}

// The terms, stored as G; their sum in double.
template <class T, class G>
double terms(double qx, double qy, std::size_t n, const T* cx, const T* cy, const T* w, G* g) {
  double den = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = term(qx, qy, cx[i], cy[i], w[i]);
    g[i] = static_cast<G>(t);
    den += t;
  }
  return den;
}

// k queries, one single-query reference call each.
template <class T, class Single>
void batch(Single single, std::size_t k, const T* qx, const T* qy, std::size_t n, const T* cx,
           const T* cy, const T* w, const T* y, double* num, double* den) {
  for (std::size_t j = 0; j < k; ++j) {
    const GaussianSums s = single(qx[j], qy[j], n, cx, cy, w, y);
    num[j] = s.num;
    den[j] = s.den;
  }
}
}  // namespace

GaussianSums gaussian_sums_scalar(double qx, double qy, std::size_t n,
                                  const double* cx, const double* cy,
                                  const double* w, const double* y) noexcept {
  return sums(qx, qy, n, cx, cy, w, y);
}

void gaussian_sums_batch_scalar(std::size_t k, const double* qx,
                                const double* qy, std::size_t n,
                                const double* cx, const double* cy,
                                const double* w, const double* y, double* num,
                                double* den) noexcept {
  batch(gaussian_sums_scalar, k, qx, qy, n, cx, cy, w, y, num, den);
}

double gaussian_terms_scalar(double qx, double qy, std::size_t n, const double* cx,
                             const double* cy, const double* w, double* g) noexcept {
  return terms(qx, qy, n, cx, cy, w, g);
}

GaussianSums gaussian_sums_f32_scalar(float qx, float qy, std::size_t n, const float* cx,
                                      const float* cy, const float* w, const float* y) noexcept {
  return sums(qx, qy, n, cx, cy, w, y);
}

void gaussian_sums_batch_f32_scalar(std::size_t k, const float* qx, const float* qy,
                                    std::size_t n, const float* cx, const float* cy,
                                    const float* w, const float* y, double* num,
                                    double* den) noexcept {
  batch(gaussian_sums_f32_scalar, k, qx, qy, n, cx, cy, w, y, num, den);
}

double gaussian_terms_f32_scalar(float qx, float qy, std::size_t n, const float* cx,
                                 const float* cy, const float* w, float* g) noexcept {
  return terms(qx, qy, n, cx, cy, w, g);
}

}  // namespace rbfnav::kernels
