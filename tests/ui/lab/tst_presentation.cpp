// SPDX-License-Identifier: MIT
// Presentation mode (F5) in the real lab window on the offscreen platform (issue 12): a projector
// layout at 1024×768, 1366×768 and 1920×1080 — the toolbar fits the width (no "»" extension),
// the parameter, metrics and fuzzy docks are hidden, the animation takes at least a quarter of
// the window, no visible text is under 1.5 × the normal font; F5 again gives the layout back.
// The keyboard tunes there through the panel's own controls (the same edit as a slider's).
#include "LabWindow.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"
#include "ParameterTuner.h"
#include "PlotPanel.h"
#include "PresentationMode.h"

#include "widgets/PlantView.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenuBar>
#include <QScreen>
#include <QSignalSpy>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <QtTest>

#include <qwt_plot.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_textlabel.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

using namespace hsmc;
using hsmc::ui::LabWindow;

namespace {
const char* const kHiddenDocks[] = {"parametersDock", "metricsDock", "fuzzyDock"};

QDockWidget* dock(const LabWindow& w, const char* name)
{
    return w.findChild<QDockWidget*>(QLatin1String(name));
}
}  // namespace

class TestPresentation : public QObject {
    Q_OBJECT

    // Every visible text smaller than `minPt`, named; empty when there is none.
    static QStringList smallTexts(const LabWindow& w, double minPt)
    {
        QStringList out;
        auto check = [&out, minPt](const QString& what, const QFont& f) {
            const double pt = QFontInfo(f).pointSizeF();
            if (pt < minPt - 0.05) out << QStringLiteral("%1: %2 pt").arg(what).arg(pt, 0, 'f', 1);
        };
        for (const QLabel* l : w.findChildren<QLabel*>())
            if (l->isVisible() && !l->text().isEmpty())
                check(QStringLiteral("label '%1'").arg(l->text().left(30)), l->font());
        for (const QComboBox* c : w.findChildren<QComboBox*>())
            if (c->isVisible()) check(QStringLiteral("chooser %1").arg(c->objectName()), c->font());
        for (const QToolButton* b : w.findChildren<QToolButton*>())
            if (b->isVisible()) check(QStringLiteral("button '%1'").arg(b->text()), b->font());
        check(QStringLiteral("menu bar"), w.menuBar()->font());
        check(QStringLiteral("status bar"), w.statusBar()->font());
        for (const ui::PlantView* v : w.findChildren<ui::PlantView*>())
            if (v->isVisible() && v->smallestTextPoints() < minPt - 0.05)
                out << QStringLiteral("animation %1: %2 pt").arg(v->objectName()).arg(v->smallestTextPoints());
        for (const QwtPlot* p : w.findChildren<QwtPlot*>()) {
            if (!p->isVisible()) continue;
            const QString name = p->objectName();
            for (const QwtAxisId axis : {QwtAxisId(QwtAxis::YLeft), QwtAxisId(QwtAxis::XBottom)}) {
                const QwtScaleDraw* sd = p->axisScaleDraw(axis);
                if (p->isAxisVisible(axis) && sd->hasComponent(QwtAbstractScaleDraw::Labels))
                    check(name + QStringLiteral(" tick labels"), p->axisWidget(axis)->font());
                if (!p->axisTitle(axis).isEmpty())
                    check(name + QStringLiteral(" axis title"), p->axisTitle(axis).font());
            }
            for (const QwtPlotItem* item : p->itemList(QwtPlotItem::Rtti_PlotTextLabel))
                check(name + QStringLiteral(" caption"), static_cast<const QwtPlotTextLabel*>(item)->text().font());
            for (const QwtPlotItem* item : p->itemList(QwtPlotItem::Rtti_PlotLegend))
                check(name + QStringLiteral(" legend"), static_cast<const QwtPlotLegendItem*>(item)->font());
        }
        return out;
    }

