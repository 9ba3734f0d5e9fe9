// orient's own elementary functions: sin, cos, atan2 and hypot in double precision, the
// same operations in every build, so that the native binary and the web page (and a static
// musl binary, and a glibc on another CPU) write the same bits. The system's libm would not:
// glibc and musl round differently in the last bit, and glibc picks an FMA variant of sin,
// cos and atan2 at run time on CPUs that have FMA.
//
// The code is musl's (src/math: __sin.c, __cos.c, sin.c, cos.c, sincos.c, __rem_pio2.c,
// __rem_pio2_large.c, atan.c, atan2.c, hypot.c; MIT licence), which is FreeBSD msun's,
// which is Sun's fdlibm ("Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
// Developed at SunSoft, a Sun Microsystems, Inc. business. Permission to use, copy, modify,
// and distribute this software is freely granted, provided that this notice is
// preserved."). sin, cos and their reductions are musl's statements in C++ spelling,
// without the floating-point exception flags, which orient never reads. atan2 and hypot
// keep musl's special values, reductions and polynomial, and carry the rounding errors
// of the quotient, the reduction and the sum of squares in double-double, so that they
// round as nearly correctly as glibc's.
// Errors, against long double (tests/core/test_libm.cpp): sin and cos within 0.87 ulp
// (the kernels' polynomials to 2^-58), correctly rounded 97% of the time; atan2 within
// 0.66 ulp (99.6%); hypot within 0.5 ulp (99.97%). Everything must be compiled without
// contracting a * b + c into fused multiply-adds (-ffp-contract=off, set for the whole
// project), or the splittings and the kernels' evaluation order change.
#pragma once

#include <cstdint>
#include <cstring>

namespace orient::libm {

/// The bits of a double and back: std::bit_cast, which emscripten's libc++ (3.1.6) does
/// not have (a memcpy of 8 bytes, which compilers turn into a register move).
inline std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}
inline double from_bits(std::uint64_t u) {
  double x;
  std::memcpy(&x, &u, sizeof x);
  return x;
}

/// musl's __sin(x, y, iy) and __cos(x, y), fdlibm's kernels (k_sin.c, k_cos.c): sin and
/// cos of x + y on ~[-pi/4, pi/4], y the tail of a reduced argument (has_tail false: y is
/// 0, and the shorter forms, which no compiler may derive: x * 0 is not 0 for every x).
inline double sin_kernel(double x, double y, bool has_tail) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double z = x * x, w = z * z;
  const double r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  const double v = z * x;
  if (!has_tail) return x + v * (S1 + z * r);
  return x - ((z * (0.5 * y - v * r) - y) - v * S1);
}

inline double cos_kernel(double x, double y, bool has_tail) {
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = x * x, w = z * z;
  const double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z, one_hz = 1.0 - hz;
  if (!has_tail) return one_hz + (((1.0 - one_hz) - hz) + z * r);  // (z r - x 0 is z r)
  return one_hz + (((1.0 - one_hz) - hz) + (z * r - x * y));
}

/// sin(x) for |x| <= pi/4 (and a few ulps beyond: the degree reduction's remainder), x
/// in radians: the kernel, with sin's shortcut for |x| < 2^-26 (musl's sin there).
inline double sin_small(double x) {
  if (__builtin_fabs(x) < 0x1p-26) return x;  // one test: the sign of x is a coin toss to a branch
  return sin_kernel(x, 0, false);
}

/// cos(x) for |x| <= pi/4 (and a few ulps beyond): the kernel.
inline double cos_small(double x) { return cos_kernel(x, 0, false); }

struct SinCosPair {
  double sin, cos;
};

/// sin and cos of x radians, any finite x (NaN for infinities and NaN): musl's sincos.
SinCosPair sincos(double x);
double sin(double x);
double cos(double x);

/// atan2(y, x) in [-pi, pi], with C's special values (musl's atan2, in double-double).
double atan2(double y, double x);

/// sqrt(x^2 + y^2) without overflow or underflow (musl's hypot, its root corrected).
double hypot(double x, double y);

/// sqrt(x^2 + y^2 + z^2) as hypot(hypot(x, y), z): within about 1 ulp (two roundings).
inline double hypot(double x, double y, double z) { return hypot(hypot(x, y), z); }

/// 10^-n for n >= 0: correctly rounded (the compiler's reading of the literals) for n up
/// to 40, a product of two of them beyond (check's rounding bounds of an answer's
/// decimals).
double ten_to_minus(int n);

/// asin(x) = atan2(x, sqrt((1 - x)(1 + x))) for x in [-1, 1] (NaN outside), within about
/// 2 ulps; used only where explain shows an angle, never on a conversion's path.
double asin(double x);

/// acos(x) = atan2(sqrt((1 - x)(1 + x)), x) for x in [-1, 1] (NaN outside), as asin.
double acos(double x);

}  // namespace orient::libm
