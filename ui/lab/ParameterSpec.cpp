// SPDX-License-Identifier: MIT
#include "ParameterSpec.h"

#include "EditLanes.h"

#include "control/ControllerKind.h"
#include "control/ControllerParams.h"
#include "io/TextFormat.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace hsmc::ui {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("ParameterSpec", text);
}

// "c", 3 for "c3"; the whole name and 0 when it does not end in an index.
std::pair<std::string, int> split(const std::string& name)
{
    std::size_t d = name.size();
    while (d > 0 && std::isdigit(static_cast<unsigned char>(name[d - 1]))) --d;
    if (d == name.size() || d == 0) return {name, 0};
    return {name.substr(0, d), std::stoi(name.substr(d))};
}

QString sub(int i)
{
    return io::subscript(i);
}

// Who reads a name no group of the lab's own covers: the controllers that read it and not
// every other one (a parameter every controller reads would be the method's own).
QString readers(const std::string& name)
{
    QStringList who;
    for (const core::ControllerKind& k : core::controllerKinds())
        if (core::controllerReads(k.id, name))
            who << QString::fromUtf8(k.displayName.data(), qsizetype(k.displayName.size()));
    if (who.size() == qsizetype(core::controllerKinds().size())) return tr("Every controller");
    return who.join(QStringLiteral(", "));
}

}  // namespace

