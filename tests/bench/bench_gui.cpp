// SPDX-License-Identifier: MIT
// GUI benchmarks (built only with HSMC_BUILD_GUI): the two halves of the lab window's frame timer.
// - BM_DashboardReplot: one full replot of the PlotPanel — cart double inverted pendulum (the most
//   rows: x1, x3, x5, u, surfaces), both columns, a 10 s window of 1 kHz samples, 1200×800 px —
//   painted by the offscreen platform, as one frame after the scales moved.
// - BM_RingDrain: a full sample ring (the bridge's default capacity, 16384 SamplePairs) drained
//   into the plot buffers and the live metrics, as LabWindow::onFrame does.
// The QApplication is created lazily on the offscreen platform, so the core cases need no display.
#include "BenchCommon.h"
#include "BenchGui.h"

#include "MetricsTable.h"
#include "PlotPanel.h"
#include "SimulationBridge.h"
#include "sim/Scenario.h"

#include <QApplication>
#include <QCoreApplication>
#include <QtGlobal>

#include <boost/lockfree/spsc_queue.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <span>
#include <vector>

QApplication& hsmc::bench::guiApp()
{
    static int argc = 1;
    static char name[] = "hsmc-bench";
    static char* argv[] = {name, nullptr};
    // Never destroyed: a QApplication torn down among the static destructors after main() crashes.
    static QApplication* instance = [] {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        // The offscreen platform warns once per top-level widget (size hints) and about XDG_RUNTIME_DIR;
        // the output should stay one table.
        static const QtMessageHandler previous = qInstallMessageHandler(nullptr);
        qInstallMessageHandler([](QtMsgType type, const QMessageLogContext& context, const QString& message) {
            if (message.contains(QLatin1String("propagateSizeHints")) ||
                message.contains(QLatin1String("XDG_RUNTIME_DIR")))
                return;
            if (previous) previous(type, context, message);
        });
        return new QApplication(argc, argv);
    }();
    return *instance;
}

namespace {

using namespace hsmc;

QApplication& app()
{
    return bench::guiApp();
}

// Samples of a real side-by-side run, so the curves have the shapes (and the chattering) the
// painter meets in the lab.
std::vector<ui::SamplePair> recordRun(const char* plantId, double seconds)
{
    core::Scenario s = core::Scenario::paper(plantId, 0.01);
    s.duration = seconds;
    core::Simulator sim = core::makeSimulator(s);
    std::vector<ui::SamplePair> out;
    out.reserve(static_cast<std::size_t>(seconds / s.sim.ts) + 2);
    sim.run(s.duration, [&](std::uint64_t, std::span<const core::Sample> rows) {
        out.push_back(ui::SamplePair{{rows[0], rows[1]}});
    });
    return out;
}

void BM_DashboardReplot(benchmark::State& st, const char* plantId)
{
    app();
    const core::Scenario s = core::Scenario::paper(plantId, 0.01);
    ui::PlotPanel panel;
    panel.setPlant(core::makePlant(plantId), s.sim.ts);
    panel.setWindow(10.0);
    panel.setOverlay(false);
    panel.resize(1200, 800);
    panel.show();
    for (const ui::SamplePair& p : recordRun(plantId, 10.0))
        for (int lane = 0; lane < 2; ++lane) panel.append(lane, p.lane[lane]);
    panel.refresh();
    QCoreApplication::processEvents();  // first paint, layout settled
    for (auto _ : st) {
        panel.resetZoom();  // marks the panel dirty: the next refresh() replots every plot
        panel.refresh();
        // replot() only schedules the repaint: the paint itself happens here, as in the event loop.
        QCoreApplication::processEvents();
    }
    st.counters["rows"] = panel.rowCount();
    st.counters["points"] = static_cast<double>(2 * panel.buffer(0).recentSize() * 8);
}

void BM_RingDrain(benchmark::State& st, const char* plantId)
{
    app();
    constexpr std::size_t kCapacity = 16384;  // SimulationBridge's default ring
    const core::Scenario s = core::Scenario::paper(plantId, 0.01);
    const auto plant = core::makePlant(plantId);
    const std::vector<ui::SamplePair> run = recordRun(plantId, kCapacity * s.sim.ts);
    ui::PlotPanel panel;
    panel.setPlant(plant, s.sim.ts);
    panel.setWindow(10.0);
    ui::MetricsTable metrics;
    metrics.setPlant(plant, s.sim.ts);
    boost::lockfree::spsc_queue<ui::SamplePair> ring(kCapacity);
    for (auto _ : st) {
        st.PauseTiming();
        panel.clear();
        metrics.clear();
        for (std::size_t i = 0; i < kCapacity && i < run.size(); ++i) ring.push(run[i]);
        st.ResumeTiming();
        const std::size_t n = ring.consume_all([&](const ui::SamplePair& p) {
            for (int lane = 0; lane < 2; ++lane) {
                panel.append(lane, p.lane[lane]);
                metrics.add(lane, p.lane[lane]);
            }
        });
        benchmark::DoNotOptimize(n);
    }
    st.counters["sim_s"] = static_cast<double>(std::min(kCapacity, run.size())) * s.sim.ts;
}

}  // namespace

// clang-format off
BENCHMARK_CAPTURE(BM_DashboardReplot, cart-double-pendulum, "cart-double-pendulum")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RingDrain, cart-double-pendulum, "cart-double-pendulum")->Unit(benchmark::kMillisecond);
// clang-format on
