// SPDX-License-Identifier: MIT
#pragma once
// The batch kernel's integration, written once for any vector width W (GCC's vector extension:
// a V is W doubles in one register, each operation lane by lane). Included only by the
// per-instruction-set translation units, which define HSMC_PACK_ISA (a namespace of their own,
// so the two builds of these functions never share a symbol) and HSMC_PACK_WIDTH (W; GCC takes a
// vector size from a constant, not from a template argument), and are compiled with
// -ffp-contract=off: every operation is one exactly rounded IEEE operation, the same in every
// lane and at every width, so a lane's result is the scalar code's whatever W or slot it has.
//
// Eigen is not used here on purpose: its inline functions, compiled once with -mavx2 and once
// without, would be one symbol in two versions and the linker may keep the AVX2 one for both.
#include "batch/PendubotPack.h"
#include "model/SinCos.h"

#if !defined(HSMC_PACK_ISA) || !defined(HSMC_PACK_WIDTH)
#error "define HSMC_PACK_ISA (the translation unit's namespace) and HSMC_PACK_WIDTH before including this header"
#endif

namespace hsmc::core::detail::HSMC_PACK_ISA {
namespace {

struct Lanes {
    static constexpr int W = HSMC_PACK_WIDTH;
    static_assert(kPackSlots % W == 0, "a pack is a whole number of vectors");
    typedef double V __attribute__((vector_size(8 * HSMC_PACK_WIDTH)));
    typedef long long I __attribute__((vector_size(8 * HSMC_PACK_WIDTH)));

    static V load(const double* p)
    {
        V v;
        __builtin_memcpy(&v, p, sizeof v);
        return v;
    }
    static void store(double* p, V v) { __builtin_memcpy(p, &v, sizeof v); }
    static V splat(double a)
    {
        V v;
        for (int l = 0; l < W; ++l) v[l] = a;
        return v;
    }

    struct Params {
        V t1, t2, t3, t4, t5, g;
    };

    // Pendubot::dynamics, the same expressions in the same order (the parentheses C++ implies
    // are written out where a reader might miss them), with its sin and cos: core::sinCos, whose
    // vector form gives each lane the scalar form's value bit for bit.
    static void dynamics(const V (&x)[4], const Params& p, V& f0, V& f1, V& b0, V& b1)
    {
        V sin0, cos0, s2, c2;
        sinCos<V, I>(x[0], sin0, cos0);
        sinCos<V, I>(x[2], s2, c2);
        const V sq1 = cos0;
        const V cq1 = -sin0;
        const V cq12 = cq1 * c2 - sq1 * s2;
        const V dq1 = x[1];
        const V dq2 = x[3];
        const V two = splat(2.0);

        const V m11 = (p.t1 + p.t2) + (two * p.t3) * c2;
        const V m12 = p.t2 + p.t3 * c2;
        const V m22 = p.t2;
        const V det = m11 * m22 - m12 * m12;

        const V r1 = ((p.t3 * s2) * ((two * dq1) * dq2 + dq2 * dq2) - (p.t4 * p.g) * cq1) - (p.t5 * p.g) * cq12;
        const V r2 = (((-p.t3) * s2) * dq1) * dq1 - (p.t5 * p.g) * cq12;

        f0 = (m22 * r1 - m12 * r2) / det;
        f1 = ((-m12) * r1 + m11 * r2) / det;
        b0 = m22 / det;
        b1 = (-m12) / det;
    }

    // Plant::derivative: x'_{2i} = f_i + b_i u + d_i.
    static void derivative(const V (&x)[4], const Params& p, V u, V d0, V d1, V (&k)[4])
    {
        V f0, f1, b0, b1;
        dynamics(x, p, f0, f1, b0, b1);
        k[0] = x[1];
        k[1] = (f0 + b0 * u) + d0;
        k[2] = x[3];
        k[3] = (f1 + b1 * u) + d1;
    }

