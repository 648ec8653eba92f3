// SPDX-License-Identifier: MIT
// The README's verdict table cannot drift from what `hsmc-cli reproduce` computes: the real
// executable reproduces the paper at full length (small figures, into a temporary folder — the
// build never writes into the source tree), and every row of the README's table must give, for
// both settings, the verdict its claims.json gives. The residual chattering the method predicts
// is checked on the same runs against numbers worked by hand from the paper's gains.
#include "CliRun.h"

#include <QFile>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace {

struct Row {
    QString defaultCell, paperLikeCell;
};

// The README's rows "| P1 | … | default | paper-like |", by claim id.
QHash<QString, Row> readmeRows()
{
    QFile f(QStringLiteral(HSMC_README_PATH));
    if (!f.open(QIODevice::ReadOnly)) return {};
    static const QRegularExpression row(QStringLiteral(R"(^\| ([PGDC]\d) \|(.*)\|\s*$)"));
    QHash<QString, Row> rows;
    for (const QString& line : QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'))) {
        const auto m = row.match(line);
        if (!m.hasMatch()) continue;
        const QStringList cells = m.captured(2).split(QStringLiteral(" | "));
        if (cells.size() < 3) continue;
        rows.insert(m.captured(1), {cells[cells.size() - 2].trimmed(), cells.last().trimmed()});
    }
    return rows;
}

// The verdict a README cell states: its first bold span.
QString boldOf(const QString& cell)
{
    static const QRegularExpression bold(QStringLiteral(R"(\*\*([^*]+)\*\*)"));
    const auto m = bold.match(cell);
    return m.hasMatch() ? m.captured(1) : QString();
}

}  // namespace

class TestReadmeVerdicts : public QObject {
    Q_OBJECT

    QJsonArray claims_;

private slots:
    void initTestCase()
    {
        QTemporaryDir tmp;
        QVERIFY(tmp.isValid());
        const QString out = tmp.filePath(QStringLiteral("paper"));
        const auto r = hsmc::test::runCli(
            {"reproduce", "--out", out, "--quiet", "--no-svg", "--width", "300", "--height", "200"}, 600'000);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QFile f(out + QStringLiteral("/claims.json"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        claims_ = QJsonDocument::fromJson(f.readAll()).array();
        QCOMPARE(claims_.size(), 48);  // 24 claims × 2 settings
    }

    void readmeTableEqualsTheReproduction()
    {
        const auto rows = readmeRows();
        QCOMPARE(rows.size(), 24);
        for (const auto& item : claims_) {
            const QJsonObject c = item.toObject();
            const QString id = c["id"].toString(), setting = c["setting"].toString();
            QVERIFY2(rows.contains(id), qPrintable(id + " has no row in the README's table"));
            const QString cell = setting == "default" ? rows[id].defaultCell : rows[id].paperLikeCell;
            // verdict_text: "partly (faster than the paper)", or "… — differs between seeds: …".
            const QString computed = c["verdict_text"].toString().section(QStringLiteral(" — "), 0, 0);
            QVERIFY2(boldOf(cell) == computed,
                     qPrintable(QString("README %1 (%2) says '%3', the reproduction '%4'")
                                    .arg(id, setting, boldOf(cell), c["verdict_text"].toString())));
            QCOMPARE(cell.contains(QStringLiteral("seeds differ")), !c["seeds_agree"].toBool());
        }
    }

    // The square wave the switching terms leave in u, with amplitude
    //   HRSMC: (eta + D) / |sum alpha_i b_i(0)|,  HRFSMC k1 = 0.01 with mismatch sgn: D / |…|,
    //   paper-like (mismatch none): HRSMC eta / |…|,
    // D = sum |alpha_i| dbar_i. Pendubot: alpha = (1.826, 1), b(0) = (44.872, −85.087), eta = 1.427,
    // dbar = 0.2: |sum alpha b| = 3.151, D = 0.5652. Cart: alpha = (0.819·0.317, 0.317, 1),
    // b(0) = (13.333, −10, 0.778), eta = 8.691: |sum alpha b| = 1.0694, D = 0.3153. The RMS of u
    // over the last second is that amplitude to within 5 % (the disturbance moves the mean).
    void residualChatteringIsThePredictedSquareWave_data()
    {
        QTest::addColumn<QString>("id");
        QTest::addColumn<QString>("setting");
        QTest::addColumn<int>("check");
        QTest::addColumn<bool>("hrsmc");
        QTest::addColumn<double>("amplitude");
        QTest::newRow("Pendubot HRSMC, default") << "P3"
                                                 << "default" << 0 << true << (1.427 + 0.5652) / 3.151;
        QTest::newRow("Pendubot HRFSMC, default") << "P3"
                                                  << "default" << 0 << false << 0.5652 / 3.151;
        QTest::newRow("Pendubot HRSMC, paper-like") << "P3"
                                                    << "paper-like" << 0 << true << 1.427 / 3.151;
        QTest::newRow("cart HRSMC, default") << "D2"
                                             << "default" << 0 << true << (8.691 + 0.3153) / 1.0694;
        QTest::newRow("cart HRFSMC, default") << "D2"
                                              << "default" << 0 << false << 0.3153 / 1.0694;
        QTest::newRow("cart HRSMC, paper-like") << "D2"
                                                << "paper-like" << 0 << true << 8.691 / 1.0694;
    }
    void residualChatteringIsThePredictedSquareWave()
    {
        QFETCH(QString, id);
        QFETCH(QString, setting);
        QFETCH(int, check);
        QFETCH(bool, hrsmc);
        QFETCH(double, amplitude);
        int seen = 0;
        for (const auto& item : claims_) {
            const QJsonObject c = item.toObject();
            if (c["id"].toString() != id || c["setting"].toString() != setting) continue;
            for (const auto& m : c["measured"].toArray()) {
                const QJsonObject k = m.toObject()["checks"].toArray().at(check).toObject();
                const double rms = k[hrsmc ? "against" : "value"].toDouble();
                QVERIFY2(std::abs(rms - amplitude) <= 0.05 * amplitude,
                         qPrintable(QString("seed %1: RMS %2, predicted %3")
                                        .arg(m.toObject()["seed"].toInt())
                                        .arg(rms)
                                        .arg(amplitude)));
                ++seen;
            }
        }
        QCOMPARE(seen, 5);  // seeds 1–5
    }
};

QTEST_GUILESS_MAIN(TestReadmeVerdicts)
#include "tst_readmeverdicts.moc"
