// SPDX-License-Identifier: MIT
// HRFSMC's fuzzy gain as .fis / .fll text (core/io/FuzzyGainFile): export → import gives the
// same parameters bit for bit (also for the numbers whose product with S_scale or k1 cannot be
// divided back in double precision); the written lines are the ones the two formats define
// (worked by hand from the formats, with products that are exact); hand-written files with the
// lab's structure are read to the values they state; files with another structure are refused
// with the line and what differs. fuzzylite itself evaluates the exports in tst_fuzzylite.
#include "control/FuzzyGain.h"
#include "io/FuzzyGainFile.h"

#include <QRegularExpression>
#include <QtTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

using namespace hsmc::core;

Q_DECLARE_METATYPE(FuzzyFileFormat)

namespace {

struct Case {
    FuzzyParams f;
    double sScale;
};

Case edited()
{
    // Asymmetric peaks, uneven centres, k1 and S_scale whose products are not exact.
    Case c{{}, 0.37};
    c.f.peaks = {-1.2, -0.8, -0.25, 0.1, 0.3, 0.75, 1.1};
    c.f.centres = {1.3, 0.9, 0.2, 0.05, 0.4, 0.6, 1.5};
    c.f.k1 = 2.5;
    return c;
}

bool sameBits(double a, double b)
{
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

QString diff(const Case& want, const FuzzyGainImport& got)
{
    if (!got.ok()) return QString::fromStdString("refused: " + got.message());
    QStringList d;
    if (!sameBits(got.sScale, want.sScale))
        d << QStringLiteral("S_scale %1 vs %2").arg(got.sScale, 0, 'g', 17).arg(want.sScale, 0, 'g', 17);
    if (!sameBits(got.fuzzy.k1, want.f.k1))
        d << QStringLiteral("k1 %1 vs %2").arg(got.fuzzy.k1, 0, 'g', 17).arg(want.f.k1, 0, 'g', 17);
    for (int j = 0; j < kFuzzySets; ++j) {
        if (!sameBits(got.fuzzy.peaks[j], want.f.peaks[j]))
            d << QStringLiteral("p%1 %2 vs %3")
                     .arg(j + 1)
                     .arg(got.fuzzy.peaks[j], 0, 'g', 17)
                     .arg(want.f.peaks[j], 0, 'g', 17);
        if (!sameBits(got.fuzzy.centres[j], want.f.centres[j]))
            d << QStringLiteral("y%1 %2 vs %3")
                     .arg(j + 1)
                     .arg(got.fuzzy.centres[j], 0, 'g', 17)
                     .arg(want.f.centres[j], 0, 'g', 17);
    }
    return d.join(QStringLiteral("; "));
}

QString roundTrip(const Case& c, FuzzyFileFormat format)
{
    std::string error;
    const auto text = FuzzyGainFile::write(c.f, c.sScale, format, &error);
    if (!text) return QString::fromStdString("not written: " + error);
    return diff(c, FuzzyGainFile::read(*text, format));
}

// A hand-written .fis with the lab's structure: S_scale = 1, k1 = 1, the default sets (Table 1).
const char* kFis = R"([System]
Name='hand'
Type='sugeno'
Version=2.0
NumInputs=1
NumOutputs=1
NumRules=7
AndMethod='min'
OrMethod='max'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='wtaver'

[Input1]
Name='Sn'
Range=[-1 1]
NumMFs=7
MF1='A':'trapmf',[-inf -inf -1 -0.667]
MF2='B':'trimf',[-1 -0.667 -0.333]
MF3='C':'trimf',[-0.667 -0.333 0]
MF4='D':'trimf',[-0.333 0 0.333]
MF5='E':'trimf',[0 0.333 0.667]
MF6='F':'trimf',[0.333 0.667 1]
MF7='G':'trapmf',[0.667 1 inf inf]

[Output1]
Name='eta'
Range=[0 1]
NumMFs=7
MF1='A':'constant',[1]
MF2='B':'constant',[0.667]
MF3='C':'constant',[0.333]
MF4='D':'constant',[0]
MF5='E':'constant',[0.333]
MF6='F':'constant',[0.667]
MF7='G':'constant',[1]

[Rules]
1, 1 (1) : 1
2, 2 (1) : 1
3, 3 (1) : 1
4, 4 (1) : 1
5, 5 (1) : 1
6, 6 (1) : 1
7, 7 (1) : 1
)";

// The same system in fuzzylite's language, as fuzzylite 6 writes it (three decimals).
const char* kFll = R"(Engine: hand
InputVariable: Sn
  enabled: true
  range: -1.000 1.000
  lock-range: false
  term: A Trapezoid -inf -inf -1.000 -0.667
  term: B Triangle -1.000 -0.667 -0.333
  term: C Triangle -0.667 -0.333 0.000
  term: D Triangle -0.333 0.000 0.333
  term: E Triangle 0.000 0.333 0.667
  term: F Triangle 0.333 0.667 1.000
  term: G Trapezoid 0.667 1.000 inf inf
OutputVariable: eta
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: none
  defuzzifier: WeightedAverage Automatic
  default: nan
  lock-previous: false
  term: A Constant 1.000
  term: B Constant 0.667
  term: C Constant 0.333
  term: D Constant 0.000
  term: E Constant 0.333
  term: F Constant 0.667
  term: G Constant 1.000
RuleBlock: rules
  enabled: true
  conjunction: none
  disjunction: none
  implication: none
  activation: General
  rule: if Sn is A then eta is A
  rule: if Sn is B then eta is B
  rule: if Sn is C then eta is C
  rule: if Sn is D then eta is D
  rule: if Sn is E then eta is E
  rule: if Sn is F then eta is F
  rule: if Sn is G then eta is G
)";