    static QToolBar* toolBar(const LabWindow& w) { return w.findChild<QToolBar*>(QStringLiteral("runToolBar")); }

private slots:
    void aProjectorLayout_data()
    {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<QString>("plant");
        QTest::newRow("1024x768 Pendubot") << QSize(1024, 768) << QStringLiteral("pendubot");
        QTest::newRow("1366x768 cart") << QSize(1366, 768) << QStringLiteral("cart-double-pendulum");
        QTest::newRow("1920x1080 Pendubot") << QSize(1920, 1080) << QStringLiteral("pendubot");
    }
    void aProjectorLayout()
    {
        QFETCH(QSize, size);
        QFETCH(QString, plant);
        const double normalPt = QApplication::font().pointSizeF();
        LabWindow w(core::Scenario::paper(plant.toStdString()));
        w.resize(size);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::keyClick(&w, Qt::Key_F);  // the fuzzy editor shown too: it must come back
        QTRY_VERIFY(dock(w, "fuzzyDock")->isVisible());
        const QRect before = w.geometry();
        QMap<QString, bool> shown;
        for (const QDockWidget* d : w.findChildren<QDockWidget*>()) shown[d->objectName()] = d->isVisible();
        QVERIFY(shown.value(QStringLiteral("parametersDock")));

        QTest::keyClick(&w, Qt::Key_F5);
        QVERIFY(w.action(QStringLiteral("actionPresentation"))->isChecked());
        QVERIFY(w.isFullScreen());
        // Full screen on the offscreen platform is its screen's size: once there, the projector's.
        QTRY_COMPARE(w.size(), w.screen()->geometry().size());
        w.resize(size);
        QTRY_COMPARE(w.size(), size);

        for (const char* name : kHiddenDocks) QTRY_VERIFY2(!dock(w, name)->isVisible(), name);
        QToolBar* tb = toolBar(w);
        QVERIFY(tb);
        QTRY_VERIFY2(tb->sizeHint().width() <= w.width(),
                     qPrintable(QStringLiteral("toolbar %1 px in %2").arg(tb->sizeHint().width()).arg(w.width())));
        const auto* more = tb->findChild<QToolButton*>(QStringLiteral("qt_toolbar_ext_button"));
        QTRY_VERIFY2(
            !more || !more->isVisible(),
            qPrintable(
                QStringLiteral("» shown: toolbar %1 px, hint %2 px").arg(tb->width()).arg(tb->sizeHint().width())));
        for (const char* kept : {"actionRun", "actionStep", "actionReset", "actionPresentation"})
            QVERIFY2(tb->widgetForAction(w.action(QLatin1String(kept)))->isVisible(), kept);
        // The animation: a quarter of the window or more.
        const QWidget* anim = dock(w, "animationDock")->widget();
        const auto area = [](const QSize& s) { return static_cast<qint64>(s.width()) * s.height(); };
        QTRY_VERIFY2(4 * area(anim->size()) >= area(w.size()), qPrintable(QStringLiteral("animation %1x%2 in %3x%4")
                                                                              .arg(anim->width())
                                                                              .arg(anim->height())
                                                                              .arg(w.width())
                                                                              .arg(w.height())));
        // Every text at 1.5 × the normal size or more.
        QTRY_VERIFY2_WITH_TIMEOUT(smallTexts(w, 1.5 * normalPt).isEmpty(),
                                  qPrintable(smallTexts(w, 1.5 * normalPt).join(QStringLiteral("; "))), 2000);

        // F5 again: the layout from before, exactly.
        QTest::keyClick(&w, Qt::Key_F5);
        QVERIFY(!w.action(QStringLiteral("actionPresentation"))->isChecked());
        QTRY_VERIFY(!w.isFullScreen());
        QTRY_COMPARE(w.geometry(), before);
        for (const QDockWidget* d : w.findChildren<QDockWidget*>())
            QTRY_VERIFY2(d->isVisible() == shown.value(d->objectName()), qPrintable(d->objectName()));
        QCOMPARE(QApplication::font().pointSizeF(), normalPt);
        QVERIFY(tb->widgetForAction(w.action(QStringLiteral("actionOverlay"))));
    }

