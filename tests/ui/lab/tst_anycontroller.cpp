// SPDX-License-Identifier: MIT
// Each lane can hold any controller, on any plant: for every plant of the registry and every
// controller core lists, the lab loads the lane, runs it briefly, animates it, and its parameter
// panel shows a slider for each parameter that lane's controller reads and none it does not.
// The lane picker's change is one undoable edit (undo brings the old controller and its values
// back), and a preset round-trips a lane with any controller.
#include "EditHistory.h"
#include "LabTuning.h"
#include "LabWindow.h"
#include "LanePicker.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"
#include "PlotPanel.h"
#include "bridge/SimulationBridge.h"
#include "widgets/LaneLabels.h"

#include "control/ControllerKind.h"
#include "io/Preset.h"
#include "plants/Plant.h"
#include "widgets/Palette.h"
#include "widgets/PlantView.h"

#include <QAction>
#include <QComboBox>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <memory>

using namespace hsmc;
using hsmc::ui::LabWindow;

namespace {
core::Scenario withLane0(const std::string& plant, const std::string& controller)
{
    core::Scenario s = core::Scenario::paper(plant);
    const auto p = core::makePlant(plant);
    s.lanes[0] = ui::LanePicker::switched(s.lanes[0], controller, core::paperParams(*p));
    return s;
}

std::unique_ptr<LabWindow> makeWindow(const core::Scenario& s)
{
    auto w = std::make_unique<LabWindow>(s);
    w->prompts().warn = [](const QString&, const QString& text) { QWARN(qPrintable(text)); };
    w->resize(1366, 768);
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
    return w;
}
}  // namespace

