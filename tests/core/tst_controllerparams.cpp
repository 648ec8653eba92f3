// SPDX-License-Identifier: MIT
// ControllerParams: validation (SPEC §2–3's ranges), names, and setParameter's all-or-nothing edit.
#include "CoreTestTypes.h"
#include "control/ControllerParams.h"
#include "sim/Scenario.h"

#include <QtTest>

#include <cmath>
#include <cstring>
#include <limits>

using namespace hsmc::core;

namespace {
// Every scalar, so "unchanged" can be checked field by field through the public names.
std::vector<double> snapshot(const ControllerParams& p)
{
    std::vector<double> v;
    for (const auto& name : parameterNames(p.n)) v.push_back(*getParameter(p, name));
    v.push_back(static_cast<double>(p.mismatch));
    v.push_back(p.singularThreshold);
    return v;
}
bool sameBits(const std::vector<double>& a, const std::vector<double>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) return false;
    return true;
}
}  // namespace

class TestControllerParams : public QObject {
    Q_OBJECT
private slots:
    void paperParamsAreValid();
    void names();
    void getAndSetEveryName();
    void unknownNames_data();
    void unknownNames();
    void refusedEdits_data();
    void refusedEdits();
    void whoReadsWhat();
    void validateStruct_data();
    void validateStruct();
    void mismatchNames();
};

void TestControllerParams::paperParamsAreValid()
{
    for (const char* id : {"pendubot", "cart-double-pendulum"}) {
        const Scenario s = Scenario::paper(id);
        QVERIFY(!validate(s.lanes[0].params));
        QVERIFY(!validate(s.lanes[1].params));
        QVERIFY(s.lanes[0].params.mismatch == MismatchTerm::Sgn);  // SPEC §3: sgn is the default
        QCOMPARE(s.lanes[0].params.sScale, 1.0);
        QCOMPARE(s.lanes[1].params.fuzzy.k1, 0.01);
    }
    QCOMPARE(Scenario::paper("pendubot", 5.0).lanes[1].params.fuzzy.k1, 5.0);
}

void TestControllerParams::names()
{
    const std::vector<std::string> n2{"c1", "c2", "lambda1", "k", "eta", "dbar1", "dbar2", "k1", "s_scale", "p1", "p2",
                                      "p3", "p4", "p5", "p6", "p7", "y1", "y2", "y3", "y4", "y5", "y6", "y7",
                                      // the baselines: LQR's 2n state weights and R, SMC's a_2..a_n
                                      // (a_1 = 1 is fixed), K and phi, super-twisting's k1, k2
                                      "lqr_q1", "lqr_q2", "lqr_q3", "lqr_q4", "lqr_r", "smc_a2", "smc_k", "smc_phi",
                                      "st_k1", "st_k2"};
    QCOMPARE(parameterNames(2), n2);
    const auto n3 = parameterNames(3);
    // n = 3: one more c, lambda, dbar (3), two more LQR weights, one more SMC weight.
    QCOMPARE(n3.size(), n2.size() + 6);
    QCOMPARE(n3[3], std::string("lambda1"));
    QCOMPARE(n3[4], std::string("lambda2"));
    // Four subsystems (the cart triple pendulum): c1..c4, lambda1..lambda3, k, eta, dbar1..dbar4, then
    // the fuzzy names as for n = 2.
    const auto n4 = parameterNames(4);
    std::vector<std::string> expected{"c1",  "c2",    "c3",    "c4",    "lambda1", "lambda2", "lambda3", "k",
                                      "eta", "dbar1", "dbar2", "dbar3", "dbar4",   "k1",      "s_scale"};
    for (const char* fuzzy : {"p1", "p2", "p3", "p4", "p5", "p6", "p7", "y1", "y2", "y3", "y4", "y5", "y6", "y7"})
        expected.emplace_back(fuzzy);
    for (const char* baseline : {"lqr_q1", "lqr_q2", "lqr_q3", "lqr_q4", "lqr_q5", "lqr_q6", "lqr_q7", "lqr_q8",
                                 "lqr_r", "smc_a2", "smc_a3", "smc_a4", "smc_k", "smc_phi", "st_k1", "st_k2"})
        expected.emplace_back(baseline);
    QCOMPARE(n4, expected);
    // Every name of n = 4 reads and writes its own field.
    ControllerParams p = Scenario::paper("cart-double-pendulum").lanes[0].params;
    p.n = 4;  // a valid set to edit: the fourth subsystem's entries filled in by hand
    p.c[3] = 1.0;
    p.lambda[2] = 1.0;
    p.dbar[3] = 0.2;
    p.smc.a[3] = 1.0;  // SMC's fourth surface weight must not be 0
    for (std::size_t i = 0; i < n4.size(); ++i) {
        if (n4[i][0] == 'p' || n4[i][0] == 'y') continue;  // the fuzzy breakpoints must stay ordered
        const auto refused = setParameter(p, n4[i], 0.5 + static_cast<double>(i));
        QVERIFY2(!refused, (n4[i] + ": " + refused.value_or("")).c_str());
        QCOMPARE(*getParameter(p, n4[i]), 0.5 + static_cast<double>(i));
    }
    QCOMPARE(p.c[3], 3.5);
    QCOMPARE(p.lambda[2], 6.5);
    QCOMPARE(p.dbar[3], 12.5);
}

