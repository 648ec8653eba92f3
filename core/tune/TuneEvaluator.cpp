// SPDX-License-Identifier: MIT
#include "tune/TuneEvaluator.h"

#include "batch/Batch.h"
#include "plants/Plant.h"

namespace hsmc::core {

TuneEvaluator::TuneEvaluator(Scenario base, CostSpec cost, const StudySpec* draws, int threads,
                             const std::atomic<bool>* cancel)
    : base_(std::move(base)), cost_(std::move(cost)), threads_(threads), cancel_(cancel)
{
    if (!draws) {
        scenarios_.push_back(base_);
        refused_.emplace_back();
        return;
    }
    for (std::size_t d = 0; d < cellCount(*draws); ++d) {
        CellScenario cs = cellScenario(*draws, d);
        refused_.push_back(cs.refused.value_or(std::string()));
        scenarios_.push_back(std::move(cs.scenario));
    }
}

std::vector<CandidateCost> TuneEvaluator::evaluate(std::span<const ControllerParams> candidates) const
{
    std::vector<std::vector<ControllerParams>> each;
    each.reserve(candidates.size());
    for (const ControllerParams& p : candidates) each.push_back({p});
    return evaluateLanes(each);
}

std::vector<CandidateCost> TuneEvaluator::evaluateLanes(std::span<const std::vector<ControllerParams>> candidates) const
{
    if (cancel_ && cancel_->load()) throw TuneCancelled{};
    const std::size_t draws = scenarios_.size();
    const std::size_t lanes = base_.lanes.size();
    // Item order: candidate, lane, draw — a lane's draws side by side in the results.
    std::vector<Scenario> items;
    items.reserve(candidates.size() * lanes * draws);
    for (const std::vector<ControllerParams>& c : candidates)
        for (std::size_t l = 0; l < lanes; ++l)
            for (const Scenario& s : scenarios_) {
                items.push_back(s);
                items.back().lanes = {s.lanes[l]};
                items.back().lanes[0].params = c.at(l);
            }
    BatchOptions options;
    options.threads = threads_;
    options.cancel = cancel_;
    std::vector<RunResult> results = runBatch(items, options);
    for (const RunResult& r : results)
        if (r.status == RunStatus::Cancelled) throw TuneCancelled{};
    std::vector<CandidateCost> out;
    out.reserve(candidates.size());
    for (std::size_t c = 0; c < candidates.size(); ++c) {
        std::vector<CandidateCost> perLane;
        for (std::size_t l = 0; l < lanes; ++l) {
            std::span<RunResult> runs(results.data() + (c * lanes + l) * draws, draws);
            for (std::size_t d = 0; d < draws; ++d)
                if (!refused_[d].empty()) {
                    runs[d] = RunResult{};
                    runs[d].status = RunStatus::Refused;
                    runs[d].message = refused_[d];
                }
            perLane.push_back(candidateCost(runs, cost_, base_.duration));
        }
        out.push_back(combineLanes(std::move(perLane)));
    }
    return out;
}

std::vector<RandomVariable> defaultDraws(const Scenario& base)
{
    const auto plant = makePlant(base.plant, base.plantParams);
    std::vector<RandomVariable> out;
    for (const PlantParameter& p : plant->parameters())
        if (p.name != "g")  // gravity is known; the model's error is in the masses and lengths
            out.push_back({"err." + p.name, DistributionKind::Uniform, -0.1, 0.1});
    return out;
}

StudySpec drawStudy(const Scenario& base, std::vector<RandomVariable> random, std::size_t runs, std::uint64_t seed)
{
    StudySpec s;
    s.name = "tuning draws";
    s.base = base;
    s.form = StudyForm::MonteCarlo;
    s.random = std::move(random);
    s.runs = runs;
    s.seed = seed;
    s.perCellSeed = true;
    return s;
}

std::uint64_t heldOutSeed(std::uint64_t seed)
{
    // Any fixed map away from the identity will do (the study mixes the seed again); it stays
    // below 2^53 so that a study file, whose numbers are JSON doubles, holds it exactly. Below
    // 2^53 it flips bits of the seed itself; above, the result is below 2^53: never the seed.
    constexpr std::uint64_t kExact = (std::uint64_t{1} << 53) - 1;
    return (seed ^ 0x5bd1e9955bd1e995ULL) & kExact;
}

}  // namespace hsmc::core
