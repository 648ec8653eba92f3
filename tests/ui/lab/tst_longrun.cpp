// SPDX-License-Identifier: MIT
// A soak test of the whole lab window (offscreen): one simulated hour of the paper's Pendubot at
// "as fast as possible" with the plots, animations and metrics live, then a switch to 1×.
//
// Asserts: the run reaches t = 3600 s without stopping and without dropping a sample; resident
// memory (VmRSS) at the end is less than 10 MB above its value after the first simulated minute
// (the plot buffers and metrics are bounded); after switching to 1× the run goes on, paced, and
// still drops nothing. How closely 1× follows the wall clock is timing, so it is measured by
// hsmc-bench (BM_RealTimeFactor), not asserted here. Label "soak": ctest -L soak. The hour takes
// ~20–40 s in Release.
#include "LabWindow.h"
#include "PlotPanel.h"
#include "TraceBuffer.h"

#include <QAction>
#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QtTest>

using namespace hsmc;
using hsmc::ui::LabWindow;

namespace {

constexpr double kHour = 3600.0;  // s of simulated time
constexpr double kWarmUp = 60.0;  // s: RSS baseline after the first simulated minute
constexpr double kMaxGrowthMb = 10.0;

// Under ASan, freed blocks sit in its quarantine (256 MB by default) and every allocation gets
// shadow memory, so RSS measures the sanitizer, not the lab: there LSan checks for leaks instead.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kRssMeaningful = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kRssMeaningful = false;
#else
constexpr bool kRssMeaningful = true;
#endif
#else
constexpr bool kRssMeaningful = true;
#endif

// Resident set size of this process, MB (Linux /proc; -1 when unavailable).
double residentMb()
{
    // /proc files report size 0, so read them whole rather than testing atEnd().
    QFile f(QStringLiteral("/proc/self/status"));
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return -1.0;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmRSS:")) return line.mid(6).simplified().split(' ').value(0).toDouble() / 1024.0;
    return -1.0;
}

}  // namespace

class TestLongRun : public QObject {
    Q_OBJECT
private slots:
    void oneHourAtFullSpeedThenRealTime();
};

void TestLongRun::oneHourAtFullSpeedThenRealTime()
{
    LabWindow w(core::Scenario::paper("pendubot"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy stopped(w.bridge(), &ui::SimulationBridge::stopped);
    QAction* duration = w.action(QStringLiteral("actionDuration"));
    QVERIFY(duration);
    if (duration->isChecked()) duration->trigger();  // run until paused, not to the paper's 5 s
    QVERIFY(!duration->isChecked());
    w.setRate(0.0);
    w.run();

    const auto& trace = w.plots()->buffer(0);
    const auto stopMessage = [&] {
        return stopped.isEmpty() ? QByteArray("running") : stopped.first().first().toString().toUtf8();
    };
    QElapsedTimer wall;
    wall.start();
    QTRY_VERIFY2_WITH_TIMEOUT(trace.lastTime() >= kWarmUp || !stopped.isEmpty(), stopMessage().constData(), 120000);
    QVERIFY2(stopped.isEmpty(), stopMessage().constData());
    const double baseline = residentMb();
    qInfo("t = %.1f s (bridge %.1f s) after %.1f s wall; RSS %.1f MB", trace.lastTime(), w.bridge()->status().simTime,
          static_cast<double>(wall.elapsed()) / 1000.0, baseline);
    QVERIFY(baseline > 0.0);
    const double warmUpMs = static_cast<double>(wall.elapsed());

    QTRY_VERIFY2_WITH_TIMEOUT(trace.lastTime() >= kHour || !stopped.isEmpty(), stopMessage().constData(), 1400000);
    QVERIFY2(stopped.isEmpty(), stopMessage().constData());
    const double end = residentMb();
    const double hourMs = static_cast<double>(wall.elapsed());
    qInfo(
        "one simulated hour in %.1f s wall (%.0fx real time; first minute %.1f s); RSS %.1f MB after 1 min, "
        "%.1f MB after 1 h; mean frame %.2f ms",
        hourMs / 1000.0, kHour / (hourMs / 1000.0), warmUpMs / 1000.0, baseline, end, w.meanFrameMs());
    if (!kRssMeaningful) qInfo("AddressSanitizer build: the RSS bound is not checked");
    QVERIFY2(
        !kRssMeaningful || end - baseline < kMaxGrowthMb,
        qPrintable(QStringLiteral("RSS grew by %1 MB (from %2 to %3)").arg(end - baseline).arg(baseline).arg(end)));
    QCOMPARE(w.bridge()->status().dropped, std::uint64_t{0});
    // Every sample of the hour reached the plot buffers (Ts = 1 ms).
    QVERIFY(trace.totalAdded() >= static_cast<std::size_t>(kHour / 1e-3));

    // Now 1×: the run goes on, paced (the pacer's meter reports a factor once a window is full),
    // and the GUI keeps up with it: nothing dropped. How close to 1 the factor is belongs to
    // hsmc-bench's BM_RealTimeFactor.
    w.setRate(1.0);
    QTRY_VERIFY_WITH_TIMEOUT(w.bridge()->status().rate == 1.0 && w.bridge()->status().realTimeFactor > 0.0, 20000);
    const double t0 = trace.lastTime();
    QTRY_VERIFY_WITH_TIMEOUT(trace.lastTime() > t0 + 0.5, 20000);
    QVERIFY2(stopped.isEmpty(), stopMessage().constData());
    QCOMPARE(w.bridge()->status().dropped, std::uint64_t{0});
    w.pause();
}

QTEST_MAIN(TestLongRun)
#include "tst_longrun.moc"
