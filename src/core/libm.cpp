// musl's sin, cos, sincos, __rem_pio2, __rem_pio2_large, atan, atan2 and hypot in C++ (see
// libm.hpp for where they come from, their licences and why orient carries them). The
// statements are musl's, in its order; only the word access (memcpy), the names
// and the dropped floating-point exception side effects differ. Each function keeps the
// origin line of its musl file.
#include "core/libm.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

namespace orient::libm {

namespace {

std::uint32_t high_word(double x) { return static_cast<std::uint32_t>(bits(x) >> 32); }
std::uint32_t low_word(double x) { return static_cast<std::uint32_t>(bits(x)); }

double sin_tail(double x, double y) { return sin_kernel(x, y, true); }
double cos_tail(double x, double y) { return cos_kernel(x, y, true); }

// origin: FreeBSD /usr/src/lib/msun/src/k_rem_pio2.c (musl __rem_pio2_large), for double
// precision only (prec 1, jk 4, the first 66 entries of 2/pi).
// Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
// Developed at SunSoft, a Sun Microsystems, Inc. business. Permission to use, copy,
// modify, and distribute this software is freely granted, provided that this notice is
// preserved.
// Returns the last three bits of N with y = x - N pi/2, |y| < pi/2, x given as nx pieces
// of 24 bits, the first scaled by 2^e0.
int rem_pio2_large(const double* x, double* y, int e0, int nx) {
  static constexpr std::int32_t ipio2[] = {
      0xA2F983, 0x6E4E44, 0x1529FC, 0x2757D1, 0xF534DD, 0xC0DB62, 0x95993C, 0x439041, 0xFE5163,
      0xABDEBB, 0xC561B7, 0x246E3A, 0x424DD2, 0xE00649, 0x2EEA09, 0xD1921C, 0xFE1DEB, 0x1CB129,
      0xA73EE8, 0x8235F5, 0x2EBB44, 0x84E99C, 0x7026B4, 0x5F7E41, 0x3991D6, 0x398353, 0x39F49C,
      0x845F8B, 0xBDF928, 0x3B1FF8, 0x97FFDE, 0x05980F, 0xEF2F11, 0x8B5A0A, 0x6D1F6D, 0x367ECF,
      0x27CB09, 0xB74F46, 0x3F669E, 0x5FEA2D, 0x7527BA, 0xC7EBE5, 0xF17B3D, 0x0739F7, 0x8A5292,
      0xEA6BFB, 0x5FB11F, 0x8D5D08, 0x560330, 0x46FC7B, 0x6BABF0, 0xCFBC20, 0x9AF436, 0x1DA9E3,
      0x91615E, 0xE61B08, 0x659985, 0x5F14A0, 0x68408D, 0xFFD880, 0x4D7327, 0x310606, 0x1556CA,
      0x73A8C9, 0x60E27B, 0xC08C6B,
  };
  static constexpr double PIo2[] = {
      1.57079625129699707031e+00, 7.54978941586159635335e-08, 5.39030252995776476554e-15,
      3.28200341580791294123e-22, 1.27065575308067607349e-29, 1.22933308981111328932e-36,
      2.73370053816464559624e-44, 2.16741683877804819444e-51,
  };
  std::int32_t jz, jx, jv, jp, jk, carry, n, iq[20] = {}, i, j, k, m, q0, ih;
  double z, fw, f[20] = {}, fq[20] = {}, q[20] = {};

  jk = 4;
  jp = jk;
  // determine jx, jv, q0; note that 3 > q0
  jx = nx - 1;
  jv = (e0 - 3) / 24;
  if (jv < 0) jv = 0;
  q0 = e0 - 24 * (jv + 1);
  // set up f[0] to f[jx+jk] where f[jx+jk] = ipio2[jv+jk]
  j = jv - jx;
  m = jx + jk;
  for (i = 0; i <= m; i++, j++) f[i] = j < 0 ? 0.0 : static_cast<double>(ipio2[j]);
  // compute q[0], q[1], ... q[jk]
  for (i = 0; i <= jk; i++) {
    for (j = 0, fw = 0.0; j <= jx; j++) fw += x[j] * f[jx + i - j];
    q[i] = fw;
  }
  jz = jk;
  for (;;) {  // recompute:
    // distill q[] into iq[] reversingly
    for (i = 0, j = jz, z = q[jz]; j > 0; i++, j--) {
      fw = static_cast<double>(static_cast<std::int32_t>(0x1p-24 * z));
      iq[i] = static_cast<std::int32_t>(z - 0x1p24 * fw);
      z = q[j - 1] + fw;
    }
    // compute n
    z = std::scalbn(z, q0);            // actual value of z
    z -= 8.0 * std::floor(z * 0.125);  // trim off integer >= 8
    n = static_cast<std::int32_t>(z);
    z -= static_cast<double>(n);
    ih = 0;
    if (q0 > 0) {  // need iq[jz-1] to determine n
      i = iq[jz - 1] >> (24 - q0);
      n += i;
      iq[jz - 1] -= i << (24 - q0);
      ih = iq[jz - 1] >> (23 - q0);
    } else if (q0 == 0) {
      ih = iq[jz - 1] >> 23;
    } else if (z >= 0.5) {
      ih = 2;
    }
    if (ih > 0) {  // q > 0.5
      n += 1;
      carry = 0;
      for (i = 0; i < jz; i++) {  // compute 1-q
        j = iq[i];
        if (carry == 0) {
          if (j != 0) {
            carry = 1;
            iq[i] = 0x1000000 - j;
          }
        } else {
          iq[i] = 0xffffff - j;
        }
      }
      if (q0 > 0) {  // rare case: chance is 1 in 12
        switch (q0) {
          case 1: iq[jz - 1] &= 0x7fffff; break;
          case 2: iq[jz - 1] &= 0x3fffff; break;
          default: break;
        }
      }
      if (ih == 2) {
        z = 1.0 - z;
        if (carry != 0) z -= std::scalbn(1.0, q0);
      }
    }
    // check if recomputation is needed
    if (z == 0.0) {
      j = 0;
      for (i = jz - 1; i >= jk; i--) j |= iq[i];
      if (j == 0) {  // need recomputation
        for (k = 1; iq[jk - k] == 0; k++) {
        }  // k = no. of terms needed
        for (i = jz + 1; i <= jz + k; i++) {  // add q[jz+1] to q[jz+k]
          f[jx + i] = static_cast<double>(ipio2[jv + i]);
          for (j = 0, fw = 0.0; j <= jx; j++) fw += x[j] * f[jx + i - j];
          q[i] = fw;
        }
        jz += k;
        continue;
      }
    }
    break;
  }
  // chop off zero terms
  if (z == 0.0) {
    jz -= 1;
    q0 -= 24;
    while (iq[jz] == 0) {
      jz--;
      q0 -= 24;
    }
  } else {  // break z into 24-bit if necessary
    z = std::scalbn(z, -q0);
    if (z >= 0x1p24) {
      fw = static_cast<double>(static_cast<std::int32_t>(0x1p-24 * z));
      iq[jz] = static_cast<std::int32_t>(z - 0x1p24 * fw);
      jz += 1;
      q0 += 24;
      iq[jz] = static_cast<std::int32_t>(fw);
    } else {
      iq[jz] = static_cast<std::int32_t>(z);
    }
  }
  // convert integer "bit" chunk to floating-point value
  fw = std::scalbn(1.0, q0);
  for (i = jz; i >= 0; i--) {
    q[i] = fw * static_cast<double>(iq[i]);
    fw *= 0x1p-24;
  }
  // compute PIo2[0,...,jp]*q[jz,...,0]
  for (i = jz; i >= 0; i--) {
    for (fw = 0.0, k = 0; k <= jp && k <= jz - i; k++) fw += PIo2[k] * q[i + k];
    fq[jz - i] = fw;
  }
  // compress fq[] into y[] (prec 1)
  fw = 0.0;
  for (i = jz; i >= 0; i--) fw += fq[i];
  y[0] = ih == 0 ? fw : -fw;
  fw = fq[0] - fw;
  for (i = 1; i <= jz; i++) fw += fq[i];
  y[1] = ih == 0 ? fw : -fw;
  return n & 7;
}

// origin: FreeBSD /usr/src/lib/msun/src/e_rem_pio2.c (musl __rem_pio2), optimized by
// Bruce D. Evans. The remainder of x rem pi/2 in y[0] + y[1]. Precondition: |x| ~> pi/4.
int rem_pio2(double x, double* y) {
  constexpr double toint = 1.5 / 0x1p-52, pio4 = 0x1.921fb54442d18p-1,
                   invpio2 = 6.36619772367581382433e-01, pio2_1 = 1.57079632673412561417e+00,
                   pio2_1t = 6.07710050650619224932e-11, pio2_2 = 6.07710050630396597660e-11,
                   pio2_2t = 2.02226624879595063154e-21, pio2_3 = 2.02226624871116645580e-21,
                   pio2_3t = 8.47842766036889956997e-32;
  std::uint64_t u = bits(x);
  const bool sign = (u >> 63) != 0;
  const std::uint32_t ix = static_cast<std::uint32_t>(u >> 32) & 0x7fffffff;
  // The close multiples of pi/2 below 9 pi/4: one step of Cody and Waite, good to 85 bits,
  // unless x is near a multiple where cancellation needs the medium case.
  const auto near = [&](int k) {
    const double kk = k;
    const double z = sign ? x + kk * pio2_1 : x - kk * pio2_1;
    y[0] = sign ? z + kk * pio2_1t : z - kk * pio2_1t;
    y[1] = sign ? (z - y[0]) + kk * pio2_1t : (z - y[0]) - kk * pio2_1t;
    return sign ? -k : k;
  };
  bool medium = false;
  if (ix <= 0x400f6a7a) {  // |x| ~<= 5pi/4
    if ((ix & 0xfffff) == 0x921fb) {
      medium = true;  // |x| ~= pi/2 or 2pi/2
    } else {
      return near(ix <= 0x4002d97c ? 1 : 2);  // |x| ~<= 3pi/4, else 5pi/4
    }
  } else if (ix <= 0x401c463b) {  // |x| ~<= 9pi/4
    if (ix <= 0x4015fdbc) {       // |x| ~<= 7pi/4
      if (ix == 0x4012d97c) {
        medium = true;  // |x| ~= 3pi/2
      } else {
        return near(3);
      }
    } else if (ix == 0x401921fb) {
      medium = true;  // |x| ~= 4pi/2
    } else {
      return near(4);
    }
  }
  if (medium || ix < 0x413921fb) {  // |x| ~< 2^20 (pi/2), medium size
    double fn = x * invpio2 + toint - toint;  // rint(x / (pi/2))
    int n = static_cast<std::int32_t>(fn);
    double r = x - fn * pio2_1;
    double w = fn * pio2_1t;  // 1st round, good to 85 bits
    if (r - w < -pio4) {      // matters with directed rounding
      n--;
      fn--;
      r = x - fn * pio2_1;
      w = fn * pio2_1t;
    } else if (r - w > pio4) {
      n++;
      fn++;
      r = x - fn * pio2_1;
      w = fn * pio2_1t;
    }
    y[0] = r - w;
    const int ex = static_cast<int>(ix >> 20);
    int ey = static_cast<int>(bits(y[0]) >> 52 & 0x7ff);
    if (ex - ey > 16) {  // 2nd round, good to 118 bits
      double t = r;
      w = fn * pio2_2;
      r = t - w;
      w = fn * pio2_2t - ((t - r) - w);
      y[0] = r - w;
      ey = static_cast<int>(bits(y[0]) >> 52 & 0x7ff);
      if (ex - ey > 49) {  // 3rd round, good to 151 bits, covers all cases
        t = r;
        w = fn * pio2_3;
        r = t - w;
        w = fn * pio2_3t - ((t - r) - w);
        y[0] = r - w;
      }
    }
    y[1] = (r - y[0]) - w;
    return n;
  }
  if (ix >= 0x7ff00000) {  // x is inf or NaN
    y[0] = y[1] = x - x;
    return 0;
  }
  // set z = scalbn(|x|, -ilogb(x) + 23)
  u &= static_cast<std::uint64_t>(-1) >> 12;
  u |= static_cast<std::uint64_t>(0x3ff + 23) << 52;
  double z = from_bits(u);
  double tx[3], ty[2];
  int i;
  for (i = 0; i < 2; i++) {
    tx[i] = static_cast<double>(static_cast<std::int32_t>(z));
    z = (z - tx[i]) * 0x1p24;
  }
  tx[i] = z;
  while (tx[i] == 0.0) i--;  // skip zero terms, first term is non-zero
  const int n = rem_pio2_large(tx, ty, static_cast<int>(ix >> 20) - (0x3ff + 23), i + 1);
  if (sign) {
    y[0] = -ty[0];
    y[1] = -ty[1];
    return -n;
  }
  y[0] = ty[0];
  y[1] = ty[1];
  return n;
}

// Error-free transformations (Knuth, Dekker): a + b and a * b as a rounded value and its
// exact error, in plain double operations (no fused multiply-add, which the baseline
// x86-64 and WebAssembly do not have; its result would be the same).
struct DD {
  double hi, lo;
};
DD two_sum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
DD split(double a) {  // a = hi + lo, each of 26 bits. Precondition: |a| < 2^995.
  const double c = a * (0x1p27 + 1);
  const double hi = c - (c - a);
  return {hi, a - hi};
}
DD two_prod(double a, double b) {  // Precondition: |a|, |b| < 2^995, |a b| > 2^-969.
  const double p = a * b;
  const DD x = split(a), y = split(b);
  return {p, ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo};
}

// atan(t + tail) for t >= 0 as a double-double: fdlibm's s_atan.c (musl atan; Copyright (C)
// 1993 by Sun Microsystems, Inc. All rights reserved. Developed at SunPro, a Sun
// Microsystems, Inc. business. Permission to use, copy, modify, and distribute this
// software is freely granted, provided that this notice is preserved), its reductions and
// polynomial, with the reduced argument's rounding error carried as a tail and the table
// value added exactly. fdlibm's atan is within 1 ulp; this one, rounded, within about
// 0.51 (tests/core/test_libm.cpp). Precondition: t < 2^66 (atan2 takes the rest).
DD atan_dd(double t, double tail) {
  static constexpr double atanhi[] = {
      4.63647609000806093515e-01,  // atan(0.5)hi
      7.85398163397448278999e-01,  // atan(1.0)hi
      9.82793723247329054082e-01,  // atan(1.5)hi
      1.57079632679489655800e+00,  // atan(inf)hi
  };
  static constexpr double atanlo[] = {
      2.26987774529616870924e-17,  // atan(0.5)lo
      3.06161699786838301793e-17,  // atan(1.0)lo
      1.39033110312309984516e-17,  // atan(1.5)lo
      6.12323399573676603587e-17,  // atan(inf)lo
  };
  static constexpr double aT[] = {
      3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
      -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
      6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
      -3.65315727442169155270e-02, 1.62858201153657823623e-02,
  };
  if (t < 0x1p-27) return {t, tail};  // atan(t) = t - t^3/3, t^3/3 below t's last bit
  // The reduction x = n / d, with n + n_tail and d + d_tail the exact numerator and
  // denominator; x's tail is (n - x d exactly + n_tail - x d_tail) / d.
  int id;
  double n, n_tail, d, d_tail;
  if (t < 0.4375) {
    id = -1;
    n = t, n_tail = tail, d = 1, d_tail = 0;
  } else if (t < 0.6875) {  // atan(1/2) + atan((2t - 1) / (2 + t)); 2t - 1 is exact
    id = 0;
    n = 2 * t - 1, n_tail = 2 * tail;
    const DD s = two_sum(2, t);
    d = s.hi, d_tail = s.lo + tail;
  } else if (t < 1.1875) {  // atan(1) + atan((t - 1) / (t + 1)); t - 1 is exact
    id = 1;
    n = t - 1, n_tail = tail;
    const DD s = two_sum(t, 1);
    d = s.hi, d_tail = s.lo + tail;
  } else if (t < 2.4375) {  // atan(3/2) + atan((t - 1.5) / (1 + 1.5t)); t - 1.5 is exact
    id = 2;
    n = t - 1.5, n_tail = tail;
    const DD m = two_prod(1.5, t), s = two_sum(1, m.hi);
    d = s.hi, d_tail = s.lo + m.lo + 1.5 * tail;
  } else {  // atan(inf) + atan(-1 / t)
    id = 3;
    n = -1, n_tail = 0, d = t, d_tail = tail;
  }
  double x = n, x_tail = n_tail;
  if (id >= 0) {
    x = n / d;
    const DD p = two_prod(x, d);
    x_tail = (((n - p.hi) - p.lo) + n_tail - x * d_tail) / d;
  }
  const double z = x * x, w = z * z;
  // break sum from i=0 to 10 aT[i]z**(i+1) into odd and even poly
  const double s1 = z * (aT[0] + w * (aT[2] + w * (aT[4] + w * (aT[6] + w * (aT[8] + w * aT[10])))));
  const double s2 = w * (aT[1] + w * (aT[3] + w * (aT[5] + w * (aT[7] + w * aT[9]))));
  // atan(x + x_tail) = x - x (s1 + s2) + x_tail / (1 + x^2), to the tail's first order
  const double small = x_tail / (1 + z) - x * (s1 + s2);
  if (id < 0) return two_sum(x, small);
  const DD h = two_sum(atanhi[id], x);
  return two_sum(h.hi, h.lo + atanlo[id] + small);
}

}  // namespace

// origin: FreeBSD /usr/src/lib/msun/src/s_sin.c (musl sincos).
SinCosPair sincos(double x) {
  const std::uint32_t ix = high_word(x) & 0x7fffffff;
  if (ix <= 0x3fe921fb) {  // |x| ~< pi/4
    if (ix < 0x3e46a09e) return {x, 1.0};  // |x| < 2^-27 sqrt(2)
    return {sin_small(x), cos_small(x)};
  }
  if (ix >= 0x7ff00000) return {x - x, x - x};  // sincos(Inf or NaN) is NaN
  double y[2];
  const unsigned n = static_cast<unsigned>(rem_pio2(x, y));
  const double s = sin_tail(y[0], y[1]), c = cos_tail(y[0], y[1]);
  switch (n & 3) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

// origin: FreeBSD /usr/src/lib/msun/src/s_sin.c (musl sin).
double sin(double x) {
  const std::uint32_t ix = high_word(x) & 0x7fffffff;
  if (ix <= 0x3fe921fb) return sin_small(x);  // |x| ~< pi/4 (the shortcut below 2^-26 in it)
  if (ix >= 0x7ff00000) return x - x;
  double y[2];
  const unsigned n = static_cast<unsigned>(rem_pio2(x, y));
  switch (n & 3) {
    case 0: return sin_tail(y[0], y[1]);
    case 1: return cos_tail(y[0], y[1]);
    case 2: return -sin_tail(y[0], y[1]);
    default: return -cos_tail(y[0], y[1]);
  }
}

// origin: FreeBSD /usr/src/lib/msun/src/s_cos.c (musl cos).
double cos(double x) {
  const std::uint32_t ix = high_word(x) & 0x7fffffff;
  if (ix <= 0x3fe921fb) {
    if (ix < 0x3e46a09e) return 1.0;  // |x| < 2^-27 sqrt(2)
    return cos_small(x);
  }
  if (ix >= 0x7ff00000) return x - x;
  double y[2];
  const unsigned n = static_cast<unsigned>(rem_pio2(x, y));
  switch (n & 3) {
    case 0: return cos_tail(y[0], y[1]);
    case 1: return -sin_tail(y[0], y[1]);
    case 2: return -cos_tail(y[0], y[1]);
    default: return sin_tail(y[0], y[1]);
  }
}

// origin: FreeBSD /usr/src/lib/msun/src/e_atan2.c (musl atan2): its special values, and
// atan(|y/x|) with the quotient's rounding error as a tail (atan_dd), the quadrant added
// in double-double.
double atan2(double y, double x) {
  constexpr double pi = 3.1415926535897931160E+00, pi_lo = 1.2246467991473531772E-16;
  if (std::isnan(x) || std::isnan(y)) return x + y;
  std::uint32_t ix = high_word(x), iy = high_word(y);
  const std::uint32_t lx = low_word(x), ly = low_word(y);
  const std::uint32_t m = ((iy >> 31) & 1) | ((ix >> 30) & 2);  // 2*sign(x)+sign(y)
  ix &= 0x7fffffff;
  iy &= 0x7fffffff;
  if ((iy | ly) == 0) {  // y = 0
    switch (m) {
      case 0:
      case 1: return y;  // atan(+-0,+anything)=+-0
      case 2: return pi;  // atan(+0,-anything) = pi
      default: return -pi;  // atan(-0,-anything) =-pi
    }
  }
  if ((ix | lx) == 0) return (m & 1) ? -pi / 2 : pi / 2;  // x = 0
  if (ix == 0x7ff00000) {  // x is INF
    if (iy == 0x7ff00000) {
      switch (m) {
        case 0: return pi / 4;
        case 1: return -pi / 4;
        case 2: return 3 * pi / 4;
        default: return -3 * pi / 4;
      }
    }
    switch (m) {
      case 0: return 0.0;
      case 1: return -0.0;
      case 2: return pi;
      default: return -pi;
    }
  }
  if (ix + (64 << 20) < iy || iy == 0x7ff00000) return (m & 1) ? -pi / 2 : pi / 2;  // |y/x| > 2^64
  DD z{0, 0};  // atan(|y/x|)
  if ((m & 2) && iy + (64 << 20) < ix) {
    // |y/x| < 2^-64, x < 0: atan is below pi's last bit
  } else if (iy + (64 << 20) < ix) {
    return y / x;  // |y/x| < 2^-64, x > 0: atan(y/x) = y/x
  } else {
    // |y/x| in [2^-64, 2^64]: scaled by a power of two (exact) so that the larger is near
    // 1, the quotient's error is exact: |y| - t |x| is computed without rounding.
    double a = std::fabs(y), b = std::fabs(x);
    const int e = static_cast<int>(std::max(ix, iy) >> 20) - 0x3ff;
    if (e > 500 || e < -500) {
      a = std::scalbn(a, -e);
      b = std::scalbn(b, -e);
    }
    const double t = a / b;
    const DD p = two_prod(t, b);
    z = atan_dd(t, ((a - p.hi) - p.lo) / b);
  }
  switch (m) {
    case 0: return z.hi;  // atan(+,+)
    case 1: return -z.hi;  // atan(-,+)
    default: {  // atan(+,-) = pi - z, atan(-,-) = z - pi
      const DD r = two_sum(pi, -z.hi);
      const double v = r.hi + (r.lo + (pi_lo - z.lo));
      return m == 2 ? v : -v;
    }
  }
}

// musl hypot.c (MIT): the squares split exactly (Dekker), scaled away from overflow.
double hypot(double x, double y) {
  const auto sq = [](double v, double& hi, double& lo) {
    const double c = v * (0x1p27 + 1);
    const double h = v - c + c;
    const double l = v - h;
    hi = v * v;
    lo = h * h - hi + 2 * h * l + l * l;
  };
  std::uint64_t ux = bits(x) & (~0ULL >> 1);
  std::uint64_t uy = bits(y) & (~0ULL >> 1);
  if (ux < uy) std::swap(ux, uy);  // |x| >= |y|
  const int ex = static_cast<int>(ux >> 52), ey = static_cast<int>(uy >> 52);
  x = from_bits(ux);
  y = from_bits(uy);
  if (ey == 0x7ff) return y;  // hypot(inf, nan) == inf
  if (ex == 0x7ff || uy == 0) return x;
  if (ex - ey > 64) return x + y;  // hypot(x,y) ~= x + y*y/x/2 for small y/x
  // a precise sqrt argument without overflow: xh*xh must not overflow, xl*xl not underflow
  double z = 1;
  if (ex > 0x3ff + 510) {
    z = 0x1p700;
    x *= 0x1p-700;
    y *= 0x1p-700;
  } else if (ey < 0x3ff - 450) {
    z = 0x1p-700;
    x *= 0x1p700;
    y *= 0x1p700;
  }
  double hx, lx, hy, ly;
  sq(x, hx, lx);
  sq(y, hy, ly);
  // musl returns z * sqrt(ly + lx + hy + hx), within 1 ulp. orient sums the exact squares
  // in double-double and corrects the root by one Newton step on the exact residual
  // (r^2 by two_prod), within about 0.5 ulp.
  const DD s = two_sum(hx, hy);
  const double s_lo = s.lo + (lx + ly);
  const double r = std::sqrt(s.hi + s_lo);
  const DD r2 = two_prod(r, r);
  return z * (r + (((s.hi - r2.hi) - r2.lo) + s_lo) / (2 * r));
}

double ten_to_minus(int n) {
  static constexpr double powers[] = {
      1e0,   1e-1,  1e-2,  1e-3,  1e-4,  1e-5,  1e-6,  1e-7,  1e-8,  1e-9,  1e-10, 1e-11, 1e-12, 1e-13,
      1e-14, 1e-15, 1e-16, 1e-17, 1e-18, 1e-19, 1e-20, 1e-21, 1e-22, 1e-23, 1e-24, 1e-25, 1e-26, 1e-27,
      1e-28, 1e-29, 1e-30, 1e-31, 1e-32, 1e-33, 1e-34, 1e-35, 1e-36, 1e-37, 1e-38, 1e-39, 1e-40,
  };
  constexpr int last = 40;
  if (n <= 0) return 1;
  if (n <= last) return powers[n];
  return n - last <= last ? powers[last] * powers[n - last] : 0.0;
}

double asin(double x) { return atan2(x, std::sqrt((1 - x) * (1 + x))); }

double acos(double x) { return atan2(std::sqrt((1 - x) * (1 + x)), x); }

}  // namespace orient::libm