void TestControllerParams::getAndSetEveryName()
{
    ControllerParams p = Scenario::paper("cart-double-pendulum").lanes[0].params;
    QCOMPARE(*getParameter(p, "c2"), 3.876);
    QCOMPARE(*getParameter(p, "lambda2"), 0.317);
    QCOMPARE(*getParameter(p, "y7"), 1.0);
    QCOMPARE(*getParameter(p, "p1"), -1.0);
    // A value that keeps every name valid: scale the current value slightly (peaks stay increasing).
    for (const auto& name : parameterNames(3)) {
        const double old = *getParameter(p, name);
        const double next = old == 0.0 ? (name[0] == 'p' ? 0.001 : 0.5) : old * 1.0001;
        const auto why = setParameter(p, name, next);
        QVERIFY2(!why, qPrintable(QString::fromStdString(name + ": " + why.value_or(""))));
        QCOMPARE(*getParameter(p, name), next);
    }
}

void TestControllerParams::unknownNames_data()
{
    QTest::addColumn<std::string>("name");
    QTest::newRow("c3 on n = 2") << std::string("c3");
    QTest::newRow("lambda2 on n = 2") << std::string("lambda2");
    QTest::newRow("lqr_q5 on n = 2") << std::string("lqr_q5");
    QTest::newRow("smc_a1 (fixed at 1)") << std::string("smc_a1");
    QTest::newRow("smc_a3 on n = 2") << std::string("smc_a3");
    QTest::newRow("c0") << std::string("c0");
    QTest::newRow("p8") << std::string("p8");
    QTest::newRow("bare c") << std::string("c");
    QTest::newRow("empty") << std::string("");
    QTest::newRow("typo") << std::string("etta");
}

void TestControllerParams::unknownNames()
{
    QFETCH(std::string, name);
    ControllerParams p = Scenario::paper("pendubot").lanes[0].params;
    QVERIFY(!getParameter(p, name));
    const auto before = snapshot(p);
    const auto why = setParameter(p, name, 1.0);
    QVERIFY(why);
    QVERIFY2(QString::fromStdString(*why).contains("unknown"), why->c_str());
    QVERIFY(sameBits(before, snapshot(p)));
}

void TestControllerParams::refusedEdits_data()
{
    QTest::addColumn<std::string>("name");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("mentions");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    // SPEC §2: c_i > 0.
    QTest::newRow("c1 = 0") << std::string("c1") << 0.0 << "c1";
    QTest::newRow("c2 < 0") << std::string("c2") << -1.0 << "c2";
    QTest::newRow("c1 = nan") << std::string("c1") << nan << "c1";
    // lambda = 0 would cut a layer off the hierarchy.
    QTest::newRow("lambda1 = 0") << std::string("lambda1") << 0.0 << "lambda1";
    QTest::newRow("lambda1 = inf") << std::string("lambda1") << inf << "lambda1";
    QTest::newRow("k < 0") << std::string("k") << -0.1 << "k";
    QTest::newRow("eta < 0") << std::string("eta") << -1.0 << "eta";
    QTest::newRow("dbar1 < 0") << std::string("dbar1") << -0.2 << "dbar1";
    // SPEC §3: k1 > 0, S_scale > 0.
    QTest::newRow("k1 = 0") << std::string("k1") << 0.0 << "k1";
    QTest::newRow("s_scale = 0") << std::string("s_scale") << 0.0 << "s_scale";
    QTest::newRow("s_scale = -inf") << std::string("s_scale") << -inf << "s_scale";
    // Peaks must increase: p2 = −1 equals p1.
    QTest::newRow("p2 = p1") << std::string("p2") << -1.0 << "p2";
    QTest::newRow("p4 above p5") << std::string("p4") << 0.5 << "p5";
    QTest::newRow("y3 = nan") << std::string("y3") << nan << "y3";
    // The baselines: an LQR cost needs Q ≥ 0 and R > 0; a boundary layer needs φ > 0; gains ≥ 0.
    QTest::newRow("lqr_q2 < 0") << std::string("lqr_q2") << -1.0 << "lqr_q2";
    QTest::newRow("lqr_r = 0") << std::string("lqr_r") << 0.0 << "lqr_r";
    QTest::newRow("smc_a2 = 0") << std::string("smc_a2") << 0.0 << "smc_a2";
    QTest::newRow("smc_k < 0") << std::string("smc_k") << -0.5 << "smc_k";
    QTest::newRow("smc_phi = 0") << std::string("smc_phi") << 0.0 << "smc_phi";
    QTest::newRow("st_k1 < 0") << std::string("st_k1") << -1.0 << "st_k1";
    QTest::newRow("st_k2 = nan") << std::string("st_k2") << nan << "st_k2";
}

