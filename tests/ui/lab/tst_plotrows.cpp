// SPDX-License-Identifier: MIT
// PlotRows: the default rows of each plant (positions, u, the surfaces) as lists of signal ids of
// the plant's catalogue, with their axis titles and captions; the short names of signals.
#include "PlotRows.h"

#include "plants/Plant.h"
#include "sim/Signals.h"

#include <QtTest>

using namespace hsmc;
using hsmc::ui::PlotRow;

namespace {
std::vector<std::string> ids(std::initializer_list<const char*> list)
{
    return {list.begin(), list.end()};
}
}  // namespace

class TestPlotRows : public QObject {
    Q_OBJECT
private slots:
    void thePendubotsRows()
    {
        const auto plant = core::makePlant("pendubot");
        const std::vector<PlotRow> rows = ui::defaultPlotRows(*plant);
        QCOMPARE(rows.size(), std::size_t{4});
        QCOMPARE(rows[0].signalIds, ids({"x1"}));
        QCOMPARE(rows[1].signalIds, ids({"x3"}));
        QCOMPARE(rows[2].signalIds, ids({"u"}));
        QCOMPARE(rows[3].signalIds, ids({"s1", "s2", "Sn"}));
        QCOMPARE(rows[0].yTitle, QStringLiteral("x₁ (rad)"));
        QCOMPARE(rows[1].yTitle, QStringLiteral("x₃ (rad)"));
        QCOMPARE(rows[2].yTitle, QStringLiteral("u (N·m)"));
        // A torque on joint 1 (the Pendubot's actuated joint), said by the plant, not by a unit.
        QCOMPARE(rows[2].caption, QStringLiteral("u: torque on joint 1"));
        QCOMPARE(rows[3].yTitle, QStringLiteral("s, Sₙ (rad/s)"));  // both rates in rad/s
        QCOMPARE(rows[3].caption, QStringLiteral("sliding surfaces"));
        QCOMPARE(rows[0].caption, QString::fromStdString(plant->stateName(0)));
    }

    void theCartsRows()
    {
        const auto plant = core::makePlant("cart-double-pendulum");
        const std::vector<PlotRow> rows = ui::defaultPlotRows(*plant);
        QCOMPARE(rows.size(), std::size_t{5});
        QCOMPARE(rows[2].signalIds, ids({"x5"}));
        QCOMPARE(rows[2].yTitle, QStringLiteral("x₅ (m)"));  // the cart's position
        QCOMPARE(rows[3].yTitle, QStringLiteral("u (N)"));
        QCOMPARE(rows[3].caption, QStringLiteral("u: force on the cart"));
        QCOMPARE(rows[4].signalIds, ids({"s1", "s2", "s3", "Sn"}));
        // rad/s and m/s mixed in S_n: no single unit.
        QCOMPARE(rows[4].yTitle, QStringLiteral("s, Sₙ (SI)"));
    }

    void everyDefaultIdIsInTheCatalogue_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::newRow("pendubot") << "pendubot";
        QTest::newRow("cart") << "cart-double-pendulum";
    }
    void everyDefaultIdIsInTheCatalogue()
    {
        QFETCH(QString, plant);
        const auto p = core::makePlant(plant.toStdString());
        const auto catalog = core::signalCatalog(*p);
        int positions = 0;
        for (const PlotRow& row : ui::defaultPlotRows(*p)) {
            for (const std::string& id : row.signalIds) QVERIFY2(core::findSignal(catalog, id) >= 0, id.c_str());
            positions += ui::isPositionRow(row, catalog) ? 1 : 0;
        }
        QCOMPARE(positions, p->subsystems());
    }

    void signalSymbols_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addColumn<QString>("symbol");
        QTest::newRow("x1") << "x1"
                            << "x₁";
        QTest::newRow("x6") << "x6"
                            << "x₆";
        QTest::newRow("u") << "u"
                           << "u";
        QTest::newRow("s3") << "s3"
                            << "s₃";
        QTest::newRow("Sn") << "Sn"
                            << "Sₙ";
        QTest::newRow("S2") << "S2"
                            << "S₂";
        QTest::newRow("eta") << "eta"
                             << "η";
        QTest::newRow("d1") << "d1"
                            << "d₁";
        QTest::newRow("u_eq") << "u_eq"
                              << "u_eq";
    }
    void signalSymbols()
    {
        QFETCH(QString, id);
        QFETCH(QString, symbol);
        const auto catalog = core::signalCatalog(*core::makePlant("cart-double-pendulum"));
        const int k = core::findSignal(catalog, id.toStdString());
        QVERIFY(k >= 0);
        QCOMPARE(ui::signalSymbol(catalog[static_cast<std::size_t>(k)]), symbol);
    }
};

QTEST_APPLESS_MAIN(TestPlotRows)
#include "tst_plotrows.moc"
