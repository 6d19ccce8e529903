// The lattice Gaussian sums in SIMD, one query per lane, compiled once per
// Highway target and dispatched at run time (lattice_gaussian_sums.hpp
// states the layout and the accuracy).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lattice_gaussian_sums_simd.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "exp2_f32-inl.h"

#include <algorithm>
#include <limits>

#include "rbfnav/kernels/lattice_gaussian_sums.hpp"

HWY_BEFORE_NAMESPACE();
namespace rbfnav::kernels {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;

// A factor exp(-w d^2) below exp(-43) is dropped: two factors above it
// multiply to a normal float (>= 4.5e-38).
constexpr float kMinFactorExponent = -43.0f;

HWY_INLINE V Factor(D d, V delta, V minus_w_log2e) {
  return Exp2AboveFloor(d, hn::Mul(hn::Mul(delta, delta), minus_w_log2e), kMinFactorExponent * kLog2e);
}

// sum_i y[i] ex[i], sum_i ex[i] over a row whose values all take one width
// (ex: that width's column factors from the row's first column, L apart):
// four accumulator pairs, so the adds overlap instead of waiting on each
// other.
HWY_INLINE void RowSums(D d, const float* HWY_RESTRICT yr, std::uint32_t nr, const float* HWY_RESTRICT ex,
                        std::size_t L, V& s, V& dsum) {
  V s0 = hn::Zero(d), s1 = hn::Zero(d), s2 = hn::Zero(d), s3 = hn::Zero(d);
  V d0 = hn::Zero(d), d1 = hn::Zero(d), d2 = hn::Zero(d), d3 = hn::Zero(d);
  std::uint32_t i = 0;
  for (; i + 4 <= nr; i += 4) {
    const V e0 = hn::LoadU(d, ex + i * L), e1 = hn::LoadU(d, ex + (i + 1) * L);
    const V e2 = hn::LoadU(d, ex + (i + 2) * L), e3 = hn::LoadU(d, ex + (i + 3) * L);
    s0 = hn::MulAdd(hn::Set(d, yr[i]), e0, s0);
    s1 = hn::MulAdd(hn::Set(d, yr[i + 1]), e1, s1);
    s2 = hn::MulAdd(hn::Set(d, yr[i + 2]), e2, s2);
    s3 = hn::MulAdd(hn::Set(d, yr[i + 3]), e3, s3);
    d0 = hn::Add(d0, e0);
    d1 = hn::Add(d1, e1);
    d2 = hn::Add(d2, e2);
    d3 = hn::Add(d3, e3);
  }
  for (; i < nr; ++i) {
    const V e = hn::LoadU(d, ex + i * L);
    s0 = hn::MulAdd(hn::Set(d, yr[i]), e, s0);
    d0 = hn::Add(d0, e);
  }
  s = hn::Add(hn::Add(s0, s1), hn::Add(s2, s3));
  dsum = hn::Add(hn::Add(d0, d1), hn::Add(d2, d3));
}

// A row of both widths: each neuron adds to the positive sums with its
// value and weight 1 if its value is > 0, else to the negative ones (the
// other side gets 0 times its factor): no branch on the sign, and two
// accumulators per sum so that the additions overlap.
HWY_INLINE void MixedRowSums(D d, const float* HWY_RESTRICT yr, std::uint32_t nr, const float* HWY_RESTRICT exp_,
                             const float* HWY_RESTRICT exn, std::size_t L, V& sp, V& dp, V& sn, V& dn) {
  V sp0 = hn::Zero(d), sp1 = hn::Zero(d), dp0 = hn::Zero(d), dp1 = hn::Zero(d);
  V sn0 = hn::Zero(d), sn1 = hn::Zero(d), dn0 = hn::Zero(d), dn1 = hn::Zero(d);
  auto add = [&](std::uint32_t i, V& s_p, V& d_p, V& s_n, V& d_n) {
    const float v = yr[i];
    const bool pos = v > 0.0f;
    const V ep = hn::LoadU(d, exp_ + i * L), en = hn::LoadU(d, exn + i * L);
    s_p = hn::MulAdd(hn::Set(d, pos ? v : 0.0f), ep, s_p);
    d_p = hn::MulAdd(hn::Set(d, pos ? 1.0f : 0.0f), ep, d_p);
    s_n = hn::MulAdd(hn::Set(d, pos ? 0.0f : v), en, s_n);
    d_n = hn::MulAdd(hn::Set(d, pos ? 0.0f : 1.0f), en, d_n);
  };
  std::uint32_t i = 0;
  for (; i + 2 <= nr; i += 2) {
    add(i, sp0, dp0, sn0, dn0);
    add(i + 1, sp1, dp1, sn1, dn1);
  }
  if (i < nr) add(i, sp0, dp0, sn0, dn0);
  sp = hn::Add(sp0, sp1);
  dp = hn::Add(dp0, dp1);
  sn = hn::Add(sn0, sn1);
  dn = hn::Add(dn0, dn1);
}

// A row of both widths from its neurons split by width and by the parity
// of their place i in the row (even[], odd[]: the i of one width, in
// order): MixedRowSums' sums of that width bit for bit (each term reaches
// the accumulator of its parity in the same order; the terms MixedRowSums
// adds for the other width are +0, which leave a sum unchanged), at two
// vector operations per neuron instead of four.
HWY_INLINE void SplitRowSums(D d, const float* HWY_RESTRICT yr, const std::uint16_t* HWY_RESTRICT even,
                             std::size_t n_even, const std::uint16_t* HWY_RESTRICT odd, std::size_t n_odd,
                             const float* HWY_RESTRICT ex, std::size_t L, V& s, V& dsum) {
  V s0 = hn::Zero(d), s1 = hn::Zero(d), d0 = hn::Zero(d), d1 = hn::Zero(d);
  const std::size_t both = std::min(n_even, n_odd);
  std::size_t t = 0;
  for (; t < both; ++t) {
    const V e0 = hn::LoadU(d, ex + even[t] * L), e1 = hn::LoadU(d, ex + odd[t] * L);
    s0 = hn::MulAdd(hn::Set(d, yr[even[t]]), e0, s0);
    s1 = hn::MulAdd(hn::Set(d, yr[odd[t]]), e1, s1);
    d0 = hn::Add(d0, e0);
    d1 = hn::Add(d1, e1);
  }
  for (std::size_t u = t; u < n_even; ++u) {
    const V e = hn::LoadU(d, ex + even[u] * L);
    s0 = hn::MulAdd(hn::Set(d, yr[even[u]]), e, s0);
    d0 = hn::Add(d0, e);
  }
  for (std::size_t u = t; u < n_odd; ++u) {
    const V e = hn::LoadU(d, ex + odd[u] * L);
    s1 = hn::MulAdd(hn::Set(d, yr[odd[u]]), e, s1);
    d1 = hn::Add(d1, e);
  }
  s = hn::Add(s0, s1);
  dsum = hn::Add(d0, d1);
}

// The mixed rows' neurons split as SplitRowSums takes them, built once per
// call for every block of queries: per row, where its lists start in
// `place` and their lengths (positive even, positive odd, negative even,
// negative odd). Rows past kRows, rows longer than 2^16 and rows past
// kPlaces entries in all keep MixedRowSums (split[r].begin = kNotSplit).
struct MixedRowSplit {
  static constexpr std::size_t kRows = 256, kPlaces = 2048;
  static constexpr std::uint16_t kNotSplit = 0xffff;
  struct Row {
    std::uint16_t begin;
    std::uint16_t count[4];
  };
  Row row[kRows];
  std::uint16_t place[kPlaces + 1];  // (+1: the last list building may write one past its end)
};

// How many of yr[0 .. nr) are > 0, reading nothing past the row: the last
// nr mod L by a masked load on AVX2 and AVX3 (which do not touch masked-off
// memory), one by one below them (Highway 1.0's MaskedLoad is a whole
// aligned load there).
HWY_INLINE std::size_t CountPositive(D d, const float* HWY_RESTRICT yr, std::uint32_t nr) {
  const std::size_t L = hn::Lanes(d);
  const V zero = hn::Zero(d);
  std::size_t count = 0, i = 0;
  for (; i + L <= nr; i += L) count += hn::CountTrue(d, hn::Gt(hn::LoadU(d, yr + i), zero));
#if HWY_TARGET <= HWY_AVX2
  if (i < nr) count += hn::CountTrue(d, hn::Gt(hn::MaskedLoad(hn::FirstN(d, nr - i), d, yr + i), zero));
#else
  for (; i < nr; ++i) count += yr[i] > 0.0f;
#endif
  return count;
}

// The columns the rows cover, [c0, c1), and their neurons n (c1 < c0: none).
struct Extent {
  std::int32_t c0 = std::numeric_limits<std::int32_t>::max(), c1 = std::numeric_limits<std::int32_t>::min();
  std::size_t n = 0;
  std::size_t columns() const { return n > 0 ? static_cast<std::size_t>(c1 - c0) : 0; }
};
HWY_INLINE Extent RowsExtent(std::size_t rows, const std::int32_t* HWY_RESTRICT col,
                             const std::uint32_t* HWY_RESTRICT len) {
  Extent e;
  for (std::size_t r = 0; r < rows; ++r) {
    e.n += len[r];
    if (len[r] == 0) continue;
    e.c0 = std::min(e.c0, col[r]);
    e.c1 = std::max(e.c1, col[r] + static_cast<std::int32_t>(len[r]));
  }
  return e;
}

void LatticeBatchF32(std::size_t k, const float* HWY_RESTRICT qx, const float* HWY_RESTRICT qy, float h,
                     std::size_t rows, const std::int32_t* HWY_RESTRICT row,
                     const std::int32_t* HWY_RESTRICT col, const std::uint32_t* HWY_RESTRICT len,
                     const float* HWY_RESTRICT y, float w_pos, float w_neg, double* HWY_RESTRICT num,
                     double* HWY_RESTRICT den, float* HWY_RESTRICT scratch) {
  const D d;
  const std::size_t L = hn::Lanes(d);
  // The columns the rows cover.
  const Extent x = RowsExtent(rows, col, len);
  const std::int32_t c0 = x.c0;
  // Each row's widths, once for every block of queries: 1 all positive,
  // -1 none positive, 0 mixed (kept for up to kClassRows rows; beyond,
  // rows are classified again per block).
  constexpr std::size_t kClassRows = 256;
  std::int8_t row_class[kClassRows];
  auto classify = [&](const float* yr, std::uint32_t nr) -> std::int8_t {
    const std::size_t positive = CountPositive(d, yr, nr);
    return positive == nr ? 1 : positive == 0 ? -1 : 0;
  };
  // The columns each width's factors are needed over: those of the rows
  // holding it ([lo, hi) relative to c0; empty: lo >= hi).
  std::int32_t pos_lo = std::numeric_limits<std::int32_t>::max(), pos_hi = 0;
  std::int32_t neg_lo = pos_lo, neg_hi = 0;
  for (std::size_t r = 0, o = 0; r < rows; o += len[r], ++r) {
    if (len[r] == 0) {
      if (r < kClassRows) row_class[r] = 1;  // (nothing to add either way)
      continue;
    }
    const std::int8_t c = classify(y + o, len[r]);
    if (r < kClassRows) row_class[r] = c;
    const std::int32_t from = col[r] - c0, to = from + static_cast<std::int32_t>(len[r]);
    if (c >= 0) {
      pos_lo = std::min(pos_lo, from);
      pos_hi = std::max(pos_hi, to);
    }
    if (c <= 0) {
      neg_lo = std::min(neg_lo, from);
      neg_hi = std::max(neg_hi, to);
    }
  }
  static_assert(MixedRowSplit::kRows == kClassRows);
  MixedRowSplit split;  // (rows not mixed: never read)
  std::size_t used = 0;
  for (std::size_t r = 0, o = 0; r < std::min(rows, kClassRows); o += len[r], ++r) {
    const std::uint32_t nr = len[r];
    if (row_class[r] != 0) continue;
    MixedRowSplit::Row& sr = split.row[r];
    sr.begin = MixedRowSplit::kNotSplit;
    if (nr > 0xffff || used + nr > MixedRowSplit::kPlaces) continue;
    sr.begin = static_cast<std::uint16_t>(used);
    for (int list = 0; list < 4; ++list) {  // positive even, positive odd, negative even, negative odd
      const bool positive = list < 2;
      const std::size_t start = used;
      for (std::uint32_t i = static_cast<std::uint32_t>(list & 1); i < nr; i += 2) {  // (no branch: signs mix)
        split.place[used] = static_cast<std::uint16_t>(i);
        used += (y[o + i] > 0.0f) == positive;
      }
      sr.count[list] = static_cast<std::uint16_t>(used - start);
    }
  }
  const std::size_t columns = x.columns();
  float* HWY_RESTRICT ex_pos = scratch;                // columns x L
  float* HWY_RESTRICT ex_neg = scratch + columns * L;  // columns x L
  const V mp = hn::Set(d, -w_pos * kLog2e), mn = hn::Set(d, -w_neg * kLog2e);
  HWY_ALIGN float bx[HWY_MAX_BYTES / sizeof(float)];
  HWY_ALIGN float by[HWY_MAX_BYTES / sizeof(float)];
  HWY_ALIGN float bn[HWY_MAX_BYTES / sizeof(float)];
  HWY_ALIGN float bd[HWY_MAX_BYTES / sizeof(float)];
  for (std::size_t j = 0; j < k; j += L) {
    // A block of queries, the last one padded with copies of its first.
    const std::size_t m = std::min(L, k - j);
    for (std::size_t l = 0; l < L; ++l) {
      bx[l] = qx[j + (l < m ? l : 0)];
      by[l] = qy[j + (l < m ? l : 0)];
    }
    const V vx = hn::Load(d, bx), vy = hn::Load(d, by);
    auto column_factors = [&](std::int32_t lo, std::int32_t hi, V minus_w_log2e, float* HWY_RESTRICT ex) {
      for (std::int32_t c = lo; c < hi; ++c) {
        const V dx = hn::Sub(vx, hn::Set(d, static_cast<float>(c0 + c) * h));
        hn::StoreU(Factor(d, dx, minus_w_log2e), d, ex + static_cast<std::size_t>(c) * L);
      }
    };
    column_factors(pos_lo, pos_hi, mp, ex_pos);
    column_factors(neg_lo, neg_hi, mn, ex_neg);
    V vnum = hn::Zero(d), vden = hn::Zero(d);
    std::size_t o = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t base = static_cast<std::size_t>(col[r] - c0);
      const float* HWY_RESTRICT yr = y + o;
      const std::uint32_t nr = len[r];
      o += nr;
      if (nr == 0) continue;
      const V dy = hn::Sub(vy, hn::Set(d, static_cast<float>(row[r]) * h));
      V sp = hn::Zero(d), dp = hn::Zero(d), sn = hn::Zero(d), dn = hn::Zero(d);
      const std::int8_t widths = r < kClassRows ? row_class[r] : classify(yr, nr);
      if (widths > 0) {
        RowSums(d, yr, nr, ex_pos + base * L, L, sp, dp);
      } else if (widths < 0) {
        RowSums(d, yr, nr, ex_neg + base * L, L, sn, dn);
      } else if (r < kClassRows && split.row[r].begin != MixedRowSplit::kNotSplit) {  // (widths == 0: mixed)
        const MixedRowSplit::Row& sr = split.row[r];
        const std::uint16_t* pe = split.place + sr.begin;
        const std::uint16_t* po = pe + sr.count[0];
        const std::uint16_t* ne = po + sr.count[1];
        const std::uint16_t* no = ne + sr.count[2];
        SplitRowSums(d, yr, pe, sr.count[0], po, sr.count[1], ex_pos + base * L, L, sp, dp);
        SplitRowSums(d, yr, ne, sr.count[2], no, sr.count[3], ex_neg + base * L, L, sn, dn);
      } else {
        MixedRowSums(d, yr, nr, ex_pos + base * L, ex_neg + base * L, L, sp, dp, sn, dn);
      }
      // Only the widths this row holds (the other's sums are 0: adding
      // f * 0 = +0 would leave the totals as they are).
      if (widths >= 0) {
        const V f = Factor(d, dy, mp);
        vnum = hn::MulAdd(f, sp, vnum);
        vden = hn::MulAdd(f, dp, vden);
      }
      if (widths <= 0) {
        const V f = Factor(d, dy, mn);
        vnum = hn::MulAdd(f, sn, vnum);
        vden = hn::MulAdd(f, dn, vden);
      }
    }
    hn::Store(vnum, d, bn);
    hn::Store(vden, d, bd);
    for (std::size_t l = 0; l < m; ++l) {
      num[j + l] = bn[l];
      den[j + l] = bd[l];
    }
  }
}

