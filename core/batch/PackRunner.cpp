// SPDX-License-Identifier: MIT
#include "batch/PackRunner.h"

#include "control/SlidingModeController.h"
#include "metrics/MetricsAccumulator.h"
#include "model/Format.h"
#include "plants/Pendubot.h"
#include "sim/Disturbance.h"
#include "sim/StopText.h"

#include <array>
#include <cmath>
#include <exception>

namespace hsmc::core::detail {

namespace {
constexpr std::uint64_t kCancelPoll = 1024;  // as runAndMeasure: samples between two looks at cancel
constexpr int kStates = 4;                   // the Pendubot's 2n
constexpr int kSubsystems = 2;

// runAndMeasure's lane selection: bit i of the mask selects lane i; lanes past 32 always run.
bool selected(std::uint32_t lanes, std::size_t i)
{
    return !(i < 32 && !(lanes & (1u << i)));
}

// A limit of the envelope as the simulator checks it (Simulator::Limit): its non-zero weights only,
// summed in the same order.
struct Limit {
    double bound = 0.0;
    int terms = 0;
    std::array<int, kMaxStates> index{};
    std::array<double, kMaxStates> weight{};
    const EnvelopeLimit* source = nullptr;
};
}  // namespace

bool packable(const Scenario& s, std::uint32_t lanes)
{
    if (s.plant != "pendubot" || !s.truePlant.ideal() || s.sim.integrator != Integrator::Rk4) return false;
    int count = 0;
    for (std::size_t i = 0; i < s.lanes.size(); ++i) {
        if (!selected(lanes, i)) continue;
        if (s.lanes[i].controller != "hrsmc" && s.lanes[i].controller != "hrfsmc") return false;
        ++count;
    }
    if (count == 0 || count > kPackSlots) return false;
    return !validate(s).has_value();
}

struct PackRunner::Run {
    std::size_t item = 0;
    std::shared_ptr<const Plant> plant;
    std::vector<std::unique_ptr<SlidingModeController>> controllers;
    std::vector<int> slot;  // pack slot of each lane
    std::vector<State> x;
    std::vector<ControllerMemory> memory;
    std::vector<MetricsAccumulator> acc;
    std::vector<Sample> rows;
    std::vector<Limit> limits;
    Disturbance disturbance;
    SimulationConfig config;
    double duration = 0.0;
    std::uint64_t steps = 0;  // t_k = 0 + steps·Ts (no Ts edit without events)
    RunResult result;
    bool cancelled = false;
};

PackRunner::PackRunner(StepFn stepFn, std::uint32_t lanes, const std::atomic<bool>* cancel,
                       const BatchObserver* observer)
    : step_(stepFn), lanes_(lanes), cancel_(cancel), observer_(observer)
{
}

PackRunner::~PackRunner() = default;

int PackRunner::freeSlots() const
{
    int free = 0;
    for (bool a : pack_.active) free += a ? 0 : 1;
    return free;
}

int PackRunner::lanesOf(const Scenario& s) const
{
    int count = 0;
    for (std::size_t i = 0; i < s.lanes.size(); ++i) count += selected(lanes_, i) ? 1 : 0;
    return count;
}

bool PackRunner::start(std::size_t item, const Scenario& s)
{
    auto r = std::make_unique<Run>();
    try {
        r->plant = makePlant(s.plant, s.plantParams);
        const auto* pendubot = dynamic_cast<const Pendubot*>(r->plant.get());
        if (!pendubot || r->plant->states() != kStates) return false;
        for (int j = 0; j < kMaxStates; ++j)
            if (!std::isfinite(s.x0[j]) || (j >= kStates && s.x0[j] != 0.0)) return false;
        for (std::size_t i = 0; i < s.lanes.size(); ++i) {
            if (!selected(lanes_, i)) continue;
            auto c = makeController(s.lanes[i].controller, s.lanes[i].params, *r->plant);
            if (c->memorySize() != 0 || c->params().n != kSubsystems) return false;
            r->controllers.push_back(std::move(c));
        }
        if (r->controllers.empty() || static_cast<int>(r->controllers.size()) > freeSlots()) return false;
        r->item = item;
        r->config = s.sim;
        r->duration = s.duration;
        r->disturbance.reseed(s.sim.seed);
        const std::size_t lanes = r->controllers.size();
        r->x.assign(lanes, s.x0);
        r->memory.assign(lanes, ControllerMemory{});
        r->acc.assign(lanes, MetricsAccumulator(kStates, s.sim.ts));
        r->rows.resize(lanes);
        for (const EnvelopeLimit& e : r->plant->envelope()) {
            Limit l;
            for (int j = 0; j < kStates; ++j) {
                if (e.weights[j] == 0.0) continue;
                l.index[l.terms] = j;
                l.weight[l.terms] = e.weights[j];
                ++l.terms;
            }
            l.bound = e.kind == EnvelopeKind::Angle ? s.sim.angleLimit : s.sim.trackLimit;
            l.source = &e;
            r->limits.push_back(l);
        }
        const auto& p = pendubot->params();
        const double h = s.sim.ts / s.sim.substeps;  // as Simulator::integrate
        for (int k = 0; k < kPackSlots && r->slot.size() < lanes; ++k) {
            if (pack_.active[k]) continue;
            r->slot.push_back(k);
            pack_.theta[0][k] = p.theta1;
            pack_.theta[1][k] = p.theta2;
            pack_.theta[2][k] = p.theta3;
            pack_.theta[3][k] = p.theta4;
            pack_.theta[4][k] = p.theta5;
            pack_.g[k] = p.g;
            pack_.h[k] = h;
            pack_.substeps[k] = s.sim.substeps;
        }
    } catch (const std::exception&) {
        return false;  // the scalar path reports it as runAndMeasure would
    }
    for (int k : r->slot) pack_.active[k] = true;
    runs_.push_back(std::move(r));
    return true;
}

bool PackRunner::prepare(Run& r)
{
    const SimulationConfig& cfg = r.config;
    // Simulator::run's end: the last row is the one at t = duration.
    const double t = 0.0 + static_cast<double>(r.steps) * cfg.ts;
    if (t > r.duration + 0.5 * cfg.ts) return false;
    const std::size_t lanes = r.controllers.size();
    RunResult& res = r.result;

    // Step 2: every lane's x(t_k) inside the divergence box and the envelope (firstOutside).
    for (std::size_t lane = 0; lane < lanes; ++lane) {
        const State& x = r.x[lane];
        const std::string_view who = r.controllers[lane]->displayName();
        for (int j = 0; j < kStates; ++j) {
            if (!(std::abs(x[j]) <= cfg.divergenceLimit)) {
                res.status = RunStatus::Diverged;
                res.message = divergedText(who, t, j, x[j], cfg.divergenceLimit);
                return false;
            }
        }
        for (const Limit& l : r.limits) {
            double q = 0.0;
            for (int i = 0; i < l.terms; ++i) q += l.weight[i] * x[l.index[i]];
            if (std::abs(q) > l.bound) {
                res.status = RunStatus::Fell;
                res.message = fellText(who, t, *l.source, x, kStates, cfg.angleLimit, cfg.trackLimit);
                return false;
            }
        }
    }

    // Steps 3–4: the disturbance once for all lanes, each lane's law.
    const SubVec d = r.disturbance.next(kSubsystems, cfg.amplitude, cfg.disturbance);
    for (std::size_t lane = 0; lane < lanes; ++lane) {
        const State& x = r.x[lane];
        const SlidingModeController& law = *r.controllers[lane];
        const Dynamics fb = r.plant->dynamics(x);
        const ControlOutput c = law.step(x, fb, r.memory[lane], cfg.ts);
        if (c.singular || !std::isfinite(c.u)) {
            res.status = c.singular ? RunStatus::Singular : RunStatus::Diverged;
            res.message = c.singular ? singularText(law.displayName(), t, c.denominator, law.params().singularThreshold)
                                     : nonFiniteText(law.displayName(), t);
            return false;
        }
        Sample& row = r.rows[lane];
        row.t = t;
        row.x = x;
        row.control = c;
        row.d = d;
        row.seen = x;
        row.uApplied = c.u;
        double missed = 0.0;  // the model is exact: it misses d alone
        for (int i = 0; i < kSubsystems; ++i) missed += c.surfaces.alpha[i] * d[i];
        row.effectiveMismatch = missed;
        const int k = r.slot[lane];
        for (int j = 0; j < kStates; ++j) pack_.x[j][k] = x[j];
        pack_.u[k] = c.u;
        for (int i = 0; i < kSubsystems; ++i) {
            pack_.d[i][k] = d[i];
            pack_.f[i][k] = fb.f[i];
            pack_.b[i][k] = fb.b[i];
        }
    }

    // Step 5: publish, as runAndMeasure's sink takes it.
    for (std::size_t lane = 0; lane < lanes; ++lane) r.acc[lane].add(r.rows[lane]);
    if (observer_ && *observer_) (*observer_)(r.item, r.steps, std::span<const Sample>(r.rows));
    res.tEnd = t;
    ++res.samples;
    if (cancel_ && res.samples % kCancelPoll == 0 && cancel_->load(std::memory_order_relaxed)) {
        r.cancelled = true;
        res.status = RunStatus::Cancelled;
        res.message = std::string("cancelled at t = ") + num(res.tEnd) + " s";
        return false;
    }
    return true;
}

void PackRunner::finish(Run& r, std::vector<std::pair<std::size_t, RunResult>>& done)
{
    RunResult& res = r.result;
    if (res.status != RunStatus::Running)
        for (auto& a : r.acc) a.markStopped();
    res.lanes.reserve(r.acc.size());
    for (const auto& a : r.acc) res.lanes.push_back(a.result());
    for (int k : r.slot) pack_.active[k] = false;
    done.emplace_back(r.item, std::move(res));
}

void PackRunner::step(std::vector<std::pair<std::size_t, RunResult>>& done)
{
    // The scalar part of every run; a run that ended leaves, its slots go idle for this sample.
    for (std::size_t i = 0; i < runs_.size();) {
        if (prepare(*runs_[i])) {
            ++i;
            continue;
        }
        finish(*runs_[i], done);
        runs_.erase(runs_.begin() + static_cast<std::ptrdiff_t>(i));
    }
    if (runs_.empty()) return;
    step_(pack_);  // step 6 for every lane of every run at once
    for (auto& r : runs_) {
        for (std::size_t lane = 0; lane < r->x.size(); ++lane) {
            const int k = r->slot[lane];
            for (int j = 0; j < kStates; ++j) r->x[lane][j] = pack_.x[j][k];
        }
        ++r->steps;
    }
}

}  // namespace hsmc::core::detail
