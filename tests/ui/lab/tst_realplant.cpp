// SPDX-License-Identifier: MIT
// The lab's real plant (RealPlant, TruePlantPanel) end to end on the offscreen platform, against
// facts from outside the code:
// - a true-plant error typed into its field is an edit event of the run: the CLI, given the saved
//   preset, replays the lab's rows bit for bit, and the same preset without the event gives the
//   same rows only up to the edit's sample (causality: the error acts from its sample on);
// - Ideal → Realistic puts the plant's documented realistic preset in place (its file's
//   "true_plant"), marked on both columns of plots; Undo gives back the ideal plant exactly;
// - the true c_i0 badge is the slope bound of the erred parameters, worked from the Pendubot's
//   closed form c10 = g·|θ3θ5 − θ2θ4| / (θ1θ2 − θ3²), c20 = g·|θ5(θ1 + θ3) − θ4(θ2 + θ3)| / (θ1θ2 − θ3²);
// - a negative lag is refused with a message, and nothing changes.
#include "LabDriving.h"
#include "LabWindow.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"
#include "PlotPanel.h"
#include "RealPlant.h"
#include "TruePlantPanel.h"

#include "CliRun.h"
#include "EditHistory.h"
#include "LabTuning.h"
#include "io/Preset.h"
#include "io/TraceExport.h"
#include "sim/EventEdits.h"

#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QSlider>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

using namespace hsmc;
using hsmc::ui::LabWindow;

namespace {

// The data rows of a CSV (no comments, no header), the lab's "controller" column dropped for lane.
QList<QByteArray> dataRows(const QByteArray& csv, const QByteArray& lane = {})
{
    QList<QByteArray> rows;
    bool header = true;
    for (const QByteArray& line : csv.split('\n')) {
        if (line.isEmpty() || line.startsWith('#')) continue;
        if (std::exchange(header, false)) continue;
        if (lane.isEmpty())
            rows << line;
        else if (line.startsWith(lane + ','))
            rows << line.mid(lane.size() + 1);
    }
    return rows;
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TestRealPlant : public QObject {
    Q_OBJECT

    static void show(LabWindow& w)
    {
        w.resize(1366, 768);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void anErrorEditIsAnEventTheCliReplays()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        w.setRate(0.0);
        w.run();
        QTRY_VERIFY_WITH_TIMEOUT(w.bridge()->status().simTime > 0.2, 15000);
        ui::ParameterSlider* err = w.realPlant()->panel()->control(QStringLiteral("err.theta2"));
        QVERIFY(err);
        test::typeInto(err->spinBox(), QStringLiteral("10"));
        QTRY_VERIFY_WITH_TIMEOUT(w.bridge()->scenario().truePlant.error.count("theta2") == 1, 5000);
        QCOMPARE(w.bridge()->scenario().truePlant.error.at("theta2"), 0.1);
        const double editedAt = w.bridge()->status().simTime;
        QTRY_VERIFY_WITH_TIMEOUT(w.bridge()->status().simTime > editedAt + 0.3, 15000);
        w.pause();
        QTRY_VERIFY(!w.bridge()->status().running);
        QTest::qWait(100);  // the last frame drained into the recording
        QCOMPARE(w.bridge()->status().dropped, std::uint64_t{0});

        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("run.csv"));
        QVERIFY(w.exportRunCsv(csv));
        const io::PresetResult run = io::presetFromCsvComments(csv);
        QVERIFY2(run.ok(), qPrintable(run.error));
        // The edit as the event log has it: both lanes' plant, from one sample on.
        const core::Event* e = nullptr;
        for (const core::Event& x : run.events.events())
            for (const core::Assignment& a : x.changes)
                if (a.name == "err.theta2") e = &x;
        QVERIFY(e);
        QCOMPARE(e->lanes, 0u);
        QCOMPARE(core::valueOf(run.scenario->truePlant, "err.theta2"), std::string("0"));  // not in the start

        const QList<QByteArray> lab = dataRows(readAll(csv), "HRSMC");
        QVERIFY(lab.size() > static_cast<qsizetype>(e->sample) + 200);
        io::PresetDocument doc{*run.scenario, {}, run.events, {}};
        doc.scenario.duration = doc.scenario.sim.ts * static_cast<double>(lab.size() - 1);
        const QString preset = dir.filePath(QStringLiteral("run.json"));
        QVERIFY(io::savePreset(preset, doc));
        const test::CliResult cli = test::runCli({"run", "--preset", preset, "--controller", "hrsmc", "--csv", "-"});
        QCOMPARE(cli.exitCode, 0);
        const QList<QByteArray> replayed = dataRows(cli.out);
        QCOMPARE(replayed.size(), lab.size());
        for (qsizetype i = 0; i < lab.size(); ++i)
            QVERIFY2(lab[i] == replayed[i],
                     qPrintable(QStringLiteral("row %1: lab %2 | cli %3")
                                    .arg(i)
                                    .arg(QString::fromUtf8(lab[i]), QString::fromUtf8(replayed[i]))));

        // Without the event: the same rows up to the edit's sample, another trajectory after it.
        doc.events.clear();
        QVERIFY(io::savePreset(preset, doc));
        const test::CliResult ideal = test::runCli({"run", "--preset", preset, "--controller", "hrsmc", "--csv", "-"});
        QCOMPARE(ideal.exitCode, 0);
        const QList<QByteArray> base = dataRows(ideal.out);
        const auto k = static_cast<qsizetype>(e->sample);
        for (qsizetype i = 0; i < k; ++i) QVERIFY2(base[i] == lab[i], qPrintable(QString::number(i)));
        QVERIFY(base[k + 1] != lab[k + 1]);
    }

    void idealRealisticUndoIsExact_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::addColumn<QString>("preset");
        QTest::newRow("pendubot") << "pendubot"
                                  << ":/presets/pendubot-realistic-k1-0.01.json";
        QTest::newRow("cart") << "cart-double-pendulum"
                              << ":/presets/cart-double-pendulum-realistic-k1-0.01.json";
    }
    void idealRealisticUndoIsExact()
    {
        QFETCH(QString, plant);
        QFETCH(QString, preset);
        const io::PresetResult documented = io::loadPreset(preset);
        QVERIFY2(documented.ok(), qPrintable(documented.error));
        const core::Scenario start = core::Scenario::paper(plant.toStdString());
        LabWindow w(start);
        show(w);
        const QByteArray before = io::presetToJson(w.bridge()->scenario());
        w.run();
        QTRY_VERIFY_WITH_TIMEOUT(w.bridge()->status().simTime > 0.1, 15000);
        QAction* realistic = w.action(QStringLiteral("actionRealistic"));
        QVERIFY(realistic && realistic->isEnabled() && !realistic->isChecked());
        const int marks = w.plots()->markCount();
        realistic->trigger();
        QVERIFY(w.bridge()->scenario().truePlant == documented.scenario->truePlant);
        QVERIFY(realistic->isChecked());
        // Marked on the plots of both controllers (the plant is every lane's).
        QTRY_VERIFY_WITH_TIMEOUT(w.plots()->markCount(0) > 0 && w.plots()->markCount(1) > 0, 5000);
        QVERIFY(w.plots()->markCount() > marks);
        // And a row of d_eff against D, the bound the law assumes, under the default rows.
        QCOMPARE(w.plots()->rows().back().signalIds, (std::vector<std::string>{"d_eff", "D"}));
        w.action(QStringLiteral("actionUndo"))->trigger();
        QVERIFY(w.bridge()->scenario().truePlant == core::TruePlant{});
        QCOMPARE(io::presetToJson(w.bridge()->scenario()), before);
        QVERIFY(!realistic->isChecked());
        w.action(QStringLiteral("actionRedo"))->trigger();
        QVERIFY(w.bridge()->scenario().truePlant == documented.scenario->truePlant);
        w.pause();
    }

