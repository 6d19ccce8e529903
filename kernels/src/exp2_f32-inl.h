// 2^t for vectors of t <= 0, in float: the exponential every SIMD kernel of
// rbfnav uses (a Highway -inl header: included once per target, inside
// each kernel file's foreach_target pass).
//
// 2^t = 2^n 2^f, n the nearest integer to t and |f| <= 1/2; 2^f by a
// degree-6 polynomial fitted (Remez, relative error, constant term 1) on
// [-1/2, 1/2]: 3.9e-9 relative, so rounding dominates (about 1 ulp); 2^n
// goes into the exponent bits. t below the floor gives 0 (the bit arithmetic
// needs a floor above float's smallest exponent, and flushing there keeps
// denormals, slow on x86, out of the arithmetic).

// Include guard toggled per target (Highway's convention for -inl headers).
#if defined(RBFNAV_KERNELS_EXP2_F32_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef RBFNAV_KERNELS_EXP2_F32_INL_H_
#undef RBFNAV_KERNELS_EXP2_F32_INL_H_
#else
#define RBFNAV_KERNELS_EXP2_F32_INL_H_
#endif

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace rbfnav::kernels {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

/// log2(e), to turn exponents of e into exponents of 2.
constexpr float kLog2e = 1.44269504089f;

template <class D>
HWY_INLINE hn::Vec<D> Exp2Poly(D d, hn::Vec<D> f) {
  auto p = hn::Set(d, 1.5469731973e-04f);
  p = hn::MulAdd(p, f, hn::Set(d, 1.3410000966e-03f));
  p = hn::MulAdd(p, f, hn::Set(d, 9.6180307825e-03f));
  p = hn::MulAdd(p, f, hn::Set(d, 5.5502973142e-02f));
  p = hn::MulAdd(p, f, hn::Set(d, 2.4022651084e-01f));
  p = hn::MulAdd(p, f, hn::Set(d, 6.9314722540e-01f));
  return hn::MulAdd(p, f, hn::Set(d, 1.0f));
}

/// 2^t where t > floor (floor >= -126), else 0.
template <class D>
HWY_INLINE hn::Vec<D> Exp2AboveFloor(D d, hn::Vec<D> t_raw, float floor) {
  const hn::RebindToSigned<D> di;
  const auto lo = hn::Set(d, floor);
  const auto t = hn::Max(t_raw, lo);
  const auto n = hn::Round(t);
  const auto p = Exp2Poly(d, hn::Sub(t, n));
  const auto bits = hn::Add(hn::BitCast(di, p), hn::ShiftLeft<23>(hn::ConvertTo(di, n)));
  return hn::IfThenElseZero(hn::Gt(t_raw, lo), hn::BitCast(d, bits));
}

}  // namespace HWY_NAMESPACE
}  // namespace rbfnav::kernels
HWY_AFTER_NAMESPACE();

#endif  // RBFNAV_KERNELS_EXP2_F32_INL_H_