QString edit(const char* base, const QString& from, const QString& to)
{
    QString s = QString::fromUtf8(base);
    if (!s.contains(from)) qFatal("test data: '%s' is not in the base file", qPrintable(from));
    return s.replace(from, to);
}

}  // namespace

class TestFuzzyGainFile : public QObject {
    Q_OBJECT
private slots:
    void roundTripIsBitForBit_data();
    void roundTripIsBitForBit();
    void roundTripRandom();
    void writtenLines_data();
    void writtenLines();
    void handWrittenFilesRead_data();
    void handWrittenFilesRead();
    void refusals_data();
    void refusals();
    void invalidParametersAreNotWritten();
    void formatNames();
};

void TestFuzzyGainFile::roundTripIsBitForBit_data()
{
    QTest::addColumn<FuzzyFileFormat>("format");
    QTest::addColumn<int>("which");
    for (auto [fmt, name] : {std::pair{FuzzyFileFormat::Fis, "fis"}, std::pair{FuzzyFileFormat::Fll, "fll"}}) {
        QTest::addRow("%s: default (k1 0.01, S_scale 1)", name) << fmt << 0;
        QTest::addRow("%s: paper-like (k1 5, S_scale 0.001)", name) << fmt << 1;
        QTest::addRow("%s: edited, asymmetric", name) << fmt << 2;
        QTest::addRow("%s: extreme scales", name) << fmt << 3;
        QTest::addRow("%s: zero centres of both signs", name) << fmt << 4;
    }
}

void TestFuzzyGainFile::roundTripIsBitForBit()
{
    QFETCH(FuzzyFileFormat, format);
    QFETCH(int, which);
    Case c{{}, 1.0};
    if (which == 1) c.sScale = 0.001, c.f.k1 = 5.0;
    if (which == 2) c = edited();
    if (which == 3) {
        c.sScale = 3.7e-7;
        c.f.k1 = 1.9e6;
        c.f.peaks = {-1e-3, -7e-4, -1e-4, 1e-9, 2e-4, 0.3, 1e5};
    }
    if (which == 4) c.f.centres = {0.0, -0.0, 0.0, -0.0, 0.0, 0.7, 0.9};  // -0.0 is >= 0: allowed
    const QString d = roundTrip(c, format);
    QVERIFY2(d.isEmpty(), qPrintable(d));
}

