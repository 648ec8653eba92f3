// SPDX-License-Identifier: MIT
// ParameterPanel without a window: the bound badges of c_i read "c₁ < c₁₀ = 66.97 ✓" with the
// bound's value (the numbers of the stability condition, c_i0, as the method page quotes them:
// Pendubot 66.97 and 68.68; cart double pendulum 294.30, 98.10 and 11.445 → 11.45), a symbol as
// well as a colour, and the panel shows the parameters the simulation reports as applied.
#include "ParameterPanel.h"
#include "ParameterSlider.h"

#include "sim/Scenario.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>

using namespace hsmc;
using hsmc::ui::ParameterPanel;

namespace {
QLabel* badge(ParameterPanel& p, int i)
{
    return p.findChild<QLabel*>(QStringLiteral("badge_c%1").arg(i));
}
}  // namespace

class TestParameterPanel : public QObject {
    Q_OBJECT
private slots:
    void theBadgeShowsTheBound_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::addColumn<QStringList>("texts");
        QTest::newRow("pendubot") << "pendubot"
                                  << QStringList{QStringLiteral("c₁ < c₁₀ = 66.97 ✓"),
                                                 QStringLiteral("c₂ < c₂₀ = 68.68 ✓")};
        QTest::newRow("cart") << "cart-double-pendulum"
                              << QStringList{QStringLiteral("c₁ < c₁₀ = 294.30 ✓"),
                                             QStringLiteral("c₂ < c₂₀ = 98.10 ✓"),
                                             QStringLiteral("c₃ < c₃₀ = 11.45 ✓")};
    }
    void theBadgeShowsTheBound()
    {
        QFETCH(QString, plant);
        QFETCH(QStringList, texts);
        ParameterPanel p;
        const core::Scenario s = core::Scenario::paper(plant.toStdString());
        p.setScenario(s, core::makePlant(s.plant));
        for (qsizetype i = 1; i <= texts.size(); ++i) {
            QLabel* b = badge(p, static_cast<int>(i));
            QVERIFY(b);
            QCOMPARE(b->text(), texts[i - 1]);
            QVERIFY(b->property("within").toBool());
            // The tooltip names the bound with its value, no placeholder left over.
            const QString bound = texts[i - 1].section(QLatin1Char(' '), 2, 4);  // "c₁₀ = 66.97"
            QVERIFY2(b->toolTip().contains(bound), qPrintable(b->toolTip()));
            QVERIFY2(!b->toolTip().contains(QLatin1Char('%')), qPrintable(b->toolTip()));
        }
        QVERIFY(!badge(p, static_cast<int>(texts.size()) + 1));
    }

    void theBadgeIsNeverCut_data()
    {
        QTest::addColumn<int>("width");
        QTest::addColumn<bool>("beside");
        QTest::newRow("a laptop's dock, 290 px: under the slider") << 290 << false;
        QTest::newRow("a wide dock, 420 px: beside it") << 420 << true;
    }
    void theBadgeIsNeverCut()
    {
        QFETCH(int, width);
        QFETCH(bool, beside);
        ParameterPanel p;
        const core::Scenario s = core::Scenario::paper("cart-double-pendulum");
        p.setScenario(s, core::makePlant(s.plant));
        p.resize(width, 900);
        p.show();
        QVERIFY(QTest::qWaitForWindowExposed(&p));
        for (int i = 1; i <= 3; ++i) {
            QLabel* b = badge(p, i);
            const QWidget* slider = p.control(QStringLiteral("c%1").arg(i));
            QTRY_VERIFY(b->width() >= b->sizeHint().width());  // the whole text, "c₁ < c₁₀ = 294.30 ✓"
            const QRect r(b->mapTo(&p, QPoint(0, 0)), b->size());
            QVERIFY2(p.rect().contains(r), qPrintable(QStringLiteral("badge %1 at %2,%3 %4x%5")
                                                          .arg(i)
                                                          .arg(r.x())
                                                          .arg(r.y())
                                                          .arg(r.width())
                                                          .arg(r.height())));
            const int sliderBottom = slider->mapTo(&p, QPoint(0, slider->height())).y();
            QCOMPARE(r.top() < sliderBottom, beside);
        }
    }

    void aSlopePastTheBoundIsMarkedWithASymbol()
    {
        ParameterPanel p;
        const core::Scenario s = core::Scenario::paper("pendubot");
        p.setScenario(s, core::makePlant(s.plant));
        // The paper's c₁ = 5.8 is inside the Pendubot's bound c₁₀ = 66.97 (eq. 4): the value is
        // in the badge's text, not only in its tooltip.
        QCOMPARE(badge(p, 1)->text(), QStringLiteral("c₁ < c₁₀ = 66.97 ✓"));
        QVERIFY(badge(p, 1)->property("within").toBool());
        QDoubleSpinBox* spin = p.control(QStringLiteral("c1"))->spinBox();
        spin->setValue(80.0);  // a user edit: past c₁₀ = 66.97
        QCOMPARE(badge(p, 1)->text(), QStringLiteral("c₁ ≥ c₁₀ = 66.97 ✗"));
        QVERIFY(!badge(p, 1)->property("within").toBool());
        QCOMPARE(badge(p, 2)->text(), QStringLiteral("c₂ < c₂₀ = 68.68 ✓"));
        QCOMPARE(ParameterPanel::badgeText(1, 0.0, 66.97), QStringLiteral("c₁ ≤ 0 ✗"));
        QCOMPARE(ParameterPanel::badgeText(10, 1.0, 2.0), QStringLiteral("c₁₀ < c₁₀₀ = 2.00 ✓"));
    }

    void theControlsShowWhatTheSimulationHolds()
    {
        ParameterPanel p;
        const core::Scenario s = core::Scenario::paper("pendubot");
        p.setScenario(s, core::makePlant(s.plant));
        ui::ParameterSlider* k = p.control(QStringLiteral("k"));
        ui::ParameterSlider* k1 = p.control(QStringLiteral("k1"));
        QCOMPARE(k->value(), s.lanes[0].params.k);
        // The simulation reports other values than the panel sent: the panel shows those.
        core::ControllerParams held = s.lanes[0].params;
        held.k = 2.0;
        held.c[0] = 70.0;
        p.showApplied(0, held);
        QCOMPARE(k->value(), 2.0);
        QCOMPARE(badge(p, 1)->text(), QStringLiteral("c₁ ≥ c₁₀ = 66.97 ✗"));
        // The fuzzy lane's own gain comes from that lane under "Both".
        core::ControllerParams fuzzy = s.lanes[1].params;
        fuzzy.fuzzy.k1 = 3.5;
        p.showApplied(1, fuzzy);
        QCOMPARE(k1->value(), 3.5);
        QCOMPARE(k->value(), 2.0);  // k still lane 0's
        // "HRFSMC only": lane 1's values.
        auto* target = p.findChild<QComboBox*>(QStringLiteral("targetBox"));
        QCOMPARE(target->itemText(2), QStringLiteral("HRFSMC only"));
        target->setCurrentIndex(2);
        QCOMPARE(k->value(), s.lanes[1].params.k);
        // A report of another plant (n = 3) does not fit the Pendubot's controls: ignored.
        core::ControllerParams other = core::Scenario::paper("cart-double-pendulum").lanes[1].params;
        p.showApplied(1, other);
        QCOMPARE(k->value(), s.lanes[1].params.k);
    }

    void aBaselineLaneBringsItsOwnSliders()
    {
        // The paper's lanes show no baseline controls; a lane holding LQR brings Q's 2n weights and
        // R, and under "Both" they show that lane's values (lane 0 does not read them).
        ParameterPanel p;
        core::Scenario s = core::Scenario::paper("cart-double-pendulum");
        p.setScenario(s, core::makePlant(s.plant));
        QVERIFY(!p.control(QStringLiteral("lqr_q1")));
        QVERIFY(!p.control(QStringLiteral("smc_k")));
        s.lanes[1].controller = "lqr";
        s.lanes[1].params.lqr.q[5] = 42.0;
        p.setScenario(s, core::makePlant(s.plant));
        for (int j = 1; j <= 6; ++j) QVERIFY(p.control(QStringLiteral("lqr_q%1").arg(j)));
        QVERIFY(!p.control(QStringLiteral("lqr_q7")));
        QVERIFY(p.control(QStringLiteral("lqr_r")));
        QVERIFY(!p.control(QStringLiteral("st_k1")));
        p.showApplied(1, s.lanes[1].params);
        QCOMPARE(p.control(QStringLiteral("lqr_q6"))->value(), 42.0);
        // SMC and super-twisting lanes: their gains, SMC's weights a2..an (a1 = 1 is no slider).
        s.lanes[0].controller = "smc";
        s.lanes[1].controller = "super-twisting";
        p.setScenario(s, core::makePlant(s.plant));
        for (const char* name : {"smc_a2", "smc_a3", "smc_k", "smc_phi", "st_k1", "st_k2"})
            QVERIFY2(p.control(QString::fromLatin1(name)), name);
        QVERIFY(!p.control(QStringLiteral("smc_a1")));
        QVERIFY(!p.control(QStringLiteral("lqr_r")));
        QSignalSpy edited(&p, &ParameterPanel::parameterEdited);
        p.control(QStringLiteral("smc_phi"))->setValue(0.2);
        emit p.control(QStringLiteral("smc_phi"))->edited(QStringLiteral("smc_phi"), 0.2);
        QCOMPARE(edited.count(), 1);
        QCOMPARE(edited.at(0).at(1).toString(), QStringLiteral("smc_phi"));
    }

    void aHeldSliderIsLeftAloneUntilReleased()
    {
        ParameterPanel p;
        const core::Scenario s = core::Scenario::paper("pendubot");
        p.setScenario(s, core::makePlant(s.plant));
        p.show();
        QVERIFY(QTest::qWaitForWindowExposed(&p));
        ui::ParameterSlider* k = p.control(QStringLiteral("k"));
        k->slider()->setSliderDown(true);  // the user holds it
        core::ControllerParams held = s.lanes[0].params;
        held.k = 2.0;
        p.showApplied(0, held);
        QCOMPARE(k->value(), s.lanes[0].params.k);  // not moved under the user's hand
        k->slider()->setSliderDown(false);          // released
        QTRY_COMPARE(k->value(), 2.0);              // then what the simulation holds
    }
};

QTEST_MAIN(TestParameterPanel)
#include "tst_parameterpanel.moc"