    void theTrueBoundBadgeIsTheErredPlantsBound()
    {
        // The documented realistic Pendubot: θ2, θ3, θ5 +10 % (its preset file), the paper's θ.
        const io::PresetResult r = io::loadPreset(QStringLiteral(":/presets/pendubot-realistic-k1-0.01.json"));
        QVERIFY2(r.ok(), qPrintable(r.error));
        LabWindow w(*r.scenario);
        show(w);
        const double t1 = 0.0308, t2 = 0.0106 * 1.1, t3 = 0.0095 * 1.1, t4 = 0.2086, t5 = 0.063 * 1.1, g = 9.81;
        const double den = t1 * t2 - t3 * t3;
        const double c10 = g * std::abs(t3 * t5 - t2 * t4) / den;
        const double c20 = g * std::abs(t5 * (t1 + t3) - t4 * (t2 + t3)) / den;
        auto* b1 = w.findChild<QLabel*>(QStringLiteral("badge_c1"));
        auto* b2 = w.findChild<QLabel*>(QStringLiteral("badge_c2"));
        QVERIFY(b1 && b2);
        QVERIFY2(b1->text().endsWith(QStringLiteral("true ") + QString::number(c10, 'f', 2)), qPrintable(b1->text()));
        QVERIFY2(b2->text().endsWith(QStringLiteral("true ") + QString::number(c20, 'f', 2)), qPrintable(b2->text()));
        // The model's bound is still there, and the ideal plant shows only it.
        QVERIFY(b1->text().contains(QStringLiteral("= 66.97")));
        w.action(QStringLiteral("actionRealistic"))->trigger();
        QVERIFY(w.bridge()->scenario().truePlant.ideal());
        QVERIFY2(!b1->text().contains(QStringLiteral("true")), qPrintable(b1->text()));
    }

