// The float Gaussian sums in SIMD, compiled once per Highway target and
// dispatched at run time (gaussian_sums.hpp states the accuracy).
//
// This file includes itself through hwy/foreach_target.h, once per target;
// the part under HWY_ONCE (the dispatch tables and the public functions) is
// compiled once.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "gaussian_sums_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "exp2_f32-inl.h"

#include <algorithm>
#include <cstring>

#include "rbfnav/kernels/gaussian_sums.hpp"

HWY_BEFORE_NAMESPACE();
namespace rbfnav::kernels {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;

// Exponents (of e) below kMinExponent give g < 4.5e-38: flushed to 0
// (exp2_f32-inl.h). The rounding of t = e log2(e) adds |e| 2^-24 relative,
// within the header's bound.
constexpr float kMinExponent = -86.0f;

// g for one vector of neighbours.
HWY_INLINE V Terms(D d, V qx, V qy, V cx, V cy, V w) {
  const V dx = hn::Sub(qx, cx);
  const V dy = hn::Sub(qy, cy);
  // t = -w d^2 log2(e).
  const V t_raw = hn::Mul(hn::Mul(w, hn::MulAdd(dx, dx, hn::Mul(dy, dy))), hn::Set(d, -kLog2e));
  return Exp2AboveFloor(d, t_raw, kMinExponent * kLog2e);
}

// The last n % Lanes neighbours, copied into zero-padded buffers (no loads
// past the end of the caller's arrays); padding lanes are masked out.
struct Tail {
  HWY_ALIGN float cx[HWY_MAX_BYTES / sizeof(float)];
  HWY_ALIGN float cy[HWY_MAX_BYTES / sizeof(float)];
  HWY_ALIGN float w[HWY_MAX_BYTES / sizeof(float)];
  HWY_ALIGN float y[HWY_MAX_BYTES / sizeof(float)];
  Tail(std::size_t count, const float* pcx, const float* pcy, const float* pw, const float* py) {
    std::memset(this, 0, sizeof(*this));
    std::copy_n(pcx, count, cx);
    std::copy_n(pcy, count, cy);
    std::copy_n(pw, count, w);
    if (py) std::copy_n(py, count, y);
  }
};

// One accumulator chain per query, full vectors in order then the tail: the
// batched form below keeps exactly this order, so a query's sums are the same
// bits whichever form computes them (and however callers split a batch).
// Throughput is bound by Exp, not by the add chain.
void SumsF32(float qx, float qy, std::size_t n, const float* HWY_RESTRICT cx,
             const float* HWY_RESTRICT cy, const float* HWY_RESTRICT w,
             const float* HWY_RESTRICT y, double* HWY_RESTRICT out) {
  const D d;
  const std::size_t L = hn::Lanes(d);
  const V vqx = hn::Set(d, qx), vqy = hn::Set(d, qy);
  V num = hn::Zero(d), den = hn::Zero(d);
  std::size_t i = 0;
  for (; i + L <= n; i += L) {
    const V g = Terms(d, vqx, vqy, hn::LoadU(d, cx + i), hn::LoadU(d, cy + i), hn::LoadU(d, w + i));
    num = hn::MulAdd(hn::LoadU(d, y + i), g, num);
    den = hn::Add(den, g);
  }
  if (i < n) {
    const Tail t(n - i, cx + i, cy + i, w + i, y + i);
    const V g = hn::IfThenElseZero(hn::FirstN(d, n - i),
                                   Terms(d, vqx, vqy, hn::Load(d, t.cx), hn::Load(d, t.cy), hn::Load(d, t.w)));
    num = hn::MulAdd(hn::Load(d, t.y), g, num);
    den = hn::Add(den, g);
  }
  out[0] = hn::GetLane(hn::SumOfLanes(d, num));
  out[1] = hn::GetLane(hn::SumOfLanes(d, den));
}

void BatchF32(std::size_t k, const float* HWY_RESTRICT qx, const float* HWY_RESTRICT qy,
              std::size_t n, const float* HWY_RESTRICT cx, const float* HWY_RESTRICT cy,
              const float* HWY_RESTRICT w, const float* HWY_RESTRICT y, double* HWY_RESTRICT num,
              double* HWY_RESTRICT den) {
  const D d;
  const std::size_t L = hn::Lanes(d);
  const std::size_t full = n - n % L;
  const Tail t(n - full, cx + full, cy + full, w + full, y + full);
  const auto tail_mask = hn::FirstN(d, n - full);
  std::size_t j = 0;
  // Two queries per pass: each neighbour vector is loaded once for both.
  for (; j + 2 <= k; j += 2) {
    const V ax = hn::Set(d, qx[j]), ay = hn::Set(d, qy[j]);
    const V bx = hn::Set(d, qx[j + 1]), by = hn::Set(d, qy[j + 1]);
    V an = hn::Zero(d), ad = hn::Zero(d), bn = hn::Zero(d), bd = hn::Zero(d);
    for (std::size_t i = 0; i < full; i += L) {
      const V vcx = hn::LoadU(d, cx + i), vcy = hn::LoadU(d, cy + i), vw = hn::LoadU(d, w + i);
      const V vy = hn::LoadU(d, y + i);
      const V ga = Terms(d, ax, ay, vcx, vcy, vw);
      const V gb = Terms(d, bx, by, vcx, vcy, vw);
      an = hn::MulAdd(vy, ga, an);
      ad = hn::Add(ad, ga);
      bn = hn::MulAdd(vy, gb, bn);
      bd = hn::Add(bd, gb);
    }
    if (full < n) {
      const V vcx = hn::Load(d, t.cx), vcy = hn::Load(d, t.cy), vw = hn::Load(d, t.w);
      const V vy = hn::Load(d, t.y);
      const V ga = hn::IfThenElseZero(tail_mask, Terms(d, ax, ay, vcx, vcy, vw));
      const V gb = hn::IfThenElseZero(tail_mask, Terms(d, bx, by, vcx, vcy, vw));
      an = hn::MulAdd(vy, ga, an);
      ad = hn::Add(ad, ga);
      bn = hn::MulAdd(vy, gb, bn);
      bd = hn::Add(bd, gb);
    }
    num[j] = hn::GetLane(hn::SumOfLanes(d, an));
    den[j] = hn::GetLane(hn::SumOfLanes(d, ad));
    num[j + 1] = hn::GetLane(hn::SumOfLanes(d, bn));
    den[j + 1] = hn::GetLane(hn::SumOfLanes(d, bd));
  }
  for (; j < k; ++j) {
    double out[2];
    SumsF32(qx[j], qy[j], n, cx, cy, w, y, out);
    num[j] = out[0];
    den[j] = out[1];
  }
}

double TermsF32(float qx, float qy, std::size_t n, const float* HWY_RESTRICT cx,
                const float* HWY_RESTRICT cy, const float* HWY_RESTRICT w, float* HWY_RESTRICT g) {
  const D d;
  const std::size_t L = hn::Lanes(d);
  const V vqx = hn::Set(d, qx), vqy = hn::Set(d, qy);
  V den = hn::Zero(d);
  std::size_t i = 0;
  for (; i + L <= n; i += L) {
    const V t = Terms(d, vqx, vqy, hn::LoadU(d, cx + i), hn::LoadU(d, cy + i), hn::LoadU(d, w + i));
    hn::StoreU(t, d, g + i);
    den = hn::Add(den, t);
  }
  if (i < n) {
    const Tail tail(n - i, cx + i, cy + i, w + i, nullptr);
    const V t = hn::IfThenElseZero(
        hn::FirstN(d, n - i), Terms(d, vqx, vqy, hn::Load(d, tail.cx), hn::Load(d, tail.cy), hn::Load(d, tail.w)));
    HWY_ALIGN float buf[HWY_MAX_BYTES / sizeof(float)];
    hn::Store(t, d, buf);
    std::copy_n(buf, n - i, g + i);
    den = hn::Add(den, t);
  }
  return hn::GetLane(hn::SumOfLanes(d, den));
}

std::int64_t Target() { return HWY_TARGET; }

}  // namespace HWY_NAMESPACE
}  // namespace rbfnav::kernels
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace rbfnav::kernels {

HWY_EXPORT(SumsF32);
HWY_EXPORT(BatchF32);
HWY_EXPORT(TermsF32);
HWY_EXPORT(Target);

GaussianSums gaussian_sums_f32(float qx, float qy, std::size_t n, const float* cx,
                               const float* cy, const float* w, const float* y) noexcept {
  double out[2];
  HWY_DYNAMIC_DISPATCH(SumsF32)(qx, qy, n, cx, cy, w, y, out);
  return {out[0], out[1]};
}

void gaussian_sums_batch_f32(std::size_t k, const float* qx, const float* qy, std::size_t n,
                             const float* cx, const float* cy, const float* w, const float* y,
                             double* num, double* den) noexcept {
  HWY_DYNAMIC_DISPATCH(BatchF32)(k, qx, qy, n, cx, cy, w, y, num, den);
}

double gaussian_terms_f32(float qx, float qy, std::size_t n, const float* cx, const float* cy,
                          const float* w, float* g) noexcept {
  return HWY_DYNAMIC_DISPATCH(TermsF32)(qx, qy, n, cx, cy, w, g);
}

std::string simd_target_name(std::int64_t target) { return hwy::TargetName(target); }

std::string simd_target_name() { return simd_target_name(HWY_DYNAMIC_DISPATCH(Target)()); }

std::vector<std::int64_t> simd_targets() { return hwy::SupportedAndGeneratedTargets(); }

void force_simd_target(std::int64_t target) { hwy::SetSupportedTargetsForTest(target); }

}  // namespace rbfnav::kernels
#endif  // HWY_ONCE