void TestFuzzyGainFile::roundTripRandom()
{
    // Random systems; about one product in five cannot be divided back in double precision
    // (counted below, so the test is known to exercise the long form).
    std::mt19937_64 rng(20240613);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int hard = 0, failures = 0;
    QString first;
    for (int trial = 0; trial < 1500; ++trial) {
        Case c{{}, std::pow(10.0, -4.0 + 8.0 * u(rng))};
        c.f.k1 = std::pow(10.0, -3.0 + 5.0 * u(rng));
        double p = -2.0 * u(rng) - 0.1;
        for (int j = 0; j < kFuzzySets; ++j) {
            c.f.peaks[j] = p;
            p += 0.01 + u(rng);
            c.f.centres[j] = 3.0 * u(rng);
            hard += (c.f.peaks[j] * c.sScale) / c.sScale != c.f.peaks[j];
            hard += (c.f.centres[j] * c.f.k1) / c.f.k1 != c.f.centres[j];
        }
        for (auto format : {FuzzyFileFormat::Fis, FuzzyFileFormat::Fll}) {
            const QString d = roundTrip(c, format);
            if (!d.isEmpty() && failures++ == 0) first = QStringLiteral("trial %1: %2").arg(trial).arg(d);
        }
    }
    QVERIFY2(hard > 1000, qPrintable(QStringLiteral("only %1 hard numbers").arg(hard)));
    QVERIFY2(failures == 0, qPrintable(QStringLiteral("%1 failures; first %2").arg(failures).arg(first)));
}

void TestFuzzyGainFile::writtenLines_data()
{
    // Products that are exact in binary (·1, ·2, ·0.5) so each line can be written by hand.
    QTest::addColumn<FuzzyFileFormat>("format");
    QTest::addColumn<double>("sScale");
    QTest::addColumn<double>("k1");
    QTest::addColumn<QStringList>("lines");
    QTest::newRow("fis, S_scale 1, k1 1") << FuzzyFileFormat::Fis << 1.0 << 1.0
                                          << QStringList{"[System]",
                                                         "Type='sugeno'",
                                                         "NumInputs=1",
                                                         "NumOutputs=1",
                                                         "NumRules=7",
                                                         "DefuzzMethod='wtaver'",
                                                         "[Input1]",
                                                         "Name='Sn'",
                                                         "Range=[-1 1]",
                                                         "NumMFs=7",
                                                         "MF1='A':'trapmf',[-inf -inf -1 -0.667]",
                                                         "MF2='B':'trimf',[-1 -0.667 -0.333]",
                                                         "MF4='D':'trimf',[-0.333 0 0.333]",
                                                         "MF7='G':'trapmf',[0.667 1 inf inf]",
                                                         "[Output1]",
                                                         "Name='eta'",
                                                         "Range=[0 1]",
                                                         "MF2='B':'constant',[0.667]",
                                                         "MF4='D':'constant',[0]",
                                                         "[Rules]",
                                                         "1, 1 (1) : 1",
                                                         "7, 7 (1) : 1"};
    QTest::newRow("fis, S_scale 2, k1 0.5") << FuzzyFileFormat::Fis << 2.0 << 0.5
                                            << QStringList{"Range=[-2 2]",
                                                           "MF1='A':'trapmf',[-inf -inf -2 -1.334]",
                                                           "MF3='C':'trimf',[-1.334 -0.666 0]",
                                                           "Range=[0 0.5]",
                                                           "MF1='A':'constant',[0.5]",
                                                           "MF6='F':'constant',[0.3335]"};
    QTest::newRow("fll, S_scale 1, k1 1") << FuzzyFileFormat::Fll << 1.0 << 1.0
                                          << QStringList{"Engine: hrfsmc_eta",
                                                         "InputVariable: Sn",
                                                         "  range: -1 1",
                                                         "  lock-range: false",
                                                         "  term: A Trapezoid -inf -inf -1 -0.667",
                                                         "  term: B Triangle -1 -0.667 -0.333",
                                                         "  term: G Trapezoid 0.667 1 inf inf",
                                                         "OutputVariable: eta",
                                                         "  range: 0 1",
                                                         "  defuzzifier: WeightedAverage TakagiSugeno",
                                                         "  term: C Constant 0.333",
                                                         "  activation: General",
                                                         "  rule: if Sn is A then eta is A",
                                                         "  rule: if Sn is G then eta is G"};
}

