// SPDX-License-Identifier: MIT
// The paper's 24 claims as data: each one's sentence, figures, quantity, comparator and test
// (Claims.h says what the fields mean; Claims.cpp judges them).
#include "Claims.h"

#include <vector>

namespace hsmc::report {

namespace {

using T = ClaimTest;
using M = ClaimMeasure;
using L = ClaimLane;

// The paper's sentences, as printed (its k1 restored from the extracted text's garbled letter).
const std::vector<ClaimSpec>& claims()
{
    static const std::vector<ClaimSpec> claims = {
        {"P1",
         "Section 5.1, k1 = 0.01",
         "It shows that angle of link1, link2 of HRSMC and HRFSMC controllers converge to the equilibrium position "
         "for about 0.6 and 1.5 seconds.",
         "Figures 7, 8",
         "settling time of link 1 (x1)",
         "paper: 0.6 s",
         T::About,
         M::Settling,
         kPendubot,
         L::K1Small,
         {0},
         {},
         0.6,
         true},
        {"P2",
         "Section 5.1, k1 = 0.01",
         "It shows that angle of link1, link2 of HRSMC and HRFSMC controllers converge to the equilibrium position "
         "for about 0.6 and 1.5 seconds.",
         "Figures 7, 8",
         "settling time of link 2 (x3)",
         "paper: 1.5 s",
         T::About,
         M::Settling,
         kPendubot,
         L::K1Small,
         {2},
         {},
         1.5,
         true},
        {"P3", "Section 5.1, k1 = 0.01",
         "The action torque on link 1 of the HRFSMC controller has an oscillation which is completely disappeared "
         "compared with action torque on link 1 of the HRSMC controller.",
         "Figures 9, 10", "the torque u over the last second", "hrsmc", T::Gone, M::U, kPendubot, L::K1Small},
        {"P4",
         "Section 5.1, k1 = 0.01",
         "The angles link 1 and link 2 of the HRFSMC controller has an oscillation which is completely disappeared "
         "compared with angles link 1 and link 2 of the HRSMC controller.",
         "Figures 7, 8",
         "the angles of links 1 and 2 (x1, x3) over the last second",
         "hrsmc",
         T::Gone,
         M::States,
         kPendubot,
         L::K1Small,
         {0, 2}},
        {"P5", "Section 5.1, k1 = 0.01",
         "However, the HRSMC controller responds faster than the HRFSMC controller with k1 = 0.01.", "Figures 7, 8",
         "whole-plant settling time", "hrsmc", T::Slower, M::WholeSettling, kPendubot, L::K1Small},
        {"P6",
         "Section 5.1, k1 = 5",
         "It shows that angle of link1, link2 of HRSMC and HRFSMC controllers converge to the equilibrium position "
         "for about 0.6 seconds.",
         "Figures 11, 12",
         "settling times of links 1 and 2 (x1, x3)",
         "paper: 0.6 s",
         T::About,
         M::Settling,
         kPendubot,
         L::K1Large,
         {0, 2},
         {},
         0.6,
         true},
        {"P7", "Section 5.1, k1 = 5",
         "The action torque on link 1 of the HRFSMC controller has an oscillation which is greater compared with "
         "action torque on link 1 of the HRSMC controller.",
         "Figure 13", "RMS of the torque u over the last second", "hrsmc", T::Greater, M::U, kPendubot, L::K1Large},
        {"P8",
         "Section 5.1, k1 = 5",
         "The angles link 1 and link 2 of the HRFSMC controller has an oscillation which is greater compared with "
         "angles link 1 and link 2 of the HRSMC controller.",
         "Figures 11, 12",
         "RMS of the angles of links 1 and 2 (x1, x3) over the last second",
         "hrsmc",
         T::Greater,
         M::States,
         kPendubot,
         L::K1Large,
         {0, 2}},
        {"P9", "Section 5.1, k1 = 5",
         "However, the HRFSMC controller responds faster than the HRSMC controller with k1 = 5.", "Figures 11, 12",
         "whole-plant settling time", "hrsmc", T::Faster, M::WholeSettling, kPendubot, L::K1Large},
        {"G1", "Section 5.1, in general",
         "With smaller k1 value, the ability to remove chattering signals of HRFSMC controller will be better than "
         "HRSMC controllers.",
         "Figures 7–10, 15–19", "RMS of u over the last second, k1 = 0.01", "hrsmc", T::Smaller, M::U, kBothPlants,
         L::K1Small},
        {"G2", "Section 5.1, in general", "But to achieve this capability, the system will respond more slowly, …",
         "Figures 7–10, 15–19", "whole-plant settling time, k1 = 0.01", "hrsmc", T::Slower, M::WholeSettling,
         kBothPlants, L::K1Small},
        {"G3", "Section 5.1, in general", "… the transition value will be larger.", "Figures 7–10, 15–19",
         "the transient: the largest overshoot of a position, k1 = 0.01 (judged against HRSMC)", "hrsmc", T::Greater,
         M::Overshoot, kBothPlants, L::K1Small},
        {"G4", "Section 5.1, in general",
         "In contrast to the larger k1 value, HFSMC controller responds more quickly, …", "Figures 11–13, 20–23",
         "whole-plant settling time, k1 = 5", "hrsmc", T::Faster, M::WholeSettling, kBothPlants, L::K1Large},
        {"G5", "Section 5.1, in general", "… larger transient value …", "Figures 11–13, 20–23",
         "the transient: the largest overshoot of a position, k1 = 5 (judged against HRSMC)", "hrsmc", T::Greater,
         M::Overshoot, kBothPlants, L::K1Large},
        {"G6", "Section 5.1, in general", "… will have a larger chattering.", "Figures 11–13, 20–23",
         "RMS of u over the last second, k1 = 5", "hrsmc", T::Greater, M::U, kBothPlants, L::K1Large},
        {"D1",
         "Section 5.2, k1 = 0.01",
         "It shows that angle of pendulum 1, pendulum 2, cart position of HRSMC and HRFSMC controllers converge to "
         "the equilibrium position for about 3.5 seconds.",
         "Figures 15–17",
         "whole-plant settling time (θ2 − θ1, θ1, cart)",
         "paper: 3.5 s",
         T::About,
         M::WholeSettling,
         kCart,
         L::K1Small,
         {},
         {},
         3.5,
         true},
        {"D2", "Section 5.2, k1 = 0.01",
         "The Control force operating on the cart of HRFSMC control has oscillation, which is completely eliminated "
         "compared with the control force operating in the cart of HRSMC controller.",
         "Figures 18, 19", "the force u over the last second", "hrsmc", T::Gone, M::U, kCart, L::K1Small},
        {"D3",
         "Section 5.2, k1 = 0.01",
         "The angles pendulum 1 and cart position of the HRFSMC controller has an oscillation which is completely "
         "disappeared compared with angles link 1 and cart position of the HRSMC controller.",
         "Figures 15, 17",
         "pendulum 1's angle θ1 (x3) and the cart position (x5) over the last second",
         "hrsmc",
         T::Gone,
         M::States,
         kCart,
         L::K1Small,
         {},
         {2, 4}},
        {"D4", "Section 5.2, k1 = 0.01",
         "However, the HRSMC controller responds faster than the HRFSMC controller with k1 = 0.01.", "Figures 15–17",
         "whole-plant settling time", "hrsmc", T::Slower, M::WholeSettling, kCart, L::K1Small},
        {"D5",
         "Section 5.2, k1 = 5",
         "It shows that angle of pendulum 1, pendulum 2, cart position of HRSMC and HRFSMC controllers converge to "
         "the equilibrium position for about 3.5 seconds.",
         "Figures 20–22",
         "whole-plant settling time (θ2 − θ1, θ1, cart)",
         "paper: 3.5 s",
         T::About,
         M::WholeSettling,
         kCart,
         L::K1Large,
         {},
         {},
         3.5,
         true},
        {"D6", "Section 5.2, k1 = 5",
         "The control force operating on the cart of HRFSMC control has oscillation, which is smaller compared with "
         "the control force operating in the cart of HRSMC controller.",
         "Figure 23", "RMS of the force u over the last second", "hrsmc", T::Smaller, M::U, kCart, L::K1Large},
        {"D7",
         "Section 5.2, k1 = 5",
         "The angles pendulum 1 and cart position of the HRFSMC controller has an oscillation which is smaller "
         "compared with angles link 1 and cart position of the HRSMC controller.",
         "Figures 20, 22",
         "RMS of θ1 (x3) and of the cart position (x5) over the last second",
         "hrsmc",
         T::Smaller,
         M::States,
         kCart,
         L::K1Large,
         {},
         {2, 4}},
        {"D8", "Section 5.2, k1 = 5",
         "However, the HRSMC controller responds equally to the HRFSMC controller with k1 = 5.", "Figures 20–22",
         "whole-plant settling time", "hrsmc", T::Equally, M::WholeSettling, kCart, L::K1Large},
        {"C1", "Section 6 (conclusion)",
         "From the simulation results have shown that hierarchical robust fuzzy sliding mode controller in both "
         "systems pendubot and cart double inverted pendulum has completely eliminated chattering phenomena compared "
         "to the hierarchical robust sliding mode controller.",
         "Figures 9, 10, 18, 19", "u over the last second, k1 = 0.01", "hrsmc", T::Gone, M::U, kBothPlants, L::K1Small},
    };
    return claims;
}

}  // namespace

std::span<const ClaimSpec> claimTable()
{
    return claims();
}

}  // namespace hsmc::report
