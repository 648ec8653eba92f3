// SPDX-License-Identifier: MIT
#pragma once
// StopCauses: what the lab can tell from the parameters about why a lane stopped (diverged, fell,
// became singular) — for the banner over that lane's plots. Nothing here guesses from the trace:
// each cause is a condition of the method (Help ▸ The method) read off the parameters:
// - a slope c_i at or past its bound c_i0 (Plant::slopeBounds), or not positive;
// - the law near its singular point: Σ alpha_i b_i (the denominator of u_eq) at the upright is
//   small or has the other sign than with the paper's gains — for the Pendubot λ₁ near −b₂/b₁
//   (≈ 1.896 with the paper's plant), the value where it is zero;
// - the reaching gain k ≤ 0, or HRSMC's switching gain eta ≤ 0.
// GUI thread only (QString); no state.
#include "control/ControllerParams.h"
#include "plants/Plant.h"
#include "sim/Scenario.h"

#include <QString>
#include <QStringList>

namespace hsmc::ui {

struct StopCauses {
    /// The lane a stop message names ("HRSMC: the plant fell …" → its lane), or -1 (e.g. the
    /// duration was reached: not a failure).
    [[nodiscard]] static int lane(const QString& message, const core::Scenario& s);
    /// The value of λ₁ at which Σ alpha_i b_i is zero at the upright, the other parameters as in
    /// p (the law is linear in λ₁); NaN for n = 1 or when λ₁ does not enter it.
    [[nodiscard]] static double singularLambda1(const core::Plant& plant, const core::ControllerParams& p);
    /// The likely causes in words, most telling first; empty when the parameters show none.
    [[nodiscard]] static QStringList causes(const core::Plant& plant, const core::ControllerParams& p,
                                            const std::string& controllerId);
};

}  // namespace hsmc::ui