class TestAnyController : public QObject {
    Q_OBJECT
private slots:
    void everyPlantEveryController_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::addColumn<QString>("controller");
        for (const std::string& p : core::plantIds())
            for (const core::ControllerKind& k : core::controllerKinds())
                QTest::newRow(qPrintable(QString::fromStdString(p + " " + std::string(k.id))))
                    << QString::fromStdString(p) << QString::fromUtf8(k.id.data(), qsizetype(k.id.size()));
    }
    void everyPlantEveryController()
    {
        QFETCH(QString, plant);
        QFETCH(QString, controller);
        const std::string ctl = controller.toStdString();
        auto w = makeWindow(withLane0(plant.toStdString(), ctl));
        QVERIFY(w);
        QCOMPARE(w->bridge()->scenario().lanes[0].controller, ctl);
        auto* picker = w->parameters()->lanePicker();
        QCOMPARE(picker->box(0)->currentData().toString(), controller);

        // Lane 1 only: exactly what its controller reads has a visible slider.
        auto* target = w->findChild<QComboBox*>(QStringLiteral("targetBox"));
        QVERIFY(target);
        target->setCurrentIndex(1);
        ui::ParameterPanel* panel = w->parameters();
        const int n = core::makePlant(plant.toStdString())->subsystems();
        for (const std::string& name : core::parameterNames(n)) {
            const QString key = QString::fromStdString(name);
            const bool fuzzySet = (name[0] == 'p' || name[0] == 'y') && name.size() == 2;  // the fuzzy editor's
            ui::ParameterSlider* c = panel->control(key);
            const bool shown = c && c->isVisibleTo(panel);
            const bool reads = core::controllerReads(ctl, name) && !fuzzySet;
            QVERIFY2(shown == reads, qPrintable(key + (reads ? " is read but not shown" : " is shown but not read")));
        }
        // What the method says, independent of the rule's code: HRSMC's constant switching gain
        // η and no fuzzy k1; HRFSMC the other way round; every lane with a surface has its slopes.
        auto shownNow = [panel](const char* name) {
            ui::ParameterSlider* c = panel->control(QString::fromLatin1(name));
            return c && c->isVisibleTo(panel);
        };
        if (ctl == "hrsmc") {
            QVERIFY(shownNow("eta"));
            QVERIFY(!shownNow("k1"));
        }
        if (ctl == "hrfsmc") {
            QVERIFY(!shownNow("eta"));
            QVERIFY(shownNow("k1"));
        }
        if (ctl == "lqr") {  // LQR has no surfaces: its weights only
            QVERIFY(!shownNow("c1"));
            QVERIFY(shownNow("lqr_r"));
        }
        for (int i = 1; i <= n; ++i)
            if (core::controllerReads(ctl, "c" + std::to_string(i)))
                QVERIFY(shownNow(("c" + std::to_string(i)).c_str()));
        QVERIFY(!panel->control(QStringLiteral("c%1").arg(n + 1)));

        // A brief run: both lanes' curves fill, the animation paints the plant in the lane's colour.
        // A lane whose controller lets the plant fall stops the run (the lab's business is to show
        // it, the gains are core's): then the stop names that lane's controller.
        QSignalSpy stopped(w->bridge(), &ui::SimulationBridge::stopped);
        w->run();
        QTRY_VERIFY_WITH_TIMEOUT(
            (w->plots()->curvePoints(0, 0) >= 100 && w->plots()->curvePoints(0, 1) >= 100) || stopped.count() > 0,
            20000);
        w->pause();
        QVERIFY(w->plots()->curvePoints(0, 0) > 0);
        if (stopped.count() > 0) {
            const QString why = stopped.first().first().toString();
            QWARN(qPrintable(QStringLiteral("%1 on %2 stopped: %3").arg(controller, plant, why)));
            QVERIFY2(why.contains(ui::laneName(core::controllerKind(ctl))), qPrintable(why));
        }
        auto* view = w->findChild<ui::PlantView*>(QStringLiteral("viewHrsmc"));
        QVERIFY(view);
        const QImage img = view->grab().toImage();
        QVERIFY(!img.isNull());
        const QColor accent = ui::palette::laneColour(core::controllerKind(ctl));
        auto painted = [&](const QRectF& where) {
            int count = 0;
            const QRect r = where.toAlignedRect().intersected(img.rect());
            for (int y = r.top(); y <= r.bottom(); ++y)
                for (int x = r.left(); x <= r.right(); ++x) {
                    const QColor c = img.pixelColor(x, y);
                    if (std::abs(c.red() - accent.red()) < 25 && std::abs(c.green() - accent.green()) < 25 &&
                        std::abs(c.blue() - accent.blue()) < 25)
                        ++count;
                }
            return count;
        };
        QVERIFY(painted(img.rect()) > 50);
        if (view->spatial()) {
            QVERIFY(painted(view->sidePane()) > 20);
            QVERIFY(painted(view->topPane()) > 20);
        }
    }

    void thePickerIsOneUndoableEdit()
    {
        // Lane 1 holds HRSMC with an edited slope and η, and a fuzzy k1 it does not read.
        core::Scenario s = core::Scenario::paper("pendubot");
        s.lanes[0].params.c[0] = 7.0;
        s.lanes[0].params.eta = 2.5;
        s.lanes[0].params.fuzzy.k1 = 3.0;
        auto w = makeWindow(s);
        QVERIFY(w);
        QUndoStack* stack = w->tuning()->history()->stack();
        const int steps = stack->count();
        QComboBox* box = w->parameters()->lanePicker()->box(0);
        const int hrfsmc = box->findData(QStringLiteral("hrfsmc"));
        QVERIFY(hrfsmc >= 0);
        box->setCurrentIndex(hrfsmc);
        emit box->activated(hrfsmc);  // what a user's pick in the list sends

        const core::Lane& now = w->bridge()->scenario().lanes[0];
        QCOMPARE(now.controller, std::string("hrfsmc"));
        QCOMPARE(now.params.c[0], 7.0);       // both controllers read c1: kept
        QCOMPARE(now.params.fuzzy.k1, 0.01);  // only HRFSMC reads k1: the paper's k1 = 0.01
        QCOMPARE(stack->count(), steps + 1);  // one step
        QCOMPARE(w->tuning()->history()->undo->text(), QStringLiteral("Undo lane 1: HRSMC → HRFSMC"));
        QVERIFY(w->document()->isModified());
        // The panel and the plots follow: lane 1 only shows k1 and no η now.
        auto* target = w->findChild<QComboBox*>(QStringLiteral("targetBox"));
        target->setCurrentIndex(1);
        // (The panel's new controls are shown by their layout on the next pass of the event loop.)
        QTRY_VERIFY(w->parameters()->control(QStringLiteral("k1"))->isVisibleTo(w->parameters()));
        ui::ParameterSlider* eta = w->parameters()->control(QStringLiteral("eta"));
        QVERIFY(!eta || !eta->isVisibleTo(w->parameters()));  // HRFSMC | HRFSMC: no lane reads η
        QVERIFY(target->itemText(1).startsWith(QStringLiteral("HRFSMC")));

        w->tuning()->history()->undo->trigger();
        const core::Lane& back = w->bridge()->scenario().lanes[0];
        QCOMPARE(back.controller, std::string("hrsmc"));
        QCOMPARE(back.params.c[0], 7.0);
        QCOMPARE(back.params.eta, 2.5);
        QCOMPARE(back.params.fuzzy.k1, 3.0);
        QCOMPARE(box->currentData().toString(), QStringLiteral("hrsmc"));

        w->tuning()->history()->redo->trigger();
        QCOMPARE(w->bridge()->scenario().lanes[0].controller, std::string("hrfsmc"));
        QCOMPARE(w->bridge()->scenario().lanes[0].params.fuzzy.k1, 0.01);
    }

    void theFuzzyEditorFollowsLaneTwo()
    {
        // The editor edits lane 2's fuzzy block: with a controller there that has none (LQR),
        // it is closed and cannot be opened; with HRFSMC back, it can again.
        auto w = makeWindow(core::Scenario::paper("pendubot"));
        QVERIFY(w);
        QAction* editor = w->findChild<QAction*>(QStringLiteral("actionFuzzyEditor"));
        QVERIFY(editor);
        QVERIFY(editor->isEnabled());
        editor->trigger();
        QVERIFY(editor->isChecked());
        QString error;
        QVERIFY2(w->setLaneController(1, QStringLiteral("lqr"), &error), qPrintable(error));
        QVERIFY(!editor->isEnabled());
        QVERIFY(!editor->isChecked());
        QVERIFY2(editor->toolTip().contains(QStringLiteral("LQR")), qPrintable(editor->toolTip()));
        QVERIFY2(w->setLaneController(1, QStringLiteral("hrfsmc"), &error), qPrintable(error));
        QVERIFY(editor->isEnabled());
    }

    void anUnknownControllerIsRefused()
    {
        auto w = makeWindow(core::Scenario::paper("pendubot"));
        QVERIFY(w);
        QString error;
        QVERIFY(!w->setLaneController(0, QStringLiteral("pid"), &error));
        QVERIFY2(error.contains(QStringLiteral("pid")) && error.contains(QStringLiteral("hrsmc")), qPrintable(error));
        QVERIFY(!w->setLaneController(2, QStringLiteral("hrsmc"), &error));
        QCOMPARE(w->bridge()->scenario().lanes[0].controller, std::string("hrsmc"));
    }

    void aPresetKeepsAnyLaneController_data()
    {
        QTest::addColumn<QString>("controller");
        for (const core::ControllerKind& k : core::controllerKinds())
            QTest::newRow(std::string(k.id).c_str()) << QString::fromUtf8(k.id.data(), qsizetype(k.id.size()));
    }
    void aPresetKeepsAnyLaneController()
    {
        QFETCH(QString, controller);
        const std::string ctl = controller.toStdString();
        core::Scenario s = withLane0("cart-double-pendulum", ctl);
        // Every parameter the controller reads moved off its default (×1.1 + 0.01), so the file
        // must carry each one; the fuzzy peaks stay (moving each alone may break their order).
        int moved = 0;
        for (const std::string& name : core::parameterNames(s.lanes[0].params.n)) {
            if (!core::controllerReads(ctl, name) || name[0] == 'p') continue;
            const double v = *core::getParameter(s.lanes[0].params, name);
            if (!core::setParameter(s.lanes[0].params, name, 1.1 * v + 0.01)) ++moved;
        }
        QVERIFY(moved >= 3);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("lane.json"));
        QString error;
        QVERIFY2(io::savePreset(path, s, &error), qPrintable(error));
        const auto loaded = io::loadPreset(path);
        QVERIFY2(loaded.ok(), qPrintable(loaded.error));
        const core::Scenario& r = *loaded.scenario;
        QCOMPARE(r.lanes.size(), s.lanes.size());
        QCOMPARE(r.lanes[0].controller, ctl);
        QCOMPARE(r.lanes[1].controller, s.lanes[1].controller);
        for (const std::string& name : core::parameterNames(s.lanes[0].params.n))
            if (core::controllerReads(ctl, name))
                QVERIFY2(core::getParameter(r.lanes[0].params, name) == core::getParameter(s.lanes[0].params, name),
                         name.c_str());
    }
};

QTEST_MAIN(TestAnyController)
#include "tst_anycontroller.moc"