    void aNegativeLagIsRefusedAndNothingChanges()
    {
        LabWindow w(core::Scenario::paper("cart-double-pendulum"));
        show(w);
        const QByteArray before = io::presetToJson(w.bridge()->scenario());
        const int undoable = w.action(QStringLiteral("actionUndo"))->isEnabled();
        core::TruePlant t;
        t.lag = -0.001;
        emit w.realPlant()->panel()->truePlantEdited(t, QStringLiteral("lag"), QStringLiteral("lag τ = -1 ms"));
        auto* error = w.findChild<QLabel*>(QStringLiteral("parameterError"));
        QVERIFY(error && error->isVisibleTo(&w));
        QVERIFY2(error->text().contains(QStringLiteral("lag")), qPrintable(error->text()));
        QCOMPARE(io::presetToJson(w.bridge()->scenario()), before);
        QCOMPARE(static_cast<int>(w.action(QStringLiteral("actionUndo"))->isEnabled()), undoable);
        // The panel's own field cannot go below zero: it shows the held value, 0.
        QCOMPARE(w.realPlant()->panel()->control(QStringLiteral("lag"))->value(), 0.0);
    }

    void aDragIsOneUndoStep()
    {
        // As a gain's: the successive values of one drag are one edit, undone at once.
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        QUndoStack* stack = w.tuning()->history()->stack();
        const int before = stack->count();
        QSlider* s = w.realPlant()->panel()->control(QStringLiteral("u_max"))->slider();
        s->setSliderDown(true);
        for (int step = 1; step <= 5; ++step) s->setSliderPosition(s->value() + 50);
        s->setSliderDown(false);
        QTRY_COMPARE(stack->count(), before + 1);
        QVERIFY(w.bridge()->scenario().truePlant.uMax > 0.0);
        w.action(QStringLiteral("actionUndo"))->trigger();
        QCOMPARE(w.bridge()->scenario().truePlant.uMax, 0.0);
    }

    void delaysSayTheyWaitForTheReset()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        show(w);
        auto* box = w.findChild<QSpinBox*>(QStringLiteral("actuationDelayBox"));
        QVERIFY(box);
        box->setValue(2);
        QCOMPARE(w.bridge()->scenario().truePlant.actuationDelay, 2);
        QVERIFY(w.realPlant()->panel()->pendingNote().contains(QStringLiteral("next reset")));
        w.action(QStringLiteral("actionReset"))->trigger();
        QTRY_VERIFY(w.realPlant()->panel()->pendingNote().isEmpty());
    }

    // Not a check: with HSMC_SCREENSHOT=file.png (and HSMC_SCREENSHOT_SIZE=WxH, default
    // 1366x768), the lab on the realistic Pendubot with the Real plant tab raised (HSMC_SCREENSHOT_TAB=gains:
    // the gains and their badges), in presentation mode with HSMC_SCREENSHOT_PRESENTATION, for people.
    void screenshot()
    {
        const QString path = qEnvironmentVariable("HSMC_SCREENSHOT");
        if (path.isEmpty()) QSKIP("HSMC_SCREENSHOT is not set");
        const QStringList size = qEnvironmentVariable("HSMC_SCREENSHOT_SIZE", QStringLiteral("1366x768")).split('x');
        LabWindow w(core::Scenario::paper("pendubot"));
        w.resize(size.value(0).toInt(), size.value(1).toInt());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.setRate(2.0);
        w.run();
        QTRY_VERIFY_WITH_TIMEOUT(w.bridge()->status().simTime > 1.5, 20000);
        w.action(QStringLiteral("actionRealistic"))->trigger();
        if (qEnvironmentVariable("HSMC_SCREENSHOT_TAB") != QStringLiteral("gains")) w.realPlant()->showTab();
        if (qEnvironmentVariableIsSet("HSMC_SCREENSHOT_PRESENTATION")) {
            w.action(QStringLiteral("actionPresentation"))->trigger();
            QTest::qWait(300);
            w.resize(size.value(0).toInt(), size.value(1).toInt());
            QTest::qWait(300);
        }
        QTRY_VERIFY_WITH_TIMEOUT(w.bridge()->status().simTime > 4.0, 20000);
        w.pause();
        QTest::qWait(200);
        QVERIFY(w.grab().save(path));
    }
};

QTEST_MAIN(TestRealPlant)
#include "tst_realplant.moc"