// One query: the column factors (L columns per vector), the row factors
// (L rows per vector), then each row's terms, L cells per vector.
double LatticeTermsF32(float qx, float qy, float h, std::size_t rows, const std::int32_t* HWY_RESTRICT row,
                       const std::int32_t* HWY_RESTRICT col, const std::uint32_t* HWY_RESTRICT len,
                       const float* HWY_RESTRICT y, float w_pos, float w_neg, float* HWY_RESTRICT g,
                       double* HWY_RESTRICT num, float* HWY_RESTRICT scratch) {
  const D d;
  const hn::RebindToSigned<D> di;
  const std::size_t L = hn::Lanes(d);
  const Extent x = RowsExtent(rows, col, len);
  const std::int32_t c0 = x.c0, c1 = x.c1;
  const std::size_t n = x.n;
  if (c1 < c0) {
    if (num) *num = 0.0;
    return 0.0;
  }
  const std::size_t columns = x.columns();
  const std::size_t cpad = columns + L, rpad = rows + L;
  float* HWY_RESTRICT ex_pos = scratch;
  float* HWY_RESTRICT ex_neg = ex_pos + cpad;
  float* HWY_RESTRICT ey_pos = ex_neg + cpad;
  float* HWY_RESTRICT ey_neg = ey_pos + rpad;
  float* HWY_RESTRICT row_y = ey_neg + rpad;  // the rows' coordinates
  const V mp = hn::Set(d, -w_pos * kLog2e), mn = hn::Set(d, -w_neg * kLog2e);
  const V vh = hn::Set(d, h);
  for (std::size_t c = 0; c < columns; c += L) {
    const V x = hn::Mul(hn::ConvertTo(d, hn::Add(hn::Iota(di, 0), hn::Set(di, c0 + static_cast<std::int32_t>(c)))), vh);
    const V dx = hn::Sub(hn::Set(d, qx), x);
    hn::StoreU(Factor(d, dx, mp), d, ex_pos + c);
    hn::StoreU(Factor(d, dx, mn), d, ex_neg + c);
  }
  for (std::size_t r = 0; r < rows; ++r) row_y[r] = static_cast<float>(row[r]) * h;
  for (std::size_t r = rows; r < rows + L; ++r) row_y[r] = 0.0f;
  for (std::size_t r = 0; r < rows; r += L) {
    const V dy = hn::Sub(hn::Set(d, qy), hn::LoadU(d, row_y + r));
    hn::StoreU(Factor(d, dy, mp), d, ey_pos + r);
    hn::StoreU(Factor(d, dy, mn), d, ey_neg + r);
  }
  HWY_ALIGN float tail_y[HWY_MAX_BYTES / sizeof(float)];
  HWY_ALIGN float tail_g[HWY_MAX_BYTES / sizeof(float)];
  const V zero = hn::Zero(d);
  V vnum = zero, vden = zero;
  std::size_t o = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t base = static_cast<std::size_t>(col[r] - c0);
    const std::uint32_t nr = len[r];
    const V eyp = hn::Set(d, ey_pos[r]), eyn = hn::Set(d, ey_neg[r]);
    std::uint32_t i = 0;
    for (; i + L <= nr; i += L) {
      const V vy = hn::LoadU(d, y + o + i);
      const auto positive = hn::Gt(vy, zero);
      const V gv = hn::Mul(hn::IfThenElse(positive, hn::LoadU(d, ex_pos + base + i), hn::LoadU(d, ex_neg + base + i)),
                           hn::IfThenElse(positive, eyp, eyn));
      if (g) hn::StoreU(gv, d, g + o + i);
      vnum = hn::MulAdd(vy, gv, vnum);
      vden = hn::Add(vden, gv);
    }
    if (i < nr) {  // the row's last cells
      const std::size_t m = nr - i;
      const auto valid = hn::FirstN(d, m);
      // ex_* hold columns + L entries: loading L from base + i stays inside.
      if (o + i + L <= n) {
        // Inside the arrays: the lanes past the row are the next row's
        // cells, masked out here; the g stored there is rewritten when that
        // row comes.
        const V vy = hn::IfThenElseZero(valid, hn::LoadU(d, y + o + i));
        const auto positive = hn::Gt(vy, zero);
        const V gv = hn::IfThenElseZero(
            valid,
            hn::Mul(hn::IfThenElse(positive, hn::LoadU(d, ex_pos + base + i), hn::LoadU(d, ex_neg + base + i)),
                    hn::IfThenElse(positive, eyp, eyn)));
        if (g) hn::StoreU(gv, d, g + o + i);
        vnum = hn::MulAdd(vy, gv, vnum);
        vden = hn::Add(vden, gv);
      } else {  // the last row's end: through zero-padded buffers
        for (std::size_t l = 0; l < L; ++l) tail_y[l] = l < m ? y[o + i + l] : 0.0f;
        const V vy = hn::Load(d, tail_y);
        const auto positive = hn::Gt(vy, zero);
        const V gv = hn::IfThenElseZero(
            valid,
            hn::Mul(hn::IfThenElse(positive, hn::LoadU(d, ex_pos + base + i), hn::LoadU(d, ex_neg + base + i)),
                    hn::IfThenElse(positive, eyp, eyn)));
        if (g) {
          hn::Store(gv, d, tail_g);
          std::copy_n(tail_g, m, g + o + i);
        }
        vnum = hn::MulAdd(vy, gv, vnum);
        vden = hn::Add(vden, gv);
      }
    }
    o += nr;
  }
  if (num) *num = hn::GetLane(hn::SumOfLanes(d, vnum));
  return hn::GetLane(hn::SumOfLanes(d, vden));
}

}  // namespace HWY_NAMESPACE
}  // namespace rbfnav::kernels
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace rbfnav::kernels {

HWY_EXPORT(LatticeBatchF32);
HWY_EXPORT(LatticeTermsF32);

std::size_t lattice_gaussian_terms_scratch_floats(std::size_t columns, std::size_t rows) noexcept {
  constexpr std::size_t kMaxLanes = 64;  // as below
  return 2 * (columns + kMaxLanes) + 3 * (rows + kMaxLanes);
}

double lattice_gaussian_terms_f32(float qx, float qy, float h, std::size_t rows, const std::int32_t* row,
                                  const std::int32_t* col, const std::uint32_t* len, const float* y,
                                  float w_pos, float w_neg, float* g, double* num, float* scratch) noexcept {
  return HWY_DYNAMIC_DISPATCH(LatticeTermsF32)(qx, qy, h, rows, row, col, len, y, w_pos, w_neg, g, num, scratch);
}

std::size_t lattice_gaussian_scratch_floats(std::size_t columns) noexcept {
  // HWY_MAX_BYTES here is the baseline target's; any target's float vector
  // holds at most 64 lanes (2048 bits), so this covers whichever runs.
  constexpr std::size_t kMaxLanes = 64;
  return 2 * columns * kMaxLanes;
}

void lattice_gaussian_sums_batch_f32(std::size_t k, const float* qx, const float* qy, float h,
                                     std::size_t rows, const std::int32_t* row,
                                     const std::int32_t* col, const std::uint32_t* len,
                                     const float* y, float w_pos, float w_neg, double* num,
                                     double* den, float* scratch) noexcept {
  HWY_DYNAMIC_DISPATCH(LatticeBatchF32)(k, qx, qy, h, rows, row, col, len, y, w_pos, w_neg, num, den, scratch);
}

}  // namespace rbfnav::kernels
#endif  // HWY_ONCE