void TestFuzzyGainFile::writtenLines()
{
    QFETCH(FuzzyFileFormat, format);
    QFETCH(double, sScale);
    QFETCH(double, k1);
    QFETCH(QStringList, lines);
    FuzzyParams f;
    f.k1 = k1;
    const auto text = FuzzyGainFile::write(f, sScale, format);
    QVERIFY(text.has_value());
    const QStringList got = QString::fromStdString(*text).split(QLatin1Char('\n'));
    for (const QString& l : lines)
        QVERIFY2(got.contains(l), qPrintable(l + QStringLiteral("\nin:\n") + got.join('\n')));
}

void TestFuzzyGainFile::handWrittenFilesRead_data()
{
    QTest::addColumn<FuzzyFileFormat>("format");
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("sScale");
    QTest::addColumn<double>("k1");
    QTest::addColumn<QVector<double>>("peaks");
    QTest::addColumn<QVector<double>>("centres");
    const QVector<double> p1{-1, -0.667, -0.333, 0, 0.333, 0.667, 1}, y1{1, 0.667, 0.333, 0, 0.333, 0.667, 1};
    QTest::newRow("fis, MATLAB style") << FuzzyFileFormat::Fis << QString::fromUtf8(kFis) << 1.0 << 1.0 << p1 << y1;
    QTest::newRow("fll, fuzzylite style") << FuzzyFileFormat::Fll << QString::fromUtf8(kFll) << 1.0 << 1.0 << p1 << y1;
    QTest::newRow("fis, CR LF, BOM, comments, Inf")
        << FuzzyFileFormat::Fis
        << QString(QChar(0xFEFF)) + QStringLiteral("% made by hand\n") +
               edit(kFis, "[-inf -inf -1 -0.667]", "[-Inf -Inf -1 -0.667]").replace("\n", "\r\n")
        << 1.0 << 1.0 << p1 << y1;
    // fuzzylite's own .fis export: Version=6.0, indices and weights written as decimals.
    QString fuzzyliteFis = edit(kFis, "Version=2.0", "Version=6.0");
    for (int j = 1; j <= 7; ++j)
        fuzzyliteFis.replace(QStringLiteral("%1, %1 (1) : 1").arg(j),
                             QStringLiteral("%1.000 , %1.000 (1.000) : 1").arg(j));
    QTest::newRow("fis, as fuzzylite exports it") << FuzzyFileFormat::Fis << fuzzyliteFis << 1.0 << 1.0 << p1 << y1;
    // S_scale 2 and k1 4: the file's S_n breakpoints are 2·p_j, its constants 4·y_j.
    QString scaled = edit(kFll, "range: -1.000 1.000", "range: -2 2");
    scaled.replace("term: A Trapezoid -inf -inf -1.000 -0.667", "term: A Ramp -1 -2")
        .replace("term: G Trapezoid 0.667 1.000 inf inf", "term: G Ramp 1 2")
        .replace("term: B Triangle -1.000 -0.667 -0.333", "term: B Triangle -2 -1 -0.5")
        .replace("term: C Triangle -0.667 -0.333 0.000", "term: C Triangle -1 -0.5 0")
        .replace("term: D Triangle -0.333 0.000 0.333", "term: D Triangle -0.5 0 0.5")
        .replace("term: E Triangle 0.000 0.333 0.667", "term: E Triangle 0 0.5 1")
        .replace("term: F Triangle 0.333 0.667 1.000", "term: F Triangle 0.5 1 2")
        .replace("range: 0.000 1.000", "range: 0 4")
        .replace("term: B Constant 0.667", "term: B Constant 3")
        .replace("term: F Constant 0.667", "term: F Constant 2")
        .replace("rule: if Sn is B then eta is B", "rule: if Sn is B then eta is B with 1.0  # weight spelled out")
        .replace("lock-previous: false", "lock-previous: true")
        .replace("aggregation: none", "aggregation: Maximum")
        .replace("implication: none", "implication: AlgebraicProduct");
    QTest::newRow("fll, Ramp shoulders, S_scale 2, k1 4")
        << FuzzyFileFormat::Fll << scaled << 2.0 << 4.0 << QVector<double>{-1, -0.5, -0.25, 0, 0.25, 0.5, 1}
        << QVector<double>{0.25, 0.75, 0.333 / 4, 0, 0.333 / 4, 0.5, 0.25};
}

