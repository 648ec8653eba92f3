// SPDX-License-Identifier: MIT
// Safe live tuning in the real lab window (offscreen, the real simulation thread, real controls):
// the keyboard handed back after typing in a field, the plant-switch prompt, undo/redo of a
// slider drag as one step and of a plant switch, Revert to preset, and the banner that explains a
// fall with its "Restore the last settings that stayed upright".
#include "EditHistory.h"
#include "FailureBanner.h"
#include "LabDriving.h"
#include "LabTuning.h"
#include "LabWindow.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QMenuBar>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QUndoStack>
#include <QtTest>
#include "Near.h"

using namespace hsmc;
using hsmc::test::applied;
using hsmc::test::typeInto;
using hsmc::ui::LabWindow;

class TestSafeTuning : public QObject {
    Q_OBJECT

    QStringList questions_;
    QMessageBox::StandardButton answer_ = QMessageBox::Cancel;

    std::unique_ptr<LabWindow> makeWindow()
    {
        auto w = std::make_unique<LabWindow>(core::Scenario::paper("pendubot"));
        w->prompts().ask = [this](const QString&, const QString& text, QMessageBox::StandardButtons,
                                  QMessageBox::StandardButton) {
            questions_ << text;
            return answer_;
        };
        w->prompts().warn = [](const QString&, const QString& text) { QWARN(qPrintable(text)); };
        w->resize(1366, 768);
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
        return w;
    }
    /// Where a key the user presses now goes: the focused widget, else the window.
    static QWidget* keyTarget(LabWindow& w) { return QApplication::focusWidget() ? QApplication::focusWidget() : &w; }

private slots:
    void init()
    {
        questions_.clear();
        answer_ = QMessageBox::Cancel;
    }

    void enterInAFieldHandsTheKeyboardBack_data()
    {
        QTest::addColumn<int>("key");
        QTest::newRow("Enter") << int(Qt::Key_Enter);
        QTest::newRow("Return") << int(Qt::Key_Return);
        QTest::newRow("Escape") << int(Qt::Key_Escape);
    }
    void enterInAFieldHandsTheKeyboardBack()
    {
        QFETCH(int, key);
        auto w = makeWindow();
        QVERIFY(w);
        QApplication::setActiveWindow(w.get());
        QVERIFY(QTest::qWaitForWindowActive(w.get()));
        QDoubleSpinBox* spin = w->parameters()->control(QStringLiteral("c1"))->spinBox();
        spin->setFocus();
        spin->selectAll();
        QTest::keyClicks(spin, QStringLiteral("5.5"));
        QVERIFY(spin->hasFocus());
        QVERIFY(!w->bridge()->status().running);
        QTest::keyClick(spin, Qt::Key(key));
        QVERIFY(!spin->hasFocus());
        // Enter took the typed value (the paper's c1 is 5.807); Escape dropped it.
        const double c1 = key == Qt::Key_Escape ? 5.807 : 5.5;
        QCOMPARE(spin->value(), c1);
        const QString text = spin->text();
        QTest::keyClick(keyTarget(*w), Qt::Key_Space);  // the lab's Run, not a space in the field
        QTRY_VERIFY(w->bridge()->status().running);
        QCOMPARE(spin->text(), text);
        QTRY_COMPARE(applied(*w, 0, "c1"), c1);
        QTest::keyClick(keyTarget(*w), Qt::Key_Space);
        QTRY_VERIFY(!w->bridge()->status().running);
    }

