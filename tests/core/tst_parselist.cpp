// SPDX-License-Identifier: MIT
// The command line's strict parsers (io/ParseList.h): whole, finite decimal tokens only.
#include "CoreTestTypes.h"
#include "io/ParseList.h"

#include <QtTest>

using namespace hsmc::core;
using Assignments = std::vector<std::pair<std::string, double>>;
Q_DECLARE_METATYPE(Assignments)

class TestParseList : public QObject {
    Q_OBJECT
private slots:
    void numberAccepts_data();
    void numberAccepts();
    void numberRefuses_data();
    void numberRefuses();
    void list_data();
    void list();
    void listErrors_data();
    void listErrors();
    void assignments_data();
    void assignments();
    void assignmentErrors_data();
    void assignmentErrors();
};

void TestParseList::numberAccepts_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("value");
    QTest::newRow("integer") << "3" << 3.0;
    QTest::newRow("negative") << "-0.5" << -0.5;
    QTest::newRow("leading plus") << "+2.25" << 2.25;
    QTest::newRow("exponent") << "1e-3" << 1e-3;
    QTest::newRow("capital exponent with sign") << "1.5E+2" << 150.0;
    QTest::newRow("no leading digit") << ".5" << 0.5;
    QTest::newRow("trailing point") << "7." << 7.0;
    QTest::newRow("zero") << "0" << 0.0;
    QTest::newRow("17 significant digits") << "0.30000000000000004" << 0.30000000000000004;
}

void TestParseList::numberAccepts()
{
    QFETCH(QString, text);
    QFETCH(double, value);
    const auto v = parseNumber(text.toStdString());
    QVERIFY2(v, qPrintable(text));
    QCOMPARE(*v, value);
}

void TestParseList::numberRefuses_data()
{
    QTest::addColumn<QString>("text");
    QTest::newRow("empty") << "";
    QTest::newRow("nan") << "nan";
    QTest::newRow("NaN") << "NaN";
    QTest::newRow("inf") << "inf";
    QTest::newRow("-inf") << "-inf";
    QTest::newRow("infinity") << "infinity";
    QTest::newRow("overflow to inf") << "1e999";
    QTest::newRow("trailing letter") << "1.0x";
    QTest::newRow("leading space") << " 1";
    QTest::newRow("trailing space") << "1 ";
    QTest::newRow("hex") << "0x10";
    QTest::newRow("two points") << "1.2.3";
    QTest::newRow("bare sign") << "-";
    QTest::newRow("bare plus") << "+";
    QTest::newRow("double plus") << "++1";
    QTest::newRow("plus minus") << "+-1";
    QTest::newRow("comma decimal") << "1,5";
    QTest::newRow("exponent without digits") << "1e";
}

void TestParseList::numberRefuses()
{
    QFETCH(QString, text);
    const auto v = parseNumber(text.toStdString());
    QVERIFY2(!v, qPrintable(QString("'%1' parsed as %2").arg(text).arg(v.value_or(0.0))));
}

void TestParseList::list_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<std::vector<double>>("values");
    QTest::newRow("paper x0") << "0.1,0.1,-0.1,-0.2" << std::vector<double>{0.1, 0.1, -0.1, -0.2};
    QTest::newRow("one item") << "5" << std::vector<double>{5.0};
    QTest::newRow("exponents and plus") << "+1e-3,-2E2" << std::vector<double>{1e-3, -200.0};
}

void TestParseList::list()
{
    QFETCH(QString, text);
    QFETCH(std::vector<double>, values);
    std::string error;
    const auto v = parseNumberList(text.toStdString(), error);
    QVERIFY2(v, error.c_str());
    QCOMPARE(*v, values);
}

void TestParseList::listErrors_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("empty string") << ""
                                  << "item 1";
    QTest::newRow("empty item") << "1,,2"
                                << "item 2";
    QTest::newRow("trailing comma") << "1,2,"
                                    << "item 3";
    QTest::newRow("nan item") << "0.1,nan"
                              << "item 2 'nan'";
    QTest::newRow("inf item") << "inf,1"
                              << "item 1 'inf'";
    QTest::newRow("space after comma") << "1, 2"
                                       << "item 2";
    QTest::newRow("garbage") << "0.1,0.2,1.0x"
                             << "item 3 '1.0x'";
}

void TestParseList::listErrors()
{
    QFETCH(QString, text);
    QFETCH(QString, mentions);
    std::string error;
    QVERIFY(!parseNumberList(text.toStdString(), error));
    QVERIFY2(QString::fromStdString(error).contains(mentions), error.c_str());
}

void TestParseList::assignments_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<Assignments>("expected");
    QTest::newRow("two gains") << "c1=5.8,k=3.7" << Assignments{{"c1", 5.8}, {"k", 3.7}};
    QTest::newRow("underscore names") << "s_scale=0.001,_x=1" << Assignments{{"s_scale", 0.001}, {"_x", 1.0}};
    QTest::newRow("capitals, negative") << "M=-2e-1" << Assignments{{"M", -0.2}};
    // Order is kept and a repeated name stays repeated: the caller decides (latest wins).
    QTest::newRow("repeated name") << "k=1,k=2" << Assignments{{"k", 1.0}, {"k", 2.0}};
}

void TestParseList::assignments()
{
    QFETCH(QString, text);
    QFETCH(Assignments, expected);
    std::string error;
    const auto v = parseAssignments(text.toStdString(), error);
    QVERIFY2(v, error.c_str());
    QCOMPARE(*v, expected);
}

void TestParseList::assignmentErrors_data()
{
    QTest::addColumn<QString>("text");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("no name") << "=3"
                             << "item 1 '=3' is not name=value";
    QTest::newRow("no value") << "c1="
                              << "item 1: the value of c1";
    QTest::newRow("no equals") << "c1"
                               << "item 1 'c1' is not name=value";
    QTest::newRow("empty") << ""
                           << "item 1";
    QTest::newRow("empty second item") << "k=1,"
                                       << "item 2";
    QTest::newRow("name starts with digit") << "1c=2"
                                            << "item 1: '1c' is not a parameter name";
    QTest::newRow("dash in name") << "c-1=2"
                                  << "'c-1' is not a parameter name";
    QTest::newRow("space in name") << "k =2"
                                   << "'k ' is not a parameter name";
    QTest::newRow("two equals") << "c1=2=3"
                                << "the value of c1 '2=3'";
    QTest::newRow("nan value") << "k=1,eta=nan"
                               << "item 2: the value of eta 'nan'";
    QTest::newRow("inf value") << "eta=inf"
                               << "the value of eta 'inf'";
    QTest::newRow("garbage value") << "k=1.0x"
                                   << "'1.0x' is not a finite number";
}

void TestParseList::assignmentErrors()
{
    QFETCH(QString, text);
    QFETCH(QString, mentions);
    std::string error;
    QVERIFY(!parseAssignments(text.toStdString(), error));
    QVERIFY2(QString::fromStdString(error).contains(mentions), error.c_str());
}

QTEST_APPLESS_MAIN(TestParseList)
#include "tst_parselist.moc"
