// SPDX-License-Identifier: MIT
// sim/Signals: the catalogue of what a sample carries, against the CSV layout the README
// documents (t, x1..x2n, u, s1..sn, Sn, S1..S(n−1), eta, u_eq, u_reach, u_switch, u_mismatch, d1..dn)
// and against a sample whose every field holds a different, hand-chosen number.
#include "sim/Signals.h"

#include <QtTest>

#include <algorithm>

using namespace hsmc::core;

class TestSignals : public QObject {
    Q_OBJECT
private slots:
    void catalogueFollowsTheDocumentedColumns_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::addColumn<QString>("ids");
        QTest::newRow("pendubot") << "pendubot"
                                  << "x1 x2 x3 x4 u s1 s2 Sn S1 eta u_eq u_reach u_switch u_mismatch d1 d2";
        QTest::newRow("cart double pendulum")
            << "cart-double-pendulum"
            << "x1 x2 x3 x4 x5 x6 u s1 s2 s3 Sn S1 S2 eta u_eq u_reach u_switch u_mismatch d1 d2 d3";
    }
    void catalogueFollowsTheDocumentedColumns()
    {
        QFETCH(QString, plant);
        QFETCH(QString, ids);
        const auto catalog = signalCatalog(*makePlant(plant.toStdString()));
        QStringList got;
        for (const SignalInfo& s : catalog) got << QString::fromStdString(s.id);
        QCOMPARE(got.join(' '), ids);
        for (const SignalInfo& s : catalog) QVERIFY2(!s.label.empty(), s.id.c_str());
        QCOMPARE(findSignal(catalog, "u"), static_cast<int>(got.indexOf("u")));
        QCOMPARE(findSignal(catalog, "nope"), -1);
    }

    void unitsFollowThePlant()
    {
        const auto cart = signalCatalog(*makePlant("cart-double-pendulum"));
        const auto unit = [&](const char* id) { return QString::fromStdString(cart[findSignal(cart, id)].unit); };
        QCOMPARE(unit("x1"), QString("rad"));
        QCOMPARE(unit("x6"), QString("m/s"));
        QCOMPARE(unit("u"), QString("N"));      // a force on the cart
        QCOMPARE(unit("s3"), QString("m/s"));   // s3 = c3 x5 + x6
        QCOMPARE(unit("d3"), QString("m/s²"));  // d3 adds to x6'
        QCOMPARE(unit("Sn"), QString());        // mixes rad/s and m/s through the alpha_i
        const auto pendubot = signalCatalog(*makePlant("pendubot"));
        QCOMPARE(QString::fromStdString(pendubot[findSignal(pendubot, "u")].unit), QString("N·m"));
        QCOMPARE(QString::fromStdString(pendubot[findSignal(pendubot, "Sn")].unit), QString("rad/s"));
    }

    void thePlotsRecordTheMismatchAlwaysAndYOnlyForARealPlant()
    {
        // The Pendubot (n = 2): what the controller saw is y1..y4, one per state; d_eff, D and
        // u_applied are plotted whether or not the run starts on a real plant.
        const auto plant = makePlant("pendubot");
        const auto ids = [](const std::vector<SignalInfo>& c) {
            std::vector<std::string> out;
            for (const SignalInfo& s : c) out.push_back(s.id);
            return out;
        };
        const auto has = [](const std::vector<std::string>& v, const char* id) {
            return std::find(v.begin(), v.end(), id) != v.end();
        };
        const auto ideal = ids(plotSignals(*plant, false));
        const auto real = ids(plotSignals(*plant, true));
        for (const char* id : {"x1", "u", "Sn", "u_applied", "d_eff", "D"}) {
            QVERIFY2(has(ideal, id), id);
            QVERIFY2(has(real, id), id);
        }
        for (const char* id : {"y1", "y2", "y3", "y4"}) {
            QVERIFY2(!has(ideal, id), id);
            QVERIFY2(has(real, id), id);
        }
        QCOMPARE(real.size(), ideal.size() + 4);
        QCOMPARE(real, ids(signalCatalog(*plant, true)));
    }

    void valuesComeFromTheirFields()
    {
        Sample s;
        for (int j = 0; j < kMaxStates; ++j) s.x[j] = 10.0 + j;
        s.control.u = 1.5;
        s.control.uEquivalent = 2.5;
        s.control.uReaching = 3.5;
        s.control.uSwitching = 4.5;
        s.control.uMismatch = 5.5;
        s.control.eta = 6.5;
        for (int i = 0; i < kMaxSubsystems; ++i) {
            s.control.surfaces.s[i] = 20.0 + i;
            s.control.surfaces.layers[i] = 30.0 + i;
            s.d[i] = 40.0 + i;
        }
        s.control.surfaces.Sn = 7.5;
        const auto catalog = signalCatalog(*makePlant("cart-double-pendulum"));
        const std::map<std::string, double> expected{
            {"x1", 10},        {"x4", 13},          {"x6", 15}, {"u", 1.5},   {"s1", 20},    {"s3", 22},
            {"Sn", 7.5},       {"S1", 30},          {"S2", 31}, {"eta", 6.5}, {"u_eq", 2.5}, {"u_reach", 3.5},
            {"u_switch", 4.5}, {"u_mismatch", 5.5}, {"d1", 40}, {"d3", 42}};
        for (const auto& [id, v] : expected) {
            const int i = findSignal(catalog, id);
            QVERIFY2(i >= 0, id.c_str());
            QCOMPARE(signalValue(s, catalog[i]), v);
        }
    }
};

QTEST_APPLESS_MAIN(TestSignals)
#include "tst_signals.moc"