void TestControllerParams::whoReadsWhat()
{
    // Each lane shows its own sliders: a baseline's gains are its own, the hierarchy's are not
    // read by LQR; SMC uses the slopes c_i; super-twisting the slopes and the layer weights.
    for (const char* name : {"lqr_q1", "lqr_r", "smc_a2", "smc_k", "smc_phi", "st_k1", "st_k2"}) {
        QVERIFY2(!controllerReads("hrsmc", name), name);
        QVERIFY2(!controllerReads("hrfsmc", name), name);
    }
    QVERIFY(controllerReads("lqr", "lqr_q3") && controllerReads("lqr", "lqr_r"));
    for (const char* name : {"c1", "lambda1", "k", "eta", "dbar1", "k1", "smc_k", "st_k1"})
        QVERIFY2(!controllerReads("lqr", name), name);
    QVERIFY(controllerReads("smc", "c2") && controllerReads("smc", "smc_phi") && controllerReads("smc", "smc_a2"));
    for (const char* name : {"lambda1", "k", "eta", "dbar1", "s_scale", "lqr_r", "st_k2"})
        QVERIFY2(!controllerReads("smc", name), name);
    QVERIFY(controllerReads("super-twisting", "c1") && controllerReads("super-twisting", "lambda2") &&
            controllerReads("super-twisting", "st_k2"));
    for (const char* name : {"k", "eta", "dbar1", "k1", "smc_k", "lqr_q1"})
        QVERIFY2(!controllerReads("super-twisting", name), name);
}

void TestControllerParams::refusedEdits()
{
    QFETCH(std::string, name);
    QFETCH(double, value);
    QFETCH(QString, mentions);
    ControllerParams p = Scenario::paper("pendubot").lanes[0].params;
    const auto before = snapshot(p);
    const auto why = setParameter(p, name, value);
    QVERIFY2(why, "setParameter accepted an invalid value");
    QVERIFY2(QString::fromStdString(*why).contains(mentions), why->c_str());
    QVERIFY2(sameBits(before, snapshot(p)), "p changed although the edit was refused");
}

void TestControllerParams::validateStruct_data()
{
    QTest::addColumn<int>("field");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("n = 0") << 0 << "subsystems";
    QTest::newRow("n = 5 (one more than any plant)") << 1 << "subsystems";
    QTest::newRow("singular threshold 0") << 2 << "singular";
}

void TestControllerParams::validateStruct()
{
    QFETCH(int, field);
    QFETCH(QString, mentions);
    ControllerParams p = Scenario::paper("pendubot").lanes[0].params;
    if (field == 0) p.n = 0;
    if (field == 1) p.n = kMaxSubsystems + 1;
    if (field == 2) p.singularThreshold = 0.0;
    const auto why = validate(p);
    QVERIFY(why);
    QVERIFY2(QString::fromStdString(*why).contains(mentions), why->c_str());
}

void TestControllerParams::mismatchNames()
{
    for (MismatchTerm m : {MismatchTerm::Sgn, MismatchTerm::Sat, MismatchTerm::None})
        QVERIFY(mismatchFromString(toString(m)) == std::optional<MismatchTerm>(m));
    QCOMPARE(toString(MismatchTerm::Sat), std::string_view("sat"));
    QVERIFY(!mismatchFromString("SGN"));
    QVERIFY(!mismatchFromString(""));
}

QTEST_APPLESS_MAIN(TestControllerParams)
#include "tst_controllerparams.moc"