    void enterInTheSeedAndDurationFieldsHandsTheKeyboardBack_data()
    {
        QTest::addColumn<QString>("field");
        QTest::addColumn<int>("key");
        QTest::newRow("seed, Enter") << QStringLiteral("seedBox") << int(Qt::Key_Enter);
        QTest::newRow("seed, Escape") << QStringLiteral("seedBox") << int(Qt::Key_Escape);
        QTest::newRow("duration, Return") << QStringLiteral("durationBox") << int(Qt::Key_Return);
        QTest::newRow("seed after a plant switch, Enter") << QStringLiteral("seedBox@switched") << int(Qt::Key_Enter);
    }
    void enterInTheSeedAndDurationFieldsHandsTheKeyboardBack()
    {
        QFETCH(QString, field);
        QFETCH(int, key);
        auto w = makeWindow();
        QVERIFY(w);
        QApplication::setActiveWindow(w.get());
        QVERIFY(QTest::qWaitForWindowActive(w.get()));
        // A load rebuilds the parameter panel's fields: the new ones hand the keyboard back too.
        if (field.endsWith(QStringLiteral("@switched"))) {
            field.chop(9);
            w->action(QStringLiteral("actionPlant_cart-double-pendulum"))->trigger();
            QTRY_COMPARE(w->bridge()->scenario().plant, std::string("cart-double-pendulum"));
        }
        auto* box = w->findChild<QAbstractSpinBox*>(field);
        QVERIFY2(box, qPrintable(field));
        if (field == QStringLiteral("durationBox")) w->action(QStringLiteral("actionDuration"))->setChecked(true);
        QVERIFY(box->isEnabled());
        box->setFocus();
        box->selectAll();
        QTest::keyClicks(box, QStringLiteral("7"));
        QVERIFY(box->hasFocus());
        QTest::keyClick(box, Qt::Key(key));
        QTRY_VERIFY(!box->hasFocus());
        const QString text = box->text();
        // Enter took the 7 (seed 7, or a 7 s run); Escape dropped it (the paper's seed is 1).
        if (field == QStringLiteral("seedBox"))
            QCOMPARE(static_cast<QSpinBox*>(box)->value(), key == Qt::Key_Escape ? 1 : 7);
        QTest::keyClick(keyTarget(*w), Qt::Key_Space);  // the lab's Run, not a space in the field
        QTRY_VERIFY(w->bridge()->status().running);
        QCOMPARE(box->text(), text);
        QTest::keyClick(keyTarget(*w), Qt::Key_Space);
        QTRY_VERIFY(!w->bridge()->status().running);
    }

    void switchingPlantAsksAndCancelKeepsTheEdits()
    {
        auto w = makeWindow();
        QVERIFY(w);
        typeInto(w->parameters()->control(QStringLiteral("k"))->spinBox(), QStringLiteral("3.9"));
        QTRY_COMPARE(applied(*w, 0, "k"), 3.9);
        QVERIFY(w->document()->isModified());
        answer_ = QMessageBox::Cancel;
        w->action(QStringLiteral("actionPlant_cart-double-pendulum"))->trigger();
        QCOMPARE(questions_.size(), 1);
        QCOMPARE(w->bridge()->scenario().plant, std::string("pendubot"));
        QVERIFY(w->action(QStringLiteral("actionPlant_pendubot"))->isChecked());
        QCOMPARE(w->parameters()->control(QStringLiteral("k"))->value(), 3.9);
        QCOMPARE(applied(*w, 0, "k"), 3.9);
        QVERIFY(w->document()->isModified());
        // Discard: the switch goes ahead.
        answer_ = QMessageBox::Discard;
        w->action(QStringLiteral("actionPlant_cart-double-pendulum"))->trigger();
        QCOMPARE(questions_.size(), 2);
        QCOMPARE(w->bridge()->scenario().plant, std::string("cart-double-pendulum"));
        // Nothing unsaved: no question.
        w->action(QStringLiteral("actionPlant_pendubot"))->trigger();
        QCOMPARE(questions_.size(), 2);
        QCOMPARE(w->bridge()->scenario().plant, std::string("pendubot"));
    }

