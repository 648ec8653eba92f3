// SPDX-License-Identifier: MIT
#pragma once
// sin and cos of the Pendubot's angles, written once for the scalar simulator (double) and for the
// batch kernel's vectors (GCC's vector extension, W doubles a register, see
// batch/PendubotPackKernel.h).
//
// Why hand-written: the batch kernel must give every lane the scalar simulator's values bit for
// bit, and the sliding law's sign term turns a last-bit difference into another trajectory. No
// library promises that: glibc picks its sin per CPU (FMA or not), a vector math library differs
// from the scalar one in the last bits and between widths. Here every operation is one exactly
// rounded IEEE operation (+, −, ×, comparisons, selections; no FMA: the translation units that
// use it are built with -ffp-contract=off), in one fixed order, the same in every lane, at every
// vector width and in the scalar code, so all of them round alike.
//
// How: a Cody–Waite reduction by π/2 into two doubles r + y (π/2 split into three 33-bit parts and
// a 53-bit tail, so k·part is exact for |k| < 2^20 and the leading subtractions are exact near a
// multiple of π/2) and fdlibm's kernels __kernel_sin/__kernel_cos(r, y) on [−π/4, π/4]. Arguments
// of magnitude beyond kReduceLimit (only a run that blows up gets there), infinities and NaN go,
// lane by lane, to sinCosLarge (SinCos.cpp, compiled once), the C library's sin and cos with their
// careful (Payne–Hanek) reduction; both paths call that same function.
//
// Accuracy, measured against long double sinl/cosl: largest error 0.78 ulp for sin and 0.79 for cos
// over 10^7 arguments uniform in [−50, 50] and as many in [−2^19, 2^19]; 0.94 ulp at the doubles
// within 2 ulps of every multiple of π/2 up to 2^19; 0.52 ulp over 10^6 in [−1e300, 1e300] (the C
// library's path); within 1 ulp for every finite argument is the bound tests/core/tst_sincos.cpp
// checks. sin(±0) = ±0, sin x = x for |x| < 2^-27 (subnormals included), cos of those is 1; NaN
// for ±∞ and NaN.
#include <cstring>
#include <type_traits>

namespace hsmc::core {

// The largest |x| the polynomial path takes: 2^19, so k = round(x·2/π) < 2^19 (exact products).
inline constexpr double kReduceLimit = 524288.0;

// sin and cos of any double, the reduction for |x| > kReduceLimit, infinities and NaN (the C
// library's sin and cos, called from one translation unit so both paths share its code).
void sinCosLarge(double x, double& s, double& c);

namespace detail {
template <typename V, typename I>
[[gnu::always_inline]] inline I sinCosBits(V t)
{
    I i;
    static_assert(sizeof i == sizeof t);
    std::memcpy(&i, &t, sizeof t);
    return i;
}

// The polynomial path; every lane must satisfy |x| ≤ kReduceLimit for its value to mean anything
// (other lanes give garbage but no undefined behaviour: the quadrant comes from the bits).
template <typename V, typename I>
[[gnu::always_inline]] inline void sinCosReduced(V x, V& sn, V& cs)
{
    // x·2/π + 1.5·2^52 − 1.5·2^52 rounds x·2/π to the nearest integer k; the sum's low mantissa
    // bits are k in two's complement, so k mod 4 (the quadrant) is read from them.
    const V shifted = x * 6.36619772367581382433e-01 + 0x1.8p52;
    const V k = shifted - 0x1.8p52;
    // r + y = x − k·π/2 in two doubles, π/2 = p1 + p2 + p3 + p3t. x − k·p1 and k·p2 are exact (k·p1,
    // k·p2 fit 53 bits; Sterbenz), e is the rounding error of t − k·p2 (Fast2Sum; 0 when they
    // cancel), and the last parts, far below, round once; then r, y renormalised.
    const V t = x - k * 1.57079632673412561417e+00;  // p1: π/2's first 33 bits
    const V w = k * 6.07710050630396597660e-11;      // p2: its next 33
    const V r1 = t - w;
    const V e = (t - r1) - w;
    const V tail = k * 2.02226624871116645580e-21 + k * 8.47842766036889956997e-32;  // p3 (33 bits), p3t
    const V d = e - tail;
    const V r = r1 + d;
    const V y = (r1 - r) + d;
    const V z = r * r;
    const V v = z * r;
    // fdlibm __kernel_sin(r, y): r − ((z(y/2 − v·P) − y) − v·S1), P = S2 + z(S3 + z(S4 + z(S5 + z S6))).
    const V ps =
        8.33333333332248946124e-03 +
        z * (-1.98412698298579493134e-04 +
             z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)));
    V s = r - ((z * (0.5 * y - v * ps) - y) - v * -1.66666666666666324348e-01);
    // sin x = x exactly rounded for |x| < 2^-27 (k = 0 there); taken from x itself, as the sums
    // above turn −0 into +0.
    s = ((x > -0x1p-27) & (x < 0x1p-27)) ? x : s;
    // fdlibm __kernel_cos(r, y) for |r| ≤ π/4 (< 0.78125, its w = 1 − z/2 branch).
    const V pc = z * (4.16666666666666019037e-02 +
                      z * (-1.38888888888741095749e-03 +
                           z * (2.48015872894767294178e-05 +
                                z * (-2.75573143513906633035e-07 +
                                     z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
    const V hz = 0.5 * z;
    const V wc = 1.0 - hz;
    const V c = wc + (((1.0 - wc) - hz) + (z * pc - r * y));
    const I q = sinCosBits<V, I>(shifted) & 3;
    const auto odd = (q & 1) != 0;
    const auto neg = (q & 2) != 0;
    const V sinv = odd ? c : s;
    const V cosv = odd ? s : c;
    sn = neg ? -sinv : sinv;
    cs = (neg != odd) ? -cosv : cosv;
}
}  // namespace detail

// sin x and cos x for a double (I = long long) or for a vector of doubles (I: the vector of as
// many long long); the same value for a lane as for the same double.
template <typename V, typename I>
[[gnu::always_inline]] inline void sinCos(V x, V& sn, V& cs)
{
    if constexpr (std::is_same_v<V, double>) {
        if (!(x <= kReduceLimit && x >= -kReduceLimit)) {
            sinCosLarge(x, sn, cs);
            return;
        }
        detail::sinCosReduced<V, I>(x, sn, cs);
    } else {
        detail::sinCosReduced<V, I>(x, sn, cs);
        constexpr int W = sizeof(V) / sizeof(double);
        for (int l = 0; l < W; ++l)
            if (!(x[l] <= kReduceLimit && x[l] >= -kReduceLimit)) {
                double s, c;
                sinCosLarge(x[l], s, c);
                sn[l] = s;
                cs[l] = c;
            }
    }
}

// The scalar form the Pendubot's simulator uses.
[[gnu::always_inline]] inline void sinCos(double x, double& sn, double& cs)
{
    sinCos<double, long long>(x, sn, cs);
}

}  // namespace hsmc::core
