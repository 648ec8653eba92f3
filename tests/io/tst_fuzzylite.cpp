// SPDX-License-Identifier: MIT
// The exported fuzzy gain checked by a tool nobody here wrote: the command line of Debian's
// fuzzylite 6 reads the .fis or .fll file, evaluates it at 1,001 values of S_n across the
// universe and past both shoulders (-d points.fld -of fld -decimals 17), and its eta(S_n) must
// equal core::FuzzyGain::eta to 1e-9 — for the default sets and for edited, asymmetric ones.
// A hand-written .fll with fuzzylite's Ramp as shoulders is evaluated too: what the lab reads
// from it must be what fuzzylite computes from it.
//
// fuzzylite compares numbers with an absolute tolerance of 1e-6 (fl::fuzzylite::macheps): within
// 1e-6 of a breakpoint it takes the membership as exactly 0 or 1, and it drops rules activated
// below 1e-6. The lab does not round. So each grid is checked to keep clear of the breakpoints by
// more than that (or to sit exactly on one); a grid that does not is a failure of the test's
// data, not skipped silently.
//
// Skipped, with a message naming the missing program, where fuzzylite is not installed
// (./packaging/bootstrap.sh test installs it).
#include "control/FuzzyGain.h"
#include "io/FuzzyGainFile.h"

#include <QFile>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace hsmc::core;

Q_DECLARE_METATYPE(FuzzyFileFormat)

namespace {

constexpr int kPoints = 1001;
constexpr double kTolerance = 1e-9;

struct Case {
    FuzzyParams f;
    double sScale = 1.0;
};

Case caseNamed(const QString& name)
{
    Case c;
    if (name == QLatin1String("edited")) {
        c.sScale = 0.37;
        c.f.peaks = {-1.2, -0.8, -0.25, 0.1, 0.3, 0.75, 1.1};
        c.f.centres = {1.3, 0.9, 0.2, 0.05, 0.4, 0.6, 1.5};
        c.f.k1 = 2.5;
    } else if (name == QLatin1String("wide")) {
        c.sScale = 4.0;
        c.f.peaks = {-0.9, -0.5, -0.45, 0.0, 0.2, 0.65, 1.0};
        c.f.centres = {0.8, 0.7, 0.1, 0.0, 0.3, 0.9, 1.2};
        c.f.k1 = 0.01;
    }
    return c;
}

// 1,001 values of S_n spanning 1.6 times the outermost peak on both sides: the universe and the
// shoulders beyond it.
std::vector<double> grid(const Case& c)
{
    const double span = 1.6 * c.sScale * std::max(std::abs(c.f.peaks.front()), std::abs(c.f.peaks.back()));
    std::vector<double> s(kPoints);
    for (int i = 0; i < kPoints; ++i) s[i] = -span + 2.0 * span * i / (kPoints - 1);
    return s;
}

// Why a point is too close to a breakpoint for fuzzylite's 1e-6 tolerance, or empty.
QString tooClose(const Case& c, const std::vector<double>& points)
{
    double width = INFINITY;
    for (int j = 1; j < kFuzzySets; ++j) width = std::min(width, c.sScale * (c.f.peaks[j] - c.f.peaks[j - 1]));
    const double clear = 2e-6 * std::max(1.0, width);  // twice fuzzylite's window
    for (double S : points)
        for (double p : c.f.peaks) {
            const double d = std::abs(S - p * c.sScale);
            if (d != 0.0 && d < clear)
                return QStringLiteral("S = %1 is %2 from the breakpoint %3")
                    .arg(S, 0, 'g', 17)
                    .arg(d)
                    .arg(p * c.sScale);
        }
    return {};
}

QString fuzzyliteProgram()
{
    return QStandardPaths::findExecutable(QStringLiteral("fuzzylite"));
}

// Runs fuzzylite on the file at the points; (S_n, eta) as it printed them, or an error.
QString evaluate(const QString& file, FuzzyFileFormat format, const std::vector<double>& points,
                 std::vector<std::pair<double, double>>& rows)
{
    const QString dir = QFileInfo(file).absolutePath();
    QFile fld(dir + QStringLiteral("/points.fld"));
    if (!fld.open(QIODevice::WriteOnly)) return QStringLiteral("cannot write points.fld");
    fld.write("Sn\n");
    for (double S : points) fld.write(QByteArray::number(S, 'g', 17) + '\n');
    fld.close();
    const QString out = dir + QStringLiteral("/out.fld");
    QProcess p;
    p.start(fuzzyliteProgram(),
            {QStringLiteral("-i"), file, QStringLiteral("-if"), QString::fromLatin1(FuzzyGainFile::name(format).data()),
             QStringLiteral("-o"), out, QStringLiteral("-of"), QStringLiteral("fld"), QStringLiteral("-d"),
             fld.fileName(), QStringLiteral("-decimals"), QStringLiteral("17")});
    if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return QStringLiteral("fuzzylite failed (%1): %2").arg(p.exitCode()).arg(QString::fromLocal8Bit(p.readAll()));
    QFile result(out);
    if (!result.open(QIODevice::ReadOnly)) return QStringLiteral("fuzzylite wrote no out.fld");
    const QList<QByteArray> lines = result.readAll().split('\n');
    if (lines.isEmpty() || lines.first().simplified() != "Sn eta")
        return QStringLiteral("unexpected header '%1'").arg(QString::fromLatin1(lines.value(0)));
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QList<QByteArray> w = lines[i].simplified().split(' ');
        if (w.size() == 1 && w[0].isEmpty()) continue;
        bool ok1 = false, ok2 = false;
        if (w.size() != 2) return QStringLiteral("line %1: '%2'").arg(i + 1).arg(QString::fromLatin1(lines[i]));
        rows.emplace_back(w[0].toDouble(&ok1), w[1].toDouble(&ok2));
        if (!ok1 || !ok2) return QStringLiteral("line %1: '%2'").arg(i + 1).arg(QString::fromLatin1(lines[i]));
    }
    return {};
}

