// SPDX-License-Identifier: MIT
// Trace CSV (io/Csv.h): the column order the header documents, an exact text round trip
// (shortest round-trip decimal text), and readCsv's errors with line numbers.
#include "CoreTestTypes.h"
#include "io/Csv.h"
#include "sim/Scenario.h"

#include <QtTest>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

using namespace hsmc::core;

namespace {
std::string join(const std::vector<std::string>& v)
{
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
    return s;
}

// The documented order, written out by hand:
//   t, x1..x2n, u, s1..sn, Sn, S1..S(n−1), eta, u_eq, u_reach, u_switch, u_mismatch, d1..dn.
std::vector<std::string> documentedColumns(int n)
{
    std::vector<std::string> c{"t"};
    for (int j = 1; j <= 2 * n; ++j) c.push_back("x" + std::to_string(j));
    c.push_back("u");
    for (int i = 1; i <= n; ++i) c.push_back("s" + std::to_string(i));
    c.push_back("Sn");
    for (int i = 1; i < n; ++i) c.push_back("S" + std::to_string(i));
    for (const char* e : {"eta", "u_eq", "u_reach", "u_switch", "u_mismatch"}) c.push_back(e);
    for (int i = 1; i <= n; ++i) c.push_back("d" + std::to_string(i));
    return c;
}

// The in-memory value each documented column stands for.
std::vector<double> documentedValues(const Sample& s, int n)
{
    const auto& c = s.control;
    std::vector<double> v{s.t};
    for (int j = 0; j < 2 * n; ++j) v.push_back(s.x[j]);
    v.push_back(c.u);
    for (int i = 0; i < n; ++i) v.push_back(c.surfaces.s[i]);
    v.push_back(c.surfaces.Sn);
    for (int i = 0; i + 1 < n; ++i) v.push_back(c.surfaces.layers[i]);
    for (double e : {c.eta, c.uEquivalent, c.uReaching, c.uSwitching, c.uMismatch}) v.push_back(e);
    for (int i = 0; i < n; ++i) v.push_back(s.d[i]);
    return v;
}

// A sample of awkward doubles: thirds, negative zero, the smallest subnormal, the largest finite.
Sample awkward()
{
    Sample s;
    s.t = 0.1;
    s.x = {1.0 / 3.0, -0.0, 5e-324, std::numeric_limits<double>::max(), -2.5e-17, 123456789.123456789};
    s.control.u = -std::numeric_limits<double>::min();
    s.control.surfaces.s = {std::nextafter(1.0, 2.0), -1e-300, 7.0};
    s.control.surfaces.Sn = 0.30000000000000004;
    s.control.surfaces.layers = {-1.0 / 7.0, 2.0 / 3.0, 0};
    s.control.eta = 0.01;
    s.control.uEquivalent = 1e21;
    s.control.uReaching = -1e-7;
    s.control.uSwitching = 299792458.0;
    s.control.uMismatch = std::sqrt(2.0);
    s.d = {-0.09999999999999999, 0.1, std::nextafter(0.0, -1.0)};
    return s;
}

bool sameBits(double a, double b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}
}  // namespace

class TestCsv : public QObject {
    Q_OBJECT
private slots:
    void header_data();
    void header();
    void roundTripBitForBit_data();
    void roundTripBitForBit();
    void readAccepts();
    void readErrors_data();
    void readErrors();
};

void TestCsv::header_data()
{
    QTest::addColumn<int>("n");
    QTest::newRow("pendubot n = 2") << 2;
    QTest::newRow("cart n = 3") << 3;
}

void TestCsv::header()
{
    QFETCH(int, n);
    QCOMPARE(CsvWriter::columns(n), documentedColumns(n));
    // The leading columns come first; the standard block starts with t, x1..x2n, u, s1..sn, Sn.
    std::ostringstream out;
    CsvWriter w(out, n, {"controller"});
    w.writeHeader();
    QCOMPARE(out.str(), "controller," + join(documentedColumns(n)) + "\n");
    const auto cols = CsvWriter::columns(n);
    QCOMPARE(cols[0], std::string("t"));
    QCOMPARE(cols[static_cast<std::size_t>(2 * n + 1)], std::string("u"));
    QCOMPARE(cols[static_cast<std::size_t>(3 * n + 2)], std::string("Sn"));
}

void TestCsv::roundTripBitForBit_data()
{
    QTest::addColumn<QString>("plant");
    QTest::newRow("pendubot trace") << "pendubot";
    QTest::newRow("cart trace") << "cart-double-pendulum";
}

