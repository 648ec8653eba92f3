// SPDX-License-Identifier: MIT
// The Robustness window's responsiveness (built only with HSMC_BUILD_GUI): the real LabWindow with
// its live simulation running at 1×, and its RobustnessWindow, on the offscreen platform, running
// the 64 × 64 gains study of the Pendubot (c1 ∈ [4.5, 7] × k ∈ [1, 8], each cell its own seed).
// - first-coarse-16x16: from Run to the paint that has the stride-4 subgrid's own results (the
//   first 256 cells of core::coarseToFine) on all three maps: how long a user waits for the first
//   whole coarse picture. The time is wall time (manual), the event loop turning meanwhile.
// - input-latency: while the study runs, another thread posts an event to the GUI thread every
//   37 ms; the delay until it runs is what a key press or a click waits for. Printed as
//   median / p99 / max per repetition; the case's time is the length of the measurement.
#include "BenchCommon.h"
#include "BenchGui.h"

#include "LabWindow.h"
#include "RobustnessMaps.h"
#include "RobustnessWindow.h"
#include "StudyJob.h"
#include "study/StudyMapPlot.h"

#include <qwt_plot_canvas.h>

#include <QCoreApplication>
#include <QEvent>
#include <QEventLoop>
#include <QTimer>

#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <thread>
#include <vector>

namespace {

using namespace hsmc;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kSide = 64;
constexpr std::size_t kCoarseStride = 4;  // the 16 × 16 subgrid

core::StudySpec gainsStudy(const core::Scenario& base)
{
    core::StudySpec s;
    s.name = "bench-gains-64x64";
    s.base = base;
    s.form = core::StudyForm::Grid;
    s.axes = {{"c1", 4.5, 7.0, static_cast<int>(kSide), core::Spacing::Linear},
              {"k", 1.0, 8.0, static_cast<int>(kSide), core::Spacing::Linear}};
    s.perCellSeed = true;
    return s;
}

// What map `lane` (-1: the difference) must draw for a cell once its own result is in.
double expected(const core::CellResult& c, int lane, core::StudyMetric metric)
{
    auto of = [&](std::size_t l) { return core::metricValue(c.lanes.at(l), metric); };
    return lane < 0 ? of(1) - of(0) : of(static_cast<std::size_t>(lane));
}

// CPU time of the calling thread, s: how much of a core the GUI thread used.
double threadCpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

bool same(double a, double b)
{
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

// Lets the canvases' paint events through first, then reports which map has just painted.
class PaintWatch : public QObject {
public:
    std::array<QObject*, 3> canvases{};
    std::function<void(std::size_t)> painted;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (event->type() != QEvent::Paint) return false;
        for (std::size_t i = 0; i < canvases.size(); ++i) {
            if (watched != canvases[i]) continue;
            watched->event(event);  // the paint itself, so the time stamp is after it
            painted(i);
            return true;
        }
        return false;
    }
};

// The lab running live with its Robustness window open on the gains study, ready to run.
struct Lab {
    ui::LabWindow window{core::Scenario::paper("pendubot")};
    ui::RobustnessWindow* study = nullptr;
    core::StudyMetric metric = core::StudyMetric::SettlingTime;

    Lab()
    {
        window.show();
        window.run();
        study = window.showRobustness();
        study->setStudy(gainsStudy(window.bridge()->scenario()), metric);
        QCoreApplication::processEvents();  // both windows laid out and painted once
    }
};

void BM_FirstCoarse(benchmark::State& st)
{
    bench::guiApp();
    for (auto _ : st) {
        Lab lab;
        std::vector<std::size_t> coarse;
        for (std::size_t iy = 0; iy < kSide; iy += kCoarseStride)
            for (std::size_t ix = 0; ix < kSide; ix += kCoarseStride) coarse.push_back(iy * kSide + ix);
        std::map<std::size_t, core::CellResult> got;
        Clock::time_point arrived{};  // when the last coarse cell reached the GUI thread
        int batches = 0;
        QObject::connect(lab.study->job(), &ui::StudyJob::results, lab.study,
                         [&](const std::vector<core::CellResult>& batch) {
                             ++batches;
                             for (const auto& c : batch) got[c.index] = c;
                             if (arrived == Clock::time_point{} &&
                                 std::all_of(coarse.begin(), coarse.end(), [&](std::size_t i) { return got.count(i); }))
                                 arrived = Clock::now();
                         });

        QEventLoop loop;
        std::array<bool, 3> shown{};
        Clock::time_point end{};
        PaintWatch watch;
        watch.painted = [&](std::size_t i) {
            if (shown[i]) return;
            const ui::StudyMapPlot* map = lab.study->maps()->maps()[i];
            for (std::size_t index : coarse) {
                const auto it = got.find(index);
                if (it == got.end() || !same(map->shownValue(index), expected(it->second, map->lane(), lab.metric)))
                    return;
            }
            shown[i] = true;
            if (std::all_of(shown.begin(), shown.end(), [](bool b) { return b; })) {
                end = Clock::now();
                loop.quit();
            }
        };
        QTimer::singleShot(300000, &loop, &QEventLoop::quit);  // a bound, so a broken hook cannot hang the bench

        const Clock::time_point start = Clock::now();
        const double cpu0 = threadCpuSeconds();
        if (!lab.study->runStudy()) {
            st.SkipWithError("the study was refused");
            break;
        }
        for (std::size_t i = 0; i < 3; ++i) {
            watch.canvases[i] = lab.study->maps()->maps()[i]->canvas();
            watch.canvases[i]->installEventFilter(&watch);
        }
        loop.exec();
        for (QObject* c : watch.canvases) c->removeEventFilter(&watch);
        if (end == Clock::time_point{}) {
            st.SkipWithError("the coarse maps were not all painted within 300 s");
            break;
        }
        const double cpu = threadCpuSeconds() - cpu0;
        const double wall = std::chrono::duration<double>(end - start).count();
        std::printf(
            "  first coarse map: %.3f s (all 256 coarse cells in at %.3f s; %zu cells in %d batches; "
            "GUI thread busy %.0f %%)\n",
            wall, std::chrono::duration<double>(arrived - start).count(), got.size(), batches, 100.0 * cpu / wall);
        st.SetIterationTime(wall);
        lab.study->cancel();
    }
}

// The floor under first-coarse: the same 256 cells, first in core::coarseToFine, run by the study
// runner on `threads` workers (0: every core, as the window runs a study's first sixteenth; 1: one,
// as it did before), no GUI, no live lab. On a loaded machine the two differ only as much as the
// second core is free.
void BM_CoarseCellsOnly(benchmark::State& st, int threads)
{
    const core::StudySpec spec = gainsStudy(core::Scenario::paper("pendubot"));
    std::vector<std::size_t> order = core::coarseToFine(spec);
    order.resize((kSide / kCoarseStride) * (kSide / kCoarseStride));
    core::StudyRunOptions options;
    options.threads = threads;
    for (auto _ : st) {
        const auto start = Clock::now();
        const std::vector<core::CellResult> r = core::runCells(spec, order, options);
        benchmark::DoNotOptimize(r.data());
        st.SetIterationTime(std::chrono::duration<double>(Clock::now() - start).count());
    }
}

// Receives the pings on the GUI thread and keeps their delays.
class LatencyProbe : public QObject {
public:
    static inline const QEvent::Type kPing = static_cast<QEvent::Type>(QEvent::registerEventType());
    struct Ping : QEvent {
        explicit Ping(Clock::time_point at) : QEvent(kPing), sent(at) {}
        Clock::time_point sent;
    };
    std::vector<double> delaysMs;
    Clock::time_point worstAt{};  // when the longest-waiting ping was sent