// Compares fuzzylite's eta with the lab's at every point; empty when all agree to kTolerance.
QString compare(const Case& c, const std::vector<double>& points, const std::vector<std::pair<double, double>>& rows,
                double& worst)
{
    if (rows.size() != points.size())
        return QStringLiteral("fuzzylite gave %1 rows for %2 points").arg(rows.size()).arg(points.size());
    worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (std::abs(rows[i].first - points[i]) > 1e-15 * std::max(1.0, std::abs(points[i])))
            return QStringLiteral("row %1 is S = %2, expected %3")
                .arg(i)
                .arg(rows[i].first, 0, 'g', 17)
                .arg(points[i], 0, 'g', 17);
        const double lab = FuzzyGain::eta(c.f, c.sScale, points[i]);
        const double d = std::abs(rows[i].second - lab);
        worst = std::max(worst, d);
        if (!(d <= kTolerance))
            return QStringLiteral("S = %1: fuzzylite %2, the lab %3")
                .arg(points[i], 0, 'g', 17)
                .arg(rows[i].second, 0, 'g', 17)
                .arg(lab, 0, 'g', 17);
    }
    return {};
}

}  // namespace

class TestFuzzylite : public QObject {
    Q_OBJECT
private slots:
    void init();
    void exportEvaluatesLikeTheLab_data();
    void exportEvaluatesLikeTheLab();
    void rampShouldersReadAsFuzzyliteEvaluatesThem();
};

void TestFuzzylite::init()
{
    if (fuzzyliteProgram().isEmpty())
        QSKIP(
            "the program 'fuzzylite' (Debian package fuzzylite) is not installed: "
            "apt-get install fuzzylite, or run ./packaging/bootstrap.sh test");
}

void TestFuzzylite::exportEvaluatesLikeTheLab_data()
{
    QTest::addColumn<FuzzyFileFormat>("format");
    QTest::addColumn<QString>("name");
    for (auto [fmt, ext] : {std::pair{FuzzyFileFormat::Fis, "fis"}, std::pair{FuzzyFileFormat::Fll, "fll"}})
        for (const char* name : {"default", "edited", "wide"})
            QTest::addRow("%s, %s", ext, name) << fmt << QString::fromLatin1(name);
}

