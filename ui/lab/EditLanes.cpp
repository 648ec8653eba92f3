// SPDX-License-Identifier: MIT
#include "EditLanes.h"

namespace hsmc::ui {

std::uint32_t changedLanes(const core::Event& e, const core::Scenario& s)
{
    const std::uint32_t all = s.lanes.size() >= 32 ? ~0u : (1u << s.lanes.size()) - 1u;
    if (e.kind != core::EventKind::Edit || e.lanes == 0) return all;
    std::uint32_t out = 0;
    for (std::size_t i = 0; i < s.lanes.size() && i < 32; ++i) {
        if (!(e.lanes & (1u << i))) continue;
        for (const core::Assignment& a : e.changes)
            if (core::controllerReads(s.lanes[i].controller, a.name)) {
                out |= 1u << i;
                break;
            }
    }
    return out;
}

QString parameterSymbol(const QString& name)
{
    if (name == QLatin1String("eta")) return QStringLiteral("η");
    if (name == QLatin1String("s_scale")) return QStringLiteral("S_scale");
    if (name == QLatin1String("ts")) return QStringLiteral("Ts");
    if (name == QLatin1String("amplitude")) return QStringLiteral("A");
    // The real plant's settings: err.theta2 → Δθ₂, fric.v1 → b₁, fric.c2 → F₂, lag → τ.
    if (name.startsWith(QLatin1String("err.")))
        return QStringLiteral("Δ") +
               parameterSymbol(QString(name.mid(4)).replace(QLatin1String("theta"), QStringLiteral("θ")));
    if (name.startsWith(QLatin1String("fric.v")) || name.startsWith(QLatin1String("fric.c")))
        return parameterSymbol((name[5] == QLatin1Char('v') ? QStringLiteral("b") : QStringLiteral("F")) + name.mid(6));
    if (name == QLatin1String("lag")) return QStringLiteral("τ");
    // The baselines' names (ParameterSpec writes them the same): lqr_q2 → q₂, lqr_r → R, smc_a2 → a₂,
    // smc_k → K, smc_phi → φ, st_k1 → k₁ (the mark's lane says whose).
    if (name == QLatin1String("lqr_r")) return QStringLiteral("R");
    if (name == QLatin1String("smc_k")) return QStringLiteral("K");
    if (name == QLatin1String("smc_phi")) return QStringLiteral("φ");
    for (const char* prefix : {"lqr_q", "smc_a", "st_k"}) {
        const QLatin1String pre(prefix);
        if (name.startsWith(pre) && name.size() > pre.size() && name[pre.size()].isDigit())
            return parameterSymbol(QString(name.mid(pre.size() - 1)));  // "q2", "a2", "k1"
    }
    // A stem and a subsystem or set index: c1 → c₁, lambda2 → λ₂, dbar1 → d̄₁, k1 → k₁, p3 → p₃.
    qsizetype digits = name.size();
    while (digits > 0 && name[digits - 1].isDigit()) --digits;
    if (digits == name.size() || digits == 0) return name;
    const QString stem = name.left(digits);
    QString out = stem == QLatin1String("lambda")  ? QStringLiteral("λ")
                  : stem == QLatin1String("dbar")  ? QStringLiteral("d\u0304")
                  : stem == QLatin1String("sigma") ? QStringLiteral("σ")
                                                   : stem;
    if (out == stem && stem != QLatin1String("c") && stem != QLatin1String("k") && stem != QLatin1String("q") &&
        stem != QLatin1String("a") && stem != QLatin1String("p") && stem != QLatin1String("y") &&
        stem != QStringLiteral("θ") && stem != QLatin1String("b") && stem != QLatin1String("F") &&
        stem != QLatin1String("m") && stem != QLatin1String("l"))
        return name;
    for (qsizetype i = digits; i < name.size(); ++i) out += QChar(0x2080 + (name[i].unicode() - '0'));
    return out;
}

}  // namespace hsmc::ui
