// SPDX-License-Identifier: MIT
// The reproduction's verdicts on hand-made metric tables follow the stated criteria; options
// out of range are refused naming the option. (The runs themselves: tst_reproductionrunner.)
#include "Claims.h"
#include "ReproduceOptions.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace hsmc;
using report::Outcome;

namespace {

core::Metrics metrics(double settleLink1, double settleLink2, double rmsU, double settleLast = NAN, int switches = 1000)
{
    core::Metrics m;
    m.states = std::isnan(settleLast) ? 4 : 6;  // the Pendubot's 4 states, or the cart's 6
    m.settlingTime.fill(std::numeric_limits<double>::quiet_NaN());
    m.settlingTime[0] = settleLink1;
    m.settlingTime[2] = settleLink2;
    if (!std::isnan(settleLast)) m.settlingTime[4] = settleLast;
    m.rmsULastSecond = rmsU;
    m.signChangesLastSecond = switches;
    return m;
}

// A table where every claim is met: Pendubot links 0.6 / 1.5 s, HRSMC faster, chattering gone
// with k1 = 0.01, k1 = 5 faster and chattering more; double pendulum 3.5 s.
report::SettingMetrics allMet()
{
    report::SettingMetrics s;
    s.pendubot.hrsmc = metrics(0.6, 1.4, 1.0);
    s.pendubot.hrfsmcK1Small = metrics(0.7, 1.6, 0.01, NAN, 80);
    s.pendubot.hrfsmcK1Large = metrics(0.5, 1.2, 2.0);
    s.cartDoublePendulum.hrsmc = metrics(3.0, 3.2, 1.0, 3.4);
    s.cartDoublePendulum.hrfsmcK1Small = metrics(3.1, 3.3, 0.02, 3.6, 3);
    s.cartDoublePendulum.hrfsmcK1Large = metrics(3.0, 3.1, 1.5, 3.3);
    return s;
}

}  // namespace

class TestReproduce : public QObject {
    Q_OBJECT

private slots:
    void verdictsAllMet()
    {
        const auto v = report::judgeClaims(allMet());
        QCOMPARE(v.size(), std::size_t{5});
        for (std::size_t i = 0; i < v.size(); ++i) {
            QCOMPARE(v[i].id, QString("C%1").arg(i + 1));
            QVERIFY2(v[i].outcome == Outcome::Reproduced, qPrintable(v[i].id + ": " + v[i].evidence));
            QVERIFY(!v[i].criterion.isEmpty());
        }
    }

    void verdictsNotMet_data()
    {
        QTest::addColumn<int>("claim");
        QTest::addColumn<int>("expected");
        QTest::addColumn<int>("change");
        // change: what to spoil in the all-met table
        QTest::newRow("C1 link 1 takes 2 s") << 0 << int(Outcome::NotReproduced) << 0;
        QTest::newRow("C2 HRSMC slower on the Pendubot only") << 1 << int(Outcome::Partly) << 1;
        QTest::newRow("C3 chattering 6 % on both plants") << 2 << int(Outcome::NotReproduced) << 2;
        QTest::newRow("C3 chattering 4.9 % (just met)") << 2 << int(Outcome::Reproduced) << 3;
        QTest::newRow("C3 small but still switching on one plant") << 2 << int(Outcome::Partly) << 8;
        QTest::newRow("C4 k1 = 5 chatters less") << 3 << int(Outcome::Partly) << 4;
        QTest::newRow("C4 slower and chatters less") << 3 << int(Outcome::NotReproduced) << 5;
        QTest::newRow("C5 cart settles at 5.3 s for one") << 4 << int(Outcome::Partly) << 6;
        QTest::newRow("C5 never settles (NaN)") << 4 << int(Outcome::NotReproduced) << 7;
    }
    void verdictsNotMet()
    {
        QFETCH(int, claim);
        QFETCH(int, expected);
        QFETCH(int, change);
        auto s = allMet();
        auto& pb = s.pendubot;
        auto& dp = s.cartDoublePendulum;
        switch (change) {
            case 0:
                pb.hrsmc.settlingTime[0] = pb.hrfsmcK1Small.settlingTime[0] = 2.0;
                pb.hrsmc.settlingTime[2] = 2.5;
                break;
            case 1:
                pb.hrsmc.settlingTime[2] = 1.7;
                break;
            case 2:
                pb.hrfsmcK1Small.rmsULastSecond = 0.06;
                dp.hrfsmcK1Small.rmsULastSecond = 0.06;
                break;
            case 3:
                pb.hrfsmcK1Small.rmsULastSecond = 0.049;
                dp.hrfsmcK1Small.rmsULastSecond = 0.049;
                break;
            case 4:
                pb.hrfsmcK1Large.rmsULastSecond = 0.5;
                break;
            case 5:
                pb.hrfsmcK1Large.rmsULastSecond = 0.5;
                pb.hrfsmcK1Large.settlingTime[2] = 3.0;
                break;
            case 6:
                dp.hrfsmcK1Large.settlingTime[4] = 5.3;
                break;
            case 8:
                pb.hrfsmcK1Small.signChangesLastSecond = 900;
                break;
            case 7:
                for (auto* m : {&dp.hrsmc, &dp.hrfsmcK1Small, &dp.hrfsmcK1Large})
                    m->settlingTime.fill(std::numeric_limits<double>::quiet_NaN());
                break;
        }
        const auto v = report::judgeClaims(s);
        QCOMPARE(int(v[static_cast<std::size_t>(claim)].outcome), expected);
    }

    void badOptionsAreRefused_data()
    {
        QTest::addColumn<double>("scale");
        QTest::addColumn<QString>("out");
        QTest::newRow("zero scale") << 0.0 << "x";
        QTest::newRow("negative scale") << -1.0 << "x";
        QTest::newRow("NaN scale") << double(NAN) << "x";
        QTest::newRow("no out dir") << 1.0 << "";
    }
    void badOptionsAreRefused()
    {
        QFETCH(double, scale);
        QFETCH(QString, out);
        report::ReproduceOptions o;
        o.outDir = out;
        o.durationScale = scale;
        const auto why = report::checkOptions(o);
        QVERIFY(why.has_value());
        QVERIFY2(why->contains(out.isEmpty() ? "--out" : "--duration-scale"), qPrintable(*why));
    }

    void badSettingsAreRefused_data()
    {
        QTest::addColumn<int>("change");
        QTest::addColumn<QString>("named");
        QTest::newRow("two settings with one id") << 0 << "appears twice";
        QTest::newRow("an id that is a path") << 1 << "../x";
        QTest::newRow("S_scale 0") << 2 << "S_scale";
        QTest::newRow("no settings") << 3 << "no settings";
    }
    void badSettingsAreRefused()
    {
        QFETCH(int, change);
        QFETCH(QString, named);
        report::ReproduceOptions o;
        o.outDir = "x";
        QVERIFY(!report::checkOptions(o));  // the standard plan is fine
        switch (change) {
            case 0:
                o.settings.push_back(o.settings.front());
                break;
            case 1:
                o.settings.front().id = "../x";
                break;
            case 2:
                o.settings.front().sScale = 0.0;
                break;
            case 3:
                o.settings.clear();
                break;
        }
        const auto why = report::checkOptions(o);
        QVERIFY(why.has_value());
        QVERIFY2(why->contains(named), qPrintable(*why));
    }
};

QTEST_APPLESS_MAIN(TestReproduce)
#include "tst_reproduce.moc"
