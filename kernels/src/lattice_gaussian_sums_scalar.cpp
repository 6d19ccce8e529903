// The scalar reference of the lattice Gaussian sums (lattice_gaussian_sums.hpp).
#include <cmath>

#include "rbfnav/kernels/lattice_gaussian_sums.hpp"

namespace rbfnav::kernels {

void lattice_gaussian_sums_batch_f32_scalar(std::size_t k, const float* qx, const float* qy,
                                            float h, std::size_t rows, const std::int32_t* row,
                                            const std::int32_t* col, const std::uint32_t* len,
                                            const float* y, float w_pos, float w_neg,
                                            double* num, double* den) noexcept {
  for (std::size_t j = 0; j < k; ++j) {
    double n = 0.0, d = 0.0;
    std::size_t o = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      const double dy = static_cast<double>(qy[j]) - static_cast<double>(row[r]) * h;
      for (std::uint32_t i = 0; i < len[r]; ++i, ++o) {
        const double dx = static_cast<double>(qx[j]) - static_cast<double>(col[r] + static_cast<std::int32_t>(i)) * h;
        const double w = y[o] > 0.0f ? w_pos : w_neg;
        const double g = std::exp(-w * (dx * dx + dy * dy));
        n += static_cast<double>(y[o]) * g;
        d += g;
      }
    }
    num[j] = n;
    den[j] = d;
  }
}

double lattice_gaussian_terms_f32_scalar(float qx, float qy, float h, std::size_t rows, const std::int32_t* row,
                                         const std::int32_t* col, const std::uint32_t* len, const float* y,
                                         float w_pos, float w_neg, float* g, double* num) noexcept {
  double n = 0.0, d = 0.0;
  std::size_t o = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    const double dy = static_cast<double>(qy) - static_cast<double>(row[r]) * h;
    for (std::uint32_t i = 0; i < len[r]; ++i, ++o) {
      const double dx = static_cast<double>(qx) - static_cast<double>(col[r] + static_cast<std::int32_t>(i)) * h;
      const double w = y[o] > 0.0f ? w_pos : w_neg;
      const double t = std::exp(-w * (dx * dx + dy * dy));
      if (g) g[o] = static_cast<float>(t);
      n += static_cast<double>(y[o]) * t;
      d += t;
    }
  }
  if (num) *num = n;
  return d;
}

}  // namespace rbfnav::kernels