    void aSliderDragIsOneUndoStep()
    {
        auto w = makeWindow();
        QVERIFY(w);
        w->run();
        ui::ParameterSlider* k = w->parameters()->control(QStringLiteral("k"));
        const double before = k->value();
        QCOMPARE(before, 3.687);  // the paper's k
        QUndoStack* stack = w->tuning()->history()->stack();
        const int steps = stack->count();
        // A drag: pressed, moved through several values (each sent to the simulation), released.
        QSlider* s = k->slider();
        s->setSliderDown(true);
        for (int pos : {s->value() + 20, s->value() + 60, s->value() + 120, s->value() + 170}) {
            s->setSliderPosition(pos);
            QTest::qWait(30);
        }
        s->setSliderDown(false);
        const double dragged = k->value();
        QVERIFY(dragged > before + 3.0);
        QTRY_COMPARE(applied(*w, 0, "k"), dragged);
        QCOMPARE(stack->count(), steps + 1);
        QCOMPARE(w->tuning()->history()->undo->text(), QStringLiteral("Undo k = %1").arg(dragged, 0, 'g', 4));

        QTRY_VERIFY(w->plots()->curvePoints(0, 0) > 0 && w->bridge()->status().simTime > 0.0);
        const std::size_t pointsBefore = w->plots()->curvePoints(0, 0);
        const double tBefore = w->bridge()->status().simTime;
        QKeySequence undo(QStringLiteral("Ctrl+Z"));
        QCOMPARE(w->tuning()->history()->undo->shortcut(), undo);
        w->tuning()->history()->undo->trigger();
        QTRY_COMPARE(applied(*w, 0, "k"), before);
        QTRY_COMPARE(applied(*w, 1, "k"), before);
        QTRY_COMPARE(k->value(), before);
        // The run went on: the trace was not rewound (a load or reset clears the plots).
        QVERIFY(w->plots()->curvePoints(0, 0) >= pointsBefore);
        QTRY_VERIFY(w->bridge()->status().simTime > tBefore);
        QCOMPARE(w->tuning()->history()->redo->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+Z")));
        w->tuning()->history()->redo->trigger();
        QTRY_COMPARE(applied(*w, 0, "k"), dragged);
        QTRY_COMPARE(k->value(), dragged);

        // A second drag after the release is a step of its own.
        s->setSliderDown(true);
        s->setSliderPosition(s->value() - 100);
        s->setSliderDown(false);
        QCOMPARE(stack->count(), steps + 2);
        // Typed edits of the same parameter are steps of their own too.
        typeInto(k->spinBox(), QStringLiteral("4.5"));
        typeInto(k->spinBox(), QStringLiteral("5.5"));
        QCOMPARE(stack->count(), steps + 4);
        QCOMPARE(w->tuning()->history()->undo->text(), QStringLiteral("Undo k = 5.5"));
        w->tuning()->history()->undo->trigger();
        QTRY_COMPARE(applied(*w, 0, "k"), 4.5);

        // Revert to preset: the paper's k again, as one more undoable step.
        w->action(QStringLiteral("actionRevertToPreset"))->trigger();
        QTRY_COMPARE(applied(*w, 0, "k"), 3.687);
        QTRY_COMPARE(k->value(), 3.687);
        w->tuning()->history()->undo->trigger();
        QTRY_COMPARE(applied(*w, 0, "k"), 4.5);
    }

    void undoAfterAPlantSwitchReturnsToThePreviousPlant()
    {
        auto w = makeWindow();
        QVERIFY(w);
        answer_ = QMessageBox::Discard;
        typeInto(w->parameters()->control(QStringLiteral("k"))->spinBox(), QStringLiteral("3.9"));
        QTRY_COMPARE(applied(*w, 0, "k"), 3.9);
        w->switchPlant(QStringLiteral("cart-double-pendulum"));
        QCOMPARE(w->bridge()->scenario().plant, std::string("cart-double-pendulum"));
        QVERIFY(w->parameters()->control(QStringLiteral("c3")));
        QVERIFY(w->tuning()->history()->undo->text().contains(QStringLiteral("switch to")));
        w->tuning()->history()->undo->trigger();
        QCOMPARE(w->bridge()->scenario().plant, std::string("pendubot"));
        QVERIFY(!w->parameters()->control(QStringLiteral("c3")));
        QVERIFY(w->action(QStringLiteral("actionPlant_pendubot"))->isChecked());
        // With the edit it had.
        QCOMPARE(w->parameters()->control(QStringLiteral("k"))->value(), 3.9);
        QTRY_COMPARE(applied(*w, 0, "k"), 3.9);
        w->tuning()->history()->redo->trigger();
        QCOMPARE(w->bridge()->scenario().plant, std::string("cart-double-pendulum"));
    }

    void aFallIsExplainedAndTheUprightSettingsRestored()
    {
        auto w = makeWindow();
        QVERIFY(w);
        w->setRate(4.0);
        w->run();
        // 2.5 s of good running with the paper's gains (λ₁ = 1.826).
        QTRY_VERIFY_WITH_TIMEOUT(w->bridge()->status().simTime >= 2.5, 15000);
        const double lambdaBefore = applied(*w, 0, "lambda1");
        QCOMPARE(lambdaBefore, 1.826);
        typeInto(w->parameters()->control(QStringLiteral("lambda1"))->spinBox(), QStringLiteral("1.92"));
        QTRY_COMPARE(applied(*w, 0, "lambda1"), 1.92);
        ui::FailureBanner* banner = w->tuning()->banner();
        QTRY_VERIFY_WITH_TIMEOUT(banner->isVisible(), 20000);
        QVERIFY(!w->bridge()->status().running);
        // Both lanes got λ₁ = 1.92: whichever fell first is named, and the banner is over its plots.
        QVERIFY(banner->lane() == 0 || banner->lane() == 1);
        const QString text = banner->text();
        QVERIFY2(text.contains(QStringLiteral("fell")), qPrintable(text));
        QVERIFY2(text.contains(banner->lane() == 0 ? QStringLiteral("HRSMC:") : QStringLiteral("HRFSMC:")),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("λ₁ = 1.92")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("1.896")), qPrintable(text));  // the singular value
        // Over the lane's plots, inside the window.
        QVERIFY(banner->geometry().width() > 200);
        QVERIFY(w->plots()->rect().contains(banner->geometry()));

        // HSMC_SCREENSHOT=path.png: a picture of the window with the banner (for looking, not asserted).
        if (const QByteArray shot = qgetenv("HSMC_SCREENSHOT"); !shot.isEmpty())
            w->grab().save(QString::fromLocal8Bit(shot));
        QPushButton* restore = banner->restoreButton();
        QVERIFY(restore->isEnabled());
        // Its words fit the button (the column may be narrow: at 1366×768 it is about 300 px).
        QVERIFY2(restore->fontMetrics().horizontalAdvance(restore->text()) <= restore->contentsRect().width(),
                 qPrintable(restore->text()));
        QTest::mouseClick(restore, Qt::LeftButton);
        QTRY_COMPARE(applied(*w, 0, "lambda1"), lambdaBefore);
        QTRY_COMPARE(applied(*w, 1, "lambda1"), lambdaBefore);
        QTRY_COMPARE(w->parameters()->control(QStringLiteral("lambda1"))->value(), lambdaBefore);
        QVERIFY(!banner->isVisible());
        // The run goes on from the initial state, past the time of the fall.
        QTRY_VERIFY(w->bridge()->status().running);
        QTRY_VERIFY_WITH_TIMEOUT(w->bridge()->status().simTime >= 3.0, 15000);
        QVERIFY(w->bridge()->status().running);
        QVERIFY(!banner->isVisible());
        // The restore is undoable.
        QCOMPARE(w->tuning()->history()->undo->text(), QStringLiteral("Undo restore the last upright settings"));
    }
};

QTEST_MAIN(TestSafeTuning)
#include "tst_safetuning.moc"