void TestFuzzyGainFile::handWrittenFilesRead()
{
    QFETCH(FuzzyFileFormat, format);
    QFETCH(QString, text);
    QFETCH(double, sScale);
    QFETCH(double, k1);
    QFETCH(QVector<double>, peaks);
    QFETCH(QVector<double>, centres);
    const auto got = FuzzyGainFile::read(text.toStdString(), format);
    QVERIFY2(got.ok(), got.message().c_str());
    QCOMPARE(got.sScale, sScale);
    QCOMPARE(got.fuzzy.k1, k1);
    for (int j = 0; j < kFuzzySets; ++j) {
        QCOMPARE(got.fuzzy.peaks[j], peaks[j]);
        QCOMPARE(got.fuzzy.centres[j], centres[j]);
    }
}

void TestFuzzyGainFile::refusals_data()
{
    QTest::addColumn<FuzzyFileFormat>("format");
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("message");  // the whole message, or its start when it ends in "…"
    const auto fis = FuzzyFileFormat::Fis;
    const auto fll = FuzzyFileFormat::Fll;
    // Lines of kFis: 3 Type, 12 DefuzzMethod, 14 [Input1], 16 Range, 18–24 MF1–MF7, 26 [Output1],
    // 28 Range, 30–36 MF1–MF7, 7 NumRules, 38 [Rules], 39–45 the rules.
    QString five = edit(kFis, "NumMFs=7\nMF1='A':'trapmf'", "NumMFs=5\nMF1='A':'trapmf'");
    five.replace("MF6='F':'trimf',[0.333 0.667 1]\nMF7='G':'trapmf',[0.667 1 inf inf]\n", "");
    QTest::newRow("fis: 5 sets") << fis << five
                                 << "line 14: input 'Sn' has 5 membership functions, the lab's fuzzy gain has 7";
    QTest::newRow("fis: Mamdani, centroid")
        << fis << edit(kFis, "Type='sugeno'", "Type='mamdani'").replace("'wtaver'", "'centroid'")
        << "line 12: defuzzifier 'centroid' of a Mamdani system is not centre-average…";
    QTest::newRow("fis: wtsum") << fis << edit(kFis, "'wtaver'", "'wtsum'")
                                << "line 12: defuzzifier 'wtsum' is not centre-average…";
    QTest::newRow("fis: NumMFs disagrees")
        << fis << edit(kFis, "NumMFs=7\nMF1='A':'trapmf'", "NumMFs=6\nMF1='A':'trapmf'")
        << "line 17: NumMFs=6 but input 1 lists 7 membership functions";
    QTest::newRow("fis: Gaussian set") << fis
                                       << edit(kFis, "MF3='C':'trimf',[-0.667 -0.333 0]",
                                               "MF3='C':'gaussmf',[0.1 -0.333]")
                                       << "line 20: set 3 'C' is gaussmf [0.1 -0.333], the lab's inner sets are "
                                          "triangles (trimf)";
    QTest::newRow("fis: finite shoulder")
        << fis << edit(kFis, "[-inf -inf -1 -0.667]", "[-2 -1.5 -1 -0.667]")
        << "line 18: set 1 'A' (trapmf [-2 -1.5 -1 -0.667]) falls to 0 below -2: the lab's first set is a shoulder…";
    QTest::newRow("fis: triangle shoulder")
        << fis << edit(kFis, "MF7='G':'trapmf',[0.667 1 inf inf]", "MF7='G':'trimf',[0.667 1 1.333]")
        << "line 24: set 7 'G' (trimf [0.667 1 1.333]) is not a shoulder: the lab's last set is a shoulder…";
    QTest::newRow("fis: foot off the neighbour's peak")
        << fis << edit(kFis, "[-1 -0.667 -0.333]", "[-1.2 -0.667 -0.333]")
        << "line 19: set 2 'B' (trimf [-1.2 -0.667 -0.333]) starts at -1.2, not at the peak of set 1 'A' (-1)…";
    QTest::newRow("fis: sets out of order")
        << fis << edit(kFis, "MF3='C':'trimf',[-0.667 -0.333 0]", "MF3='C':'trimf',[-0.667 0.5 0]")
        << "line 21: set 4 'D' peaks at 0, not above set 3 'C' at 0.5: the lab's sets are in the order of their peaks";
    QTest::newRow("fis: linear output")
        << fis << edit(kFis, "MF3='C':'constant',[0.333]", "MF3='C':'linear',[0.5 0.333]")
        << "line 32: term 3 'C' of output 'eta' is linear [0.5 0.333], the lab's centres are constants (constant)";
    QTest::newRow("fis: asymmetric input range")
        << fis << edit(kFis, "Range=[-1 1]", "Range=[0 1]")
        << "line 16: input 'Sn' has the range [0, 1], not [-S_scale, S_scale]…";
    QTest::newRow("fis: output range") << fis << edit(kFis, "Range=[0 1]", "Range=[-1 1]")
                                       << "line 28: output 'eta' has the range [-1, 1], not [0, k1]…";
    QTest::newRow("fis: rule weight") << fis << edit(kFis, "3, 3 (1) : 1", "3, 3 (0.5) : 1")
                                      << "line 41: the rule has weight 0.5, the lab's rules weigh 1";
    QTest::newRow("fis: rule to another centre")
        << fis << edit(kFis, "3, 3 (1) : 1", "3, 4 (1) : 1")
        << "line 41: the rule maps input set 'C' to output term 'D': the lab's rules are 'if S_n is X then eta is X'…";
    QTest::newRow("fis: NOT") << fis << edit(kFis, "3, 3 (1) : 1", "-3, 3 (1) : 1")
                              << "line 41: the rule says 'S_n is not'…";
    QTest::newRow("fis: a rule twice") << fis << edit(kFis, "3, 3 (1) : 1", "2, 2 (1) : 1")
                                       << "line 41: input set 'B' has a second rule (the first is on line 40)";
    QTest::newRow("fis: NumRules disagrees")
        << fis << edit(kFis, "7, 7 (1) : 1\n", "") << "line 7: NumRules=7 but [Rules] lists 6 rules";
    QTest::newRow("fis: two inputs")
        << fis
        << edit(kFis, "NumInputs=1", "NumInputs=2")
               .replace("[Output1]",
                        "[Input2]\nName='x'\nRange=[0 1]\nNumMFs=1\nMF1='a':'trimf',[0 0.5 1]\n\n[Output1]")
               .replace(QRegularExpression("(\\d), (\\d) \\(1\\)"), "\\1 1, \\2 (1)")
        << "line 26: the file has 2 inputs, the lab's fuzzy gain has one (S_n)";
    QTest::newRow("fis: unknown key") << fis << edit(kFis, "Version=2.0", "Version=2.0\nColour='red'")
                                      << "line 5: [System] has an unknown key 'Colour'";
    QTest::newRow("fis: not a number") << fis << edit(kFis, "[-1 -0.667 -0.333]", "[-1 -0.667x -0.333]")
                                       << "line 19: MF2: '-0.667x' is not a number";
    QTest::newRow("fis: malformed MF") << fis << edit(kFis, "MF2='B':'trimf',", "MF2='B' 'trimf' ")
                                       << "line 19: MF2 should read MF2='name':'type',[parameters]";
    QTest::newRow("fis: not a fis file") << fis << QString::fromUtf8(kFll)
                                         << "line 1: a .fis file starts with [System]";
    QTest::newRow("fis: empty") << fis << QString() << "the file has no [System] section: it is not a .fis file";

    // Lines of kFll: 2 InputVariable, 4 range, 6–12 terms, 13 OutputVariable, 15 range, 18
    // defuzzifier, 21–27 terms, 28 RuleBlock, 33 activation, 34–40 rules.
    QTest::newRow("fll: centroid") << fll << edit(kFll, "WeightedAverage Automatic", "Centroid 100")
                                   << "line 18: defuzzifier 'Centroid 100' is not centre-average…";
    QTest::newRow("fll: weighted sum") << fll << edit(kFll, "WeightedAverage Automatic", "WeightedSum")
                                       << "line 18: defuzzifier 'WeightedSum' is not centre-average…";
    QTest::newRow("fll: Tsukamoto") << fll << edit(kFll, "WeightedAverage Automatic", "WeightedAverage Tsukamoto")
                                    << "line 18: defuzzifier 'WeightedAverage Tsukamoto' is not centre-average…";
    QTest::newRow("fll: activation") << fll << edit(kFll, "activation: General", "activation: Highest 2")
                                     << "line 33: activation 'Highest 2' is not the lab's: every rule fires (General)";
    QTest::newRow("fll: lock-range") << fll << edit(kFll, "lock-range: false\n  term: A", "lock-range: true\n  term: A")
                                     << "line 5: input 'Sn' has lock-range: true, which clamps S_n to the range…";
    QTest::newRow("fll: hedge") << fll << edit(kFll, "if Sn is C then", "if Sn is very C then")
                                << "line 36: the rule's condition uses the hedge 'very'…";
    QTest::newRow("fll: two conditions") << fll << edit(kFll, "if Sn is C then", "if Sn is C or Sn is D then")
                                         << "line 36: the rule has more than one condition…";
    QString fiveFll = edit(kFll, "  term: F Triangle 0.333 0.667 1.000\n  term: G Trapezoid 0.667 1.000 inf inf\n", "");
    QTest::newRow("fll: 5 sets") << fll << fiveFll
                                 << "line 2: input 'Sn' has 5 membership functions, the lab's fuzzy gain has 7";
    QTest::newRow("fll: height") << fll
                                 << edit(kFll, "Triangle -0.667 -0.333 0.000", "Triangle -0.667 -0.333 0.000 0.5")
                                 << "line 8: set 3 'C' has height 0.5, the lab's sets reach 1";
    QTest::newRow("fll: Gaussian") << fll << edit(kFll, "Triangle -0.667 -0.333 0.000", "Gaussian -0.333 0.1")
                                   << "line 8: set 3 'C' is Gaussian -0.333 0.1, the lab's inner sets are triangles "
                                      "(Triangle)";
    QTest::newRow("fll: linear output") << fll << edit(kFll, "term: C Constant 0.333", "term: C Linear 0.5 0.333")
                                        << "line 23: term 3 'C' of output 'eta' is Linear 0.5 0.333, the lab's centres "
                                           "are constants (Constant)";
    QTest::newRow("fll: two rule blocks")
        << fll << QString::fromUtf8(kFll) + "RuleBlock: more\n  rule: if Sn is A then eta is A\n"
        << "line 41: the file has a second rule block, the lab's fuzzy gain has one";
    QTest::newRow("fll: disabled") << fll
                                   << edit(kFll, "OutputVariable: eta\n  enabled: true",
                                           "OutputVariable: eta\n  enabled: false")
                                   << "line 14: output 'eta' is disabled (enabled: false)";
    QTest::newRow("fll: unknown term name") << fll << edit(kFll, "then eta is C", "then eta is Q")
                                            << "line 36: the rule names 'Q', which is not a term of 'eta'";
    QTest::newRow("fll: bad triangle count")
        << fll << edit(kFll, "Triangle -0.667 -0.333 0.000", "Triangle -0.667 -0.333")
        << "line 8: term 'C': Triangle takes 3 numbers and an optional height, not 2";
    QTest::newRow("fll: no defuzzifier") << fll << edit(kFll, "  defuzzifier: WeightedAverage Automatic\n", "")
                                         << "line 13: output 'eta' has no defuzzifier…";
    QTest::newRow("fll: not a fll file") << fll << QString::fromUtf8(kFis) << "line 1: expected 'key: value'";
}