    void theKeyboardTunesThroughThePanel()
    {
        LabWindow w(core::Scenario::paper("pendubot"));
        w.resize(1366, 768);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::keyClick(&w, Qt::Key_F5);
        ui::ParameterTuner* tuner = w.presentation()->tuner();
        QCOMPARE(tuner->selected(), QStringLiteral("c1"));  // the panel's first control
        QTRY_VERIFY(tuner->overlay()->isVisible());
        // c1, c2, lambda1, k: three Tabs to the reaching gain, one Shift+Tab back and forth.
        for (int i = 0; i < 3; ++i) QTest::keyClick(&w, Qt::Key_Tab);
        QCOMPARE(tuner->selected(), QStringLiteral("k"));
        QTest::keyClick(&w, Qt::Key_Backtab, Qt::ShiftModifier);
        QCOMPARE(tuner->selected(), QStringLiteral("lambda1"));
        QTest::keyClick(&w, Qt::Key_Tab);
        QCOMPARE(tuner->selected(), QStringLiteral("k"));
        QVERIFY2(tuner->overlay()->text().contains(QStringLiteral("k = ")), qPrintable(tuner->overlay()->text()));

        // Up: one arrow step of k's control (its range 0 … 20 in 100 steps: 0.2 /s), as a slider
        // edit: the panel emits it for the selected target, the simulation applies it, a mark.
        const double k0 = w.bridge()->scenario().lanes[0].params.k;
        QSignalSpy edits(w.parameters(), &ui::ParameterPanel::parameterEdited);
        const int marks = w.plots()->markCount();
        QTest::keyClick(&w, Qt::Key_Up);
        QCOMPARE(edits.size(), 1);
        QCOMPARE(edits.at(0).at(0).value<ui::Target>(), ui::Target::Both);
        QCOMPARE(edits.at(0).at(1).toString(), QStringLiteral("k"));
        QCOMPARE(edits.at(0).at(2).toDouble(), k0 + 0.2);
        QTRY_COMPARE(w.bridge()->appliedParams(0).k, k0 + 0.2);
        QTRY_COMPARE(w.bridge()->appliedParams(1).k, k0 + 0.2);
        QTRY_VERIFY(w.plots()->markCount() > marks);
        QVERIFY2(tuner->overlay()->text().contains(QStringLiteral("k = %1").arg(k0 + 0.2, 0, 'f', 3)),
                 qPrintable(tuner->overlay()->text()));
        QTest::keyClick(&w, Qt::Key_Down);
        QTest::keyClick(&w, Qt::Key_Down);
        QTRY_COMPARE(w.bridge()->appliedParams(0).k, k0 - 0.2);
        // Page Up: the slider's page step (a twentieth of the range, 1 /s).
        QTest::keyClick(&w, Qt::Key_PageUp);
        QTRY_VERIFY2(std::abs(w.bridge()->appliedParams(0).k - (k0 + 0.8)) < 0.02 + 1e-9,  // ± a slider tick
                     qPrintable(QString::number(w.bridge()->appliedParams(0).k, 'g', 17)));

        // F6: the panels back (the keys go to their fields again), F6: hidden, tuning again.
        QTest::keyClick(&w, Qt::Key_F6);
        QTRY_VERIFY(dock(w, "parametersDock")->isVisible());
        QVERIFY(dock(w, "metricsDock")->isVisible());
        QVERIFY(!tuner->active());
        QTest::keyClick(&w, Qt::Key_F6);
        QTRY_VERIFY(!dock(w, "parametersDock")->isVisible());
        QVERIFY(tuner->active());
        QVERIFY(w.menuBar()->findChild<QMenu*>(QStringLiteral("presentationMenu")));

        // Out of presentation mode the keys are the fields' again: Up changes nothing.
        QTest::keyClick(&w, Qt::Key_F5);
        const double k1 = w.bridge()->appliedParams(0).k;
        edits.clear();
        QTest::keyClick(&w, Qt::Key_Up);
        QCOMPARE(edits.size(), 0);
        QCOMPARE(w.bridge()->appliedParams(0).k, k1);
        QVERIFY(!tuner->overlay()->isVisible());
    }
};

QTEST_MAIN(TestPresentation)
#include "tst_presentation.moc"
