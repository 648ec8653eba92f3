// SPDX-License-Identifier: MIT
#pragma once
// One evaluation is one candidate's cost over all its draws. A batch of candidates × draws goes to
// the batch runner (batch/Batch.h) in one call, spread over the threads; results depend only on the
// candidates and the draws, never on the thread count. The draws are the cells of a Monte-Carlo
// study (study/StudySpec.h: cellScenario), fixed by its seed, or the nominal scenario alone.
#include "study/StudySpec.h"
#include "tune/TuneCost.h"
#include "tune/TuneSpace.h"

#include <atomic>
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace hsmc::core {

/// Thrown by evaluate when the cancel flag is set: the batch in flight is dropped whole.
struct TuneCancelled {};

class TuneEvaluator {
public:
    /// base: the scenario with the tuned lane alone (or the lanes tuned together); draws: nullptr =
    /// the nominal case only.
    TuneEvaluator(Scenario base, CostSpec cost, const StudySpec* draws, int threads,
                  const std::atomic<bool>* cancel = nullptr);

    [[nodiscard]] std::size_t drawCount() const { return scenarios_.size(); }
    [[nodiscard]] const CostSpec& cost() const { return cost_; }
    /// The cost of each parameter set over every draw (one batch run); base must have one lane.
    [[nodiscard]] std::vector<CandidateCost> evaluate(std::span<const ControllerParams> candidates) const;
    /// Lanes tuned together: each candidate holds one parameter set per lane of base. Each lane
    /// runs alone on every draw (the same draw and disturbance for every lane, as a study runs its
    /// lanes side by side), all in one batch; the cost combines the lanes (combineLanes).
    [[nodiscard]] std::vector<CandidateCost> evaluateLanes(
        std::span<const std::vector<ControllerParams>> candidates) const;
    [[nodiscard]] std::size_t laneCount() const { return base_.lanes.size(); }

private:
    Scenario base_;
    CostSpec cost_;
    std::vector<Scenario> scenarios_;   ///< one per draw, the tuned lane's parameters to be set
    std::vector<std::string> refused_;  ///< per draw: why the draw itself is refused (empty: fine)
    int threads_ = 0;
    const std::atomic<bool>* cancel_ = nullptr;
};

/// The default draws of a robust tuning: every nominal parameter of the plant but g off by up to
/// ±10 % (uniform), and a disturbance sequence of each draw's own.
[[nodiscard]] std::vector<RandomVariable> defaultDraws(const Scenario& base);
/// A Monte-Carlo study of `runs` draws of `random` around base, with its seed.
[[nodiscard]] StudySpec drawStudy(const Scenario& base, std::vector<RandomVariable> random, std::size_t runs,
                                  std::uint64_t seed);
/// The seed of the held-out draws for a tuning seed (another sequence, never the tuning one), below
/// 2^53 so a study file holds it exactly.
[[nodiscard]] std::uint64_t heldOutSeed(std::uint64_t seed);

}  // namespace hsmc::core
