// SPDX-License-Identifier: MIT
#pragma once
// The paper's Figures 7–13 (Pendubot) and 15–23 (cart double pendulum): which quantity each one
// plots, for which controllers, and how a figure is made from the runs of one setting. Series
// names and colours come from core's ControllerKind (HRSMC blue, HRFSMC orange, as in the lab);
// the one colour the lab does not have — HRFSMC with k1 = 5, drawn beside k1 = 0.01 — is
// defined here, once.
#include "CaseRun.h"
#include "FigureRenderer.h"
#include "ReproductionPlan.h"

#include <QString>

#include <cstdint>
#include <span>

namespace hsmc::report {

/// HRFSMC with k1 = 5 (matplotlib's third colour, after the lanes' blue and orange).
inline constexpr std::uint32_t kHrfsmcLargeK1Rgb = 0x2ca02c;
/// Its colour in words, for the report's caption.
inline constexpr const char* kHrfsmcLargeK1ColourName = "green";

enum class FigureQuantity {
    Link1,   ///< Pendubot x1 = q1 − π/2, rad
    Link2,   ///< Pendubot x3 = q2, rad
    Theta1,  ///< cart double pendulum θ1 = x3, rad
    Theta2,  ///< cart double pendulum θ2 = x1 + x3, rad
    Cart,    ///< cart position x5, m
    Input,   ///< the control u, N·m or N
};

/// Which runs a figure overlays.
enum class FigureSeriesSet {
    HrsmcAndSmallK1,  ///< HRSMC and HRFSMC k1 = 0.01
    HrsmcOnly,        ///< HRSMC
    SmallK1Only,      ///< HRFSMC k1 = 0.01
    HrsmcAndLargeK1,  ///< HRSMC and HRFSMC k1 = 5
};

struct PaperFigure {
    int number;         ///< the paper's figure number
    std::size_t plant;  ///< index into ReproductionPlan::plants()
    FigureQuantity quantity;
    FigureSeriesSet series;
};

class PaperFigures {
public:
    /// The sixteen figures, in the paper's order.
    [[nodiscard]] static std::span<const PaperFigure> all();
    /// "fig07_pendubot_link1_k1-0.01": the file name without the setting folder and extension.
    [[nodiscard]] static QString baseName(const PaperFigure& f);
    /// "Fig. 7 — Pendubot, angle of link 1, HRSMC vs HRFSMC, k1 = 0.01 (default)"
    [[nodiscard]] static QString title(const PaperFigure& f, const ReproductionSetting& setting);
    /// The figure from the setting's runs of the figure's plant with k1 = 0.01 and k1 = 5.
    /// durationScale shrinks the zoom window with a shortened run so that it stays inside it.
    [[nodiscard]] static FigureSpec spec(const PaperFigure& f, const ReproductionSetting& setting,
                                         const CaseRun& smallK1, const CaseRun& largeK1, double durationScale);
};

}  // namespace hsmc::report