void TestCsv::roundTripBitForBit()
{
    QFETCH(QString, plant);
    const Scenario s = Scenario::paper(plant.toStdString(), 5.0);
    Simulator sim = makeSimulator(s);
    const int n = sim.plant().subsystems();
    std::vector<Sample> samples;
    std::vector<std::string> names;
    sim.run(0.5, [&](std::uint64_t, std::span<const Sample> rows) {
        samples.push_back(rows[0]);
        names.emplace_back("hrsmc");
        samples.push_back(rows[1]);
        names.emplace_back("hrfsmc");
    });
    samples.push_back(awkward());
    names.emplace_back("awkward");

    std::stringstream io;
    CsvWriter w(io, n, {"controller"});
    w.writeHeader();
    for (std::size_t r = 0; r < samples.size(); ++r) w.writeRow(samples[r], std::span(&names[r], 1));

    std::string error;
    const auto table = readCsv(io, error, {"controller"});
    QVERIFY2(table, error.c_str());
    QCOMPARE(table->rows.size(), samples.size());
    QCOMPARE(table->header.front(), std::string("controller"));
    for (std::size_t r = 0; r < samples.size(); ++r) {
        QCOMPARE(table->text[r].size(), std::size_t(1));
        QCOMPARE(table->text[r][0], names[r]);
        const auto expected = documentedValues(samples[r], n);
        QCOMPARE(table->rows[r].size(), expected.size());
        for (std::size_t c = 0; c < expected.size(); ++c)
            QVERIFY2(sameBits(table->rows[r][c], expected[c]), qPrintable(QString("row %1 column %2: read %3, wrote %4")
                                                                              .arg(r)
                                                                              .arg(table->header[c + 1].c_str())
                                                                              .arg(table->rows[r][c], 0, 'g', 17)
                                                                              .arg(expected[c], 0, 'g', 17)));
    }
}

void TestCsv::readAccepts()
{
    // Comments, blank lines and CRLF endings are fine.
    std::istringstream in("# written by hand\r\n\r\nname,a,b\r\nfoo,1,-2.5e-3\r\n# between\r\nbar,0,3\r\n");
    std::string error;
    const auto t = readCsv(in, error, {"name"});
    QVERIFY2(t, error.c_str());
    QCOMPARE(t->header, (std::vector<std::string>{"name", "a", "b"}));
    QCOMPARE(t->isText, (std::vector<bool>{true, false, false}));
    QCOMPARE(t->rows.size(), std::size_t(2));
    QCOMPARE(t->rows[0], (std::vector<double>{1.0, -2.5e-3}));
    QCOMPARE(t->text[1][0], std::string("bar"));
    // A header alone is an empty table.
    std::istringstream headerOnly("t,u\n");
    const auto e = readCsv(headerOnly, error);
    QVERIFY(e && e->rows.empty());
}

void TestCsv::readErrors_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("maxRows");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("bad number") << "t,u\n0,1\n0.1,abc\n" << 100 << "line 3: column 'u' is not a number: 'abc'";
    QTest::newRow("trailing garbage") << "t,u\n0,1.0x\n" << 100 << "line 2: column 'u'";
    QTest::newRow("empty cell") << "t,u\n0,\n" << 100 << "line 2: column 'u'";
    QTest::newRow("leading space") << "t,u\n 0,1\n" << 100 << "line 2: column 't'";
    QTest::newRow("too many cells") << "t,u\n0,1,2\n" << 100 << "line 2: 3 cells, the header has 2";
    QTest::newRow("too few cells") << "t,u,v\n0,1,2\n1,2\n" << 100 << "line 3: 2 cells, the header has 3";
    // Comments and blank lines count as lines.
    QTest::newRow("line numbers count comments") << "# c\n\nt,u\n0,1\n\n1\n" << 100 << "line 6: 1 cells";
    QTest::newRow("empty input") << "" << 100 << "no header";
    QTest::newRow("comments only") << "# a\n\n# b\n" << 100 << "no header";
    QTest::newRow("empty column name") << "t,,u\n" << 100 << "line 1: empty column name";
    QTest::newRow("too many rows") << "t\n1\n2\n3\n" << 2 << "line 4: more than 2 rows";
}

void TestCsv::readErrors()
{
    QFETCH(QString, text);
    QFETCH(int, maxRows);
    QFETCH(QString, mentions);
    std::istringstream in(text.toStdString());
    std::string error;
    const auto t = readCsv(in, error, {}, static_cast<std::size_t>(maxRows));
    QVERIFY(!t);
    QVERIFY2(QString::fromStdString(error).contains(mentions), error.c_str());
}

QTEST_APPLESS_MAIN(TestCsv)
#include "tst_csv.moc"
