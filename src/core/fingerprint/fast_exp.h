// exp(x) for x in [-700, 0] (the measurement model uses [-40, 0]), for scalars and for GCC/Clang vectors of two or four doubles, so
// the measurement model's hot loop runs two lanes (SSE2) or four (AVX2) at a time:
// x = k ln2 + r with |r| <= ln2/2, a degree-11 Taylor polynomial for e^r (relative error below
// 1e-14, far under the kernel's own uncertainty), and 2^k built in the exponent bits with the
// round-by-adding-1.5*2^52 trick, which needs no double-to-integer conversion instruction.
// glibc's scalar exp() was 37 % of a localization against 10^4 fingerprints.
#pragma once

#include <bit>
#include <cstdint>

// The four-lane overload is always inlined, so the warning that its by-value AVX-sized argument
// would have a different calling convention without AVX does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace lodestone {

// Two lanes (one SSE2 register, the x86-64 baseline) and four lanes (one AVX2 register: used only in
// functions compiled for AVX2, since GCC lowers four-lane vectors on SSE2 badly).
using Double2 = double __attribute__((vector_size(16)));
using Int2 = std::int64_t __attribute__((vector_size(16)));
using Double4 = double __attribute__((vector_size(32)));
using Int4 = std::int64_t __attribute__((vector_size(32)));

template <typename D, typename I>
[[gnu::always_inline]] inline D exp_nonpositive_impl(D x) {
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2Hi = 0.693145751953125;  // ln 2 split so that k * kLn2Hi is exact
  constexpr double kLn2Lo = 1.42860682030941723212e-6;
  constexpr double kShifter = 6755399441055744.0;  // 1.5 * 2^52
  const D kd = x * kLog2e + kShifter;
  const D kf = kd - kShifter;  // round(x / ln2)
  const I k = std::bit_cast<I>(kd) - std::bit_cast<std::int64_t>(kShifter);
  const D r = (x - kf * kLn2Hi) - kf * kLn2Lo;
  D p = r * (1.0 / 39916800.0) + 1.0 / 3628800.0;  // Horner form of sum r^n / n!, n = 11 .. 0
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  return p * std::bit_cast<D>((k + 1023) << 52);
}

inline double exp_nonpositive(double x) { return exp_nonpositive_impl<double, std::int64_t>(x); }
[[gnu::always_inline]] inline Double2 exp_nonpositive(Double2 x) { return exp_nonpositive_impl<Double2, Int2>(x); }
[[gnu::always_inline]] inline Double4 exp_nonpositive(Double4 x) { return exp_nonpositive_impl<Double4, Int4>(x); }

}  // namespace lodestone

#pragma GCC diagnostic pop
