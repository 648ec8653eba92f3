// SPDX-License-Identifier: MIT
// Every plant the lab knows under every controller, through the real `hsmc-cli run` from the
// plant's default case (disturbance on): the run finishes (exit 0) and the trace it writes shows
// the plant balanced — judged from the trace's own samples, not from the CLI's settling metric:
// over the last second every position stays within a band of upright and every rate is small.
// And `hsmc-cli bounds` answers for every plant. The lists of plants and controllers come from
// the registries, so a plant or controller added later is checked without editing this test.
#include "CliRun.h"
#include "CsvFile.h"
#include "control/ControllerKind.h"
#include "plants/Plant.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace {

using hsmc::test::numericColumn;
using hsmc::test::readTable;
using hsmc::test::runCli;

// Balanced: positions within 0.02 (rad or m) and rates within 0.2 (rad/s or m/s) of zero over
// the last second. The disturbance is ±0.1 on each acceleration, so a balanced plant under a
// working controller sits far inside both (the paper's Pendubot: below 1e-3 rad).
constexpr double kPositionBand = 0.02;
constexpr double kRateBand = 0.2;

}  // namespace

class TestCliPlants : public QObject {
    Q_OBJECT
private slots:
    void everyPlantSettlesUnderEveryController_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::addColumn<QString>("controller");
        for (const std::string& p : hsmc::core::plantIds())
            for (const auto& k : hsmc::core::controllerKinds()) {
                const QString row = QString::fromStdString(p) + " " + QString::fromLatin1(k.id.data(), k.id.size());
                QTest::newRow(row.toUtf8().constData())
                    << QString::fromStdString(p) << QString::fromLatin1(k.id.data(), k.id.size());
            }
    }
    void everyPlantSettlesUnderEveryController()
    {
        QFETCH(QString, plant);
        QFETCH(QString, controller);
        QTemporaryDir dir;
        const QString csv = dir.filePath("trace.csv");
        const auto r = runCli({"run", "--plant", plant, "--controller", controller, "--csv", csv});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const auto table = readTable(csv);
        const int n = hsmc::core::makePlant(plant.toStdString())->subsystems();
        const int tCol = numericColumn(table, "t");
        QVERIFY(tCol >= 0);
        QVERIFY(!table.rows.empty());
        const double tEnd = table.rows.back()[tCol];
        QVERIFY2(tEnd >= 2.0, "the default case runs for at least 2 s");
        int checked = 0;
        for (const auto& row : table.rows) {
            if (row[tCol] < tEnd - 1.0) continue;
            ++checked;
            for (int j = 1; j <= 2 * n; ++j) {
                const int c = numericColumn(table, "x" + std::to_string(j));
                QVERIFY(c >= 0);
                const double band = j % 2 == 1 ? kPositionBand : kRateBand;
                if (!(std::abs(row[c]) <= band))
                    QFAIL(qPrintable(QString("x%1 = %2 at t = %3 s: outside ±%4 in the last second")
                                         .arg(j)
                                         .arg(row[c])
                                         .arg(row[tCol])
                                         .arg(band)));
            }
        }
        QVERIFY(checked >= 100);  // the last second holds samples at Ts = 1 ms (or coarser decimation)
    }

    void boundsCoversEveryPlant()
    {
        for (const std::string& p : hsmc::core::plantIds()) {
            const auto r = runCli({"bounds", "--plant", QString::fromStdString(p)});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            // One bound c_i0 per subsystem, printed as "c<i>_0 = <value>".
            const int n = hsmc::core::makePlant(p)->subsystems();
            for (int i = 1; i <= n; ++i)
                QVERIFY2(r.out.contains(QStringLiteral("c%1_0 = ").arg(i).toUtf8()),
                         (p + ": " + r.out.toStdString()).c_str());
        }
    }
};

QTEST_GUILESS_MAIN(TestCliPlants)
#include "tst_cli_plants.moc"