void TestFuzzylite::exportEvaluatesLikeTheLab()
{
    QFETCH(FuzzyFileFormat, format);
    QFETCH(QString, name);
    const Case c = caseNamed(name);
    const auto points = grid(c);
    const QString close = tooClose(c, points);
    QVERIFY2(close.isEmpty(), qPrintable(QStringLiteral("test data: ") + close));
    // Past both shoulders and on the universe: a fair share of each.
    const double lo = c.f.peaks.front() * c.sScale, hi = c.f.peaks.back() * c.sScale;
    QVERIFY(std::count_if(points.begin(), points.end(), [&](double S) { return S < lo; }) > 100);
    QVERIFY(std::count_if(points.begin(), points.end(), [&](double S) { return S > hi; }) > 100);

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto text = FuzzyGainFile::write(c.f, c.sScale, format);
    QVERIFY(text);
    const QString file =
        dir.filePath(QStringLiteral("gain.") + QString::fromLatin1(FuzzyGainFile::name(format).data()));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text->data(), qint64(text->size()));
    f.close();

    std::vector<std::pair<double, double>> rows;
    const QString failed = evaluate(file, format, points, rows);
    QVERIFY2(failed.isEmpty(), qPrintable(failed));
    double worst = 0.0;
    const QString differs = compare(c, points, rows, worst);
    QVERIFY2(differs.isEmpty(), qPrintable(differs));
    qInfo("%s: largest |eta_fuzzylite - eta_lab| over %d points = %.3g", qPrintable(name), kPoints, worst);
}

void TestFuzzylite::rampShouldersReadAsFuzzyliteEvaluatesThem()
{
    // Written by hand as a fuzzylite user would: Ramp shoulders, S_scale 0.5, k1 3.
    const char* fll = R"(Engine: ramps
InputVariable: Sn
  range: -0.5 0.5
  term: A Ramp -0.3 -0.45
  term: B Triangle -0.45 -0.3 -0.1
  term: C Triangle -0.3 -0.1 0.0
  term: D Triangle -0.1 0.0 0.05
  term: E Triangle 0.0 0.05 0.2
  term: F Triangle 0.05 0.2 0.4
  term: G Ramp 0.2 0.4
OutputVariable: eta
  range: 0 3
  defuzzifier: WeightedAverage
  term: A Constant 3.0
  term: B Constant 2.1
  term: C Constant 0.6
  term: D Constant 0.0
  term: E Constant 0.9
  term: F Constant 1.5
  term: G Constant 2.7
RuleBlock:
  activation: General
  rule: if Sn is G then eta is G
  rule: if Sn is A then eta is A
  rule: if Sn is B then eta is B
  rule: if Sn is C then eta is C
  rule: if Sn is D then eta is D
  rule: if Sn is E then eta is E
  rule: if Sn is F then eta is F
)";
    const auto read = FuzzyGainFile::read(fll, FuzzyFileFormat::Fll);
    QVERIFY2(read.ok(), read.message().c_str());
    QCOMPARE(read.sScale, 0.5);
    QCOMPARE(read.fuzzy.k1, 3.0);
    QCOMPARE(read.fuzzy.peaks[0], -0.9);   // -0.45 / 0.5
    QCOMPARE(read.fuzzy.centres[6], 0.9);  // 2.7 / 3
    const Case c{read.fuzzy, read.sScale};
    const auto points = grid(c);
    const QString close = tooClose(c, points);
    QVERIFY2(close.isEmpty(), qPrintable(QStringLiteral("test data: ") + close));

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("ramps.fll"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(fll);
    f.close();
    std::vector<std::pair<double, double>> rows;
    const QString failed = evaluate(file, FuzzyFileFormat::Fll, points, rows);
    QVERIFY2(failed.isEmpty(), qPrintable(failed));
    double worst = 0.0;
    const QString differs = compare(c, points, rows, worst);
    QVERIFY2(differs.isEmpty(), qPrintable(differs));
}

QTEST_GUILESS_MAIN(TestFuzzylite)
#include "tst_fuzzylite.moc"