ParameterSpec parameterSpec(const std::string& name, const core::Plant* plant, double paperValue,
                            const QString (&lane)[2])
{
    ParameterSpec s;
    s.label = parameterSymbol(QString::fromStdString(name));
    const auto [stem, i] = split(name);
    if (stem == "c" && i >= 1 && i <= core::kMaxSubsystems) {
        const double bound = plant ? plant->slopeBounds()[i - 1] : 10.0;
        s.group = ParameterSpec::Group::Surfaces;
        s.unit = tr("1/s");
        s.range = {0.1, std::max({1.5 * bound, 3.0 * paperValue, 10.0}), 3, true};
        // The symbols are built apart: QString::arg would read "c%10" as placeholder 10.
        const QString ci = QStringLiteral("c") + sub(i), ci0 = ci + sub(0);
        const QString xa = QStringLiteral("x") + sub(2 * i - 1), xb = QStringLiteral("x") + sub(2 * i);
        s.tooltip = tr("Slope of the subsystem surface %1 = %2·%3 + %4. On the surface %3 decays like exp(−%2·t): "
                       "a larger %2 is faster but asks for more control. The stability condition (Help ▸ The "
                       "method) needs 0 < %2 < %5 = %6.")
                        .arg(QStringLiteral("s") + sub(i), ci, xa, xb, ci0, io::decimals(bound, 2));
    } else if (stem == "lambda" && i >= 1 && i < core::kMaxSubsystems) {
        s.group = ParameterSpec::Group::Surfaces;
        s.range = {0.01, 10.0, 3, true};
        s.tooltip = tr("Layer weight of the hierarchy: S%1 = λ%2·S%2 + s%1. It sets how much the lower layer's "
                       "surface counts in the top surface Sₙ that the law drives to zero (non-zero).")
                        .arg(i + 1)
                        .arg(i);
    } else if (name == "k") {
        s.group = ParameterSpec::Group::Law;
        s.unit = tr("1/s");
        s.range = {0.0, std::max(20.0, 3.0 * paperValue), 3, false};  // room above a plant's default
        s.tooltip =
            tr("Reaching gain: the −k·Sₙ term pulls Sₙ to zero exponentially at rate k. Larger k reaches "
               "the surface sooner, with a larger control effort.");
    } else if (name == "eta") {
        s.group = ParameterSpec::Group::Law;
        s.range = {0.0, std::max(30.0, 3.0 * paperValue), 3, false};
        s.tooltip = tr("Constant switching gain: −η·sgn(Sₙ) gives finite-time reaching and robustness. Larger η: "
                       "more robust, more chattering. The fuzzy controller replaces it with η(Sₙ). Lanes: %1 | %2.")
                        .arg(lane[0], lane[1]);
    } else if (stem == "dbar" && i >= 1 && i <= core::kMaxSubsystems) {
        s.group = ParameterSpec::Group::Law;
        s.range = {0.0, std::max(1.0, 3.0 * paperValue), 3, false};
        s.tooltip = tr("Assumed bound of the mismatch d%1 on subsystem %1. The law adds −D·m(Sₙ) with "
                       "D = Σ|αᵢ|·d̄ᵢ (the true disturbance amplitude is set below).")
                        .arg(i);
    } else if (name == "k1") {
        s.group = ParameterSpec::Group::Fuzzy;
        s.range = {0.001, 20.0, 3, true};
        s.tooltip =
            tr("Post-processing gain of the fuzzy block: η(Sₙ) = k₁·Σβⱼyⱼ/Σβⱼ. The paper compares "
               "k₁ = 0.01 (little chattering, slower) with k₁ = 5 (faster, more chattering).");
    } else if (name == "s_scale") {
        s.group = ParameterSpec::Group::Fuzzy;
        s.label = QStringLiteral("S_scale");
        s.range = {1e-4, 10.0, 4, true};
        s.tooltip =
            tr("Input scaling of the fuzzy block: z = Sₙ / S_scale. A small S_scale saturates the fuzzy "
               "input early (k₁ = 5 chatters more only around S_scale = 0.001); it is also the boundary "
               "layer of the sat mismatch term.");
    } else if ((stem == "p" || stem == "y") && i >= 1 && i <= core::kFuzzySets) {
        s.group = ParameterSpec::Group::None;
    } else if (stem == "lqr_q" && i >= 1 && i <= core::kMaxStates) {
        s.group = ParameterSpec::Group::Other;
        s.groupTitle = tr("LQR weights");
        s.label = QStringLiteral("q") + sub(i);
        s.range = {0.0, std::max(1000.0, 3.0 * paperValue), 3, false};  // 0 allowed: a state the cost leaves out
        s.tooltip = tr("LQR's weight on state x%1 in the cost ∫ xᵀQx + R u² dt (Q = diag(q₁ … q₂ₙ), ≥ 0). "
                       "Larger: that state settles faster, with more input. The gain is recomputed at once; "
                       "weights without a stabilising gain are refused.")
                        .arg(sub(i));
    } else if (name == "lqr_r") {
        s.group = ParameterSpec::Group::Other;
        s.groupTitle = tr("LQR weights");
        s.label = QStringLiteral("R");
        s.range = {1e-3, std::max(1000.0, 3.0 * paperValue), 3, true};
        s.tooltip = tr("LQR's weight on the input u (> 0). Larger: gentler input, slower settling.");
    } else if (stem == "smc_a" && i >= 2 && i <= core::kMaxSubsystems) {
        s.group = ParameterSpec::Group::Other;
        s.groupTitle = tr("SMC surface and boundary layer");
        s.label = QStringLiteral("a") + sub(i);
        s.range = {0.01, std::max(20.0, 3.0 * paperValue), 3, true};
        s.tooltip = tr("Weight of s%1 in SMC's one surface s = Σ aᵢ sᵢ (a₁ = 1; non-zero). The default is "
                       "the hierarchy's αᵢ/α₁, the same surface as Sₙ, scaled.")
                        .arg(sub(i));
    } else if (name == "smc_k") {
        s.group = ParameterSpec::Group::Other;
        s.groupTitle = tr("SMC surface and boundary layer");
        s.label = QStringLiteral("K");
        s.range = {0.0, std::max(30.0, 3.0 * paperValue), 3, false};
        s.tooltip = tr("SMC's switching gain (≥ 0): s′ = −K·sat(s/φ). Outside the layer a relay of size K.");
    } else if (name == "smc_phi") {
        s.group = ParameterSpec::Group::Other;
        s.groupTitle = tr("SMC surface and boundary layer");
        s.label = QStringLiteral("φ");
        s.range = {1e-4, std::max(10.0, 3.0 * paperValue), 4, true};
        s.tooltip =
            tr("SMC's boundary-layer width (> 0): inside |s| < φ the switching is linear, K·s/φ, which "
               "removes the chattering at the price of a band of width about φ around s = 0.");
    } else if (name == "st_k1" || name == "st_k2") {
        s.group = ParameterSpec::Group::Other;
        s.groupTitle = tr("Super-twisting gains");
        s.label = QStringLiteral("k") + sub(i);
        s.range = {0.0, std::max(i == 1 ? 30.0 : 100.0, 3.0 * paperValue), 3, false};
        s.tooltip = i == 1 ? tr("Super-twisting's proportional gain (≥ 0) on |Sₙ|^½·sgn(Sₙ). Levant's choice for a "
                                "mismatch rate bound L: k₁ = 1.5·√L.")
                           : tr("Super-twisting's integral gain (≥ 0): v′ = k₂·sgn(Sₙ), and v enters u. Levant's "
                                "choice: k₂ = 1.1·L. The integral restarts at 0 at every reset.");
    } else {
        // A parameter of a controller the panel has no words for: two decades either side of
        // its default, so the default sits mid-slider and a typo of ten is still in reach.
        s.group = ParameterSpec::Group::Other;
        s.groupTitle = readers(name);
        const double v = std::abs(paperValue);
        if (std::isfinite(v) && v > 0.0)
            s.range = {v / 100.0, v * 100.0, 4, true};
        else
            s.range = {0.0, 10.0, 3, false};
        s.tooltip = tr("%1, read by %2 (Help ▸ The parameters). Default %3.")
                        .arg(s.label, s.groupTitle, QString::number(paperValue, 'g', 6));
    }
    if (s.group == ParameterSpec::Group::Other && s.groupTitle.isEmpty()) s.groupTitle = readers(name);
    return s;
}

}  // namespace hsmc::ui