    bool event(QEvent* e) override
    {
        if (e->type() != kPing) return QObject::event(e);
        const Clock::time_point sent = static_cast<Ping*>(e)->sent;
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - sent).count();
        if (delaysMs.empty() || ms > *std::max_element(delaysMs.begin(), delaysMs.end())) worstAt = sent;
        delaysMs.push_back(ms);
        return true;
    }
};

double quantile(std::vector<double> v, double q)
{
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(std::min(q * static_cast<double>(v.size()), static_cast<double>(v.size() - 1)))];
}

// withStudy false: the same, the lab alone (its live simulation, the window open and idle), as
// the machine's own baseline in the same run.
void BM_InputLatency(benchmark::State& st, bool withStudy)
{
    bench::guiApp();
    constexpr auto kWindow = std::chrono::seconds(12);
    constexpr auto kPeriod = std::chrono::milliseconds(37);
    for (auto _ : st) {
        Lab lab;
        LatencyProbe probe;
        QEventLoop loop;
        if (withStudy) QObject::connect(lab.study, &ui::RobustnessWindow::studyFinished, &loop, &QEventLoop::quit);
        QTimer::singleShot(kWindow, &loop, &QEventLoop::quit);
        const Clock::time_point start = Clock::now();
        const double cpu0 = threadCpuSeconds();
        if (withStudy && !lab.study->runStudy()) {
            st.SkipWithError("the study was refused");
            break;
        }
        std::atomic<bool> stop{false};
        std::thread poster([&] {
            for (Clock::time_point next = Clock::now(); !stop; next += kPeriod) {
                std::this_thread::sleep_until(next);
                QCoreApplication::postEvent(&probe, new LatencyProbe::Ping(Clock::now()));
            }
        });
        loop.exec();
        const Clock::time_point end = Clock::now();
        const double wall = std::chrono::duration<double>(end - start).count();
        const double cpu = threadCpuSeconds() - cpu0;
        stop = true;
        poster.join();
        const std::size_t done = lab.study->job()->done();
        lab.study->cancel();
        QCoreApplication::processEvents();  // the last pings in flight
        if (probe.delaysMs.empty()) {
            st.SkipWithError("no ping arrived");
            break;
        }
        const double median = quantile(probe.delaysMs, 0.5), p99 = quantile(probe.delaysMs, 0.99);
        const double worst = *std::max_element(probe.delaysMs.begin(), probe.delaysMs.end());
        std::printf(
            "  input latency%s: median %.2f / p99 %.2f / max %.2f ms (%zu pings, "
            "%zu cells done in %.1f s; the worst sent at t = %.2f s; GUI thread busy %.0f %%)\n",
            withStudy ? " while the study runs" : ", the lab alone", median, p99, worst, probe.delaysMs.size(), done,
            wall, std::chrono::duration<double>(probe.worstAt - start).count(), 100.0 * cpu / wall);
        st.counters["median_ms"] = median;
        st.counters["p99_ms"] = p99;
        st.counters["max_ms"] = worst;
        st.SetIterationTime(wall);
    }
}

}  // namespace

BENCHMARK(BM_FirstCoarse)
    ->Name("BM_Robustness/pendubot/first-coarse-16x16")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_CoarseCellsOnly, all, 0)
    ->Name("BM_Robustness/pendubot/coarse-16x16-cells-only")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_CoarseCellsOnly, one, 1)
    ->Name("BM_Robustness/pendubot/coarse-16x16-cells-only-1-worker")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_InputLatency, lab, false)
    ->Name("BM_Robustness/pendubot/input-latency-lab-only")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_InputLatency, study, true)
    ->Name("BM_Robustness/pendubot/input-latency")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseManualTime();