    // One chunk of W slots starting at slot `first`: odeint's runge_kutta4 (the generic
    // Runge–Kutta with the classic tableau), whose stages are x + Σ (a_ij·h)·k_j summed left to
    // right from 1·x, zero coefficients included (0·k is not always +0: it keeps NaN and signs).
    static void step(PendubotPack& pk, int first)
    {
        Params p;
        p.t1 = load(&pk.theta[0][first]);
        p.t2 = load(&pk.theta[1][first]);
        p.t3 = load(&pk.theta[2][first]);
        p.t4 = load(&pk.theta[3][first]);
        p.t5 = load(&pk.theta[4][first]);
        p.g = load(&pk.g[first]);
        const V h = load(&pk.h[first]);
        const V u = load(&pk.u[first]);
        const V d0 = load(&pk.d[0][first]);
        const V d1 = load(&pk.d[1][first]);
        V x[4];
        for (int j = 0; j < 4; ++j) x[j] = load(&pk.x[j][first]);

        // The tableau's products with h, as odeint forms them (a_ij·dt, b_j·dt).
        const V one = splat(1.0);
        const V a10 = splat(1.0 / 2.0) * h;
        const V a20 = splat(0.0) * h, a21 = splat(1.0 / 2.0) * h;
        const V a30 = splat(0.0) * h, a31 = splat(0.0) * h, a32 = splat(1.0) * h;
        const V b0 = splat(1.0 / 6.0) * h, b1 = splat(1.0 / 3.0) * h, b2 = splat(1.0 / 3.0) * h,
                b3 = splat(1.0 / 6.0) * h;

        I substeps;
        int most = 0;
        for (int l = 0; l < W; ++l) {
            substeps[l] = pk.substeps[first + l];
            most = pk.substeps[first + l] > most ? pk.substeps[first + l] : most;
        }

        for (int s = 0; s < most; ++s) {
            V k1[4], k2[4], k3[4], k4[4], xt[4];
            if (s == 0) {
                // The first stage of the first substep from f, b at x(t_k).
                const V f0 = load(&pk.f[0][first]), f1 = load(&pk.f[1][first]);
                const V g0 = load(&pk.b[0][first]), g1 = load(&pk.b[1][first]);
                k1[0] = x[1];
                k1[1] = (f0 + g0 * u) + d0;
                k1[2] = x[3];
                k1[3] = (f1 + g1 * u) + d1;
            } else {
                derivative(x, p, u, d0, d1, k1);
            }
            for (int j = 0; j < 4; ++j) xt[j] = one * x[j] + a10 * k1[j];
            derivative(xt, p, u, d0, d1, k2);
            for (int j = 0; j < 4; ++j) xt[j] = (one * x[j] + a20 * k1[j]) + a21 * k2[j];
            derivative(xt, p, u, d0, d1, k3);
            for (int j = 0; j < 4; ++j) xt[j] = ((one * x[j] + a30 * k1[j]) + a31 * k2[j]) + a32 * k3[j];
            derivative(xt, p, u, d0, d1, k4);
            // A slot whose run takes fewer substeps keeps its x from here on.
            I sv;
            for (int l = 0; l < W; ++l) sv[l] = s;
            const I more = sv < substeps;
            for (int j = 0; j < 4; ++j) {
                const V next = (((one * x[j] + b0 * k1[j]) + b1 * k2[j]) + b2 * k3[j]) + b3 * k4[j];
                x[j] = more ? next : x[j];
            }
        }
        for (int j = 0; j < 4; ++j) store(&pk.x[j][first], x[j]);
    }

    static void stepAll(PendubotPack& pk)
    {
        for (int first = 0; first < kPackSlots; first += W) {
            bool any = false;
            for (int l = 0; l < W; ++l) any = any || pk.active[first + l];
            if (any) step(pk, first);
        }
    }
};

}  // namespace
}  // namespace hsmc::core::detail::HSMC_PACK_ISA