void TestFuzzyGainFile::refusals()
{
    QFETCH(FuzzyFileFormat, format);
    QFETCH(QString, text);
    QFETCH(QString, message);
    const auto got = FuzzyGainFile::read(text.toStdString(), format);
    QVERIFY2(!got.ok(), "accepted");
    const QString m = QString::fromStdString(got.message());
    if (message.endsWith(QStringLiteral("…")))
        QVERIFY2(m.startsWith(message.chopped(1)), qPrintable(m));
    else
        QCOMPARE(m, message);
}

void TestFuzzyGainFile::invalidParametersAreNotWritten()
{
    FuzzyParams f;
    f.peaks[3] = f.peaks[2];
    std::string error;
    QVERIFY(!FuzzyGainFile::write(f, 1.0, FuzzyFileFormat::Fis, &error));
    QVERIFY2(error.find("fuzzy peaks must increase") != std::string::npos, error.c_str());
    QVERIFY(!FuzzyGainFile::write(FuzzyParams{}, 0.0, FuzzyFileFormat::Fll, &error));
    QVERIFY2(error.find("s_scale") != std::string::npos, error.c_str());
    f = FuzzyParams{};
    f.peaks[6] = 1e300;
    QVERIFY(!FuzzyGainFile::write(f, 1e10, FuzzyFileFormat::Fll, &error));
    QCOMPARE(QString::fromStdString(error), QStringLiteral("S_scale·p7 overflows"));
    // A negative centre would make eta negative (a gain that pushes away from the surface).
    f = FuzzyParams{};
    f.centres[0] = -1.0;
    QVERIFY(!FuzzyGainFile::write(f, 1.0, FuzzyFileFormat::Fis, &error));
    QVERIFY2(error.find("y1") != std::string::npos, error.c_str());
}

void TestFuzzyGainFile::formatNames()
{
    QCOMPARE(FuzzyGainFile::formatFromPath("dir.v2/gain.FIS"), FuzzyFileFormat::Fis);
    QCOMPARE(FuzzyGainFile::formatFromPath("gain.fll"), FuzzyFileFormat::Fll);
    QVERIFY(!FuzzyGainFile::formatFromPath("dir.fis/gain"));
    QVERIFY(!FuzzyGainFile::formatFromName("fcl"));
    QCOMPARE(FuzzyGainFile::sniff("% comment\n\n[System]\n"), FuzzyFileFormat::Fis);
    QCOMPARE(FuzzyGainFile::sniff("# comment\nEngine: x\n"), FuzzyFileFormat::Fll);
    QVERIFY(!FuzzyGainFile::sniff("FUNCTION_BLOCK x\n"));
}

QTEST_APPLESS_MAIN(TestFuzzyGainFile)
#include "tst_fuzzygainfile.moc"
