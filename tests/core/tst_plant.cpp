// SPDX-License-Identifier: MIT
// makePlant and plantIds (plants/Plant.h): the factory's errors name what is wrong.
#include "CoreTestTypes.h"
#include "plants/CartDoublePendulum.h"
#include "plants/Pendubot.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <map>

using namespace hsmc::core;

class TestPlant : public QObject {
    Q_OBJECT
private slots:
    void ids();
    void overridesApply();
    void errors_data();
    void errors();
};

void TestPlant::ids()
{
    const auto ids = plantIds();
    // The paper's two plants first, then the lab's own, in menu order.
    const char* expected[] = {"pendubot", "cart-double-pendulum", "cart-pole", "furuta-pendulum"};
    QVERIFY(ids.size() >= std::size(expected));
    for (std::size_t i = 0; i < std::size(expected); ++i) QCOMPARE(ids[i], std::string(expected[i]));
    for (const auto& id : ids) {
        const auto plant = makePlant(id);
        QVERIFY(plant);
        QCOMPARE(std::string(plant->id()), id);
    }
    QCOMPARE(makePlant("pendubot")->subsystems(), 2);
    QCOMPARE(makePlant("cart-double-pendulum")->subsystems(), 3);
    QCOMPARE(makePlant("cart-pole")->subsystems(), 2);
    QCOMPARE(makePlant("furuta-pendulum")->subsystems(), 2);
    QCOMPARE(makePlant("cart-triple-pendulum")->subsystems(), 4);
}

void TestPlant::overridesApply()
{
    const auto plant = makePlant("cart-double-pendulum", {{"m2", 2.0}, {"l1", 0.25}});
    const auto params = plant->parameters();
    auto value = [&](const std::string& name) {
        for (const auto& p : params)
            if (p.name == name) return p.value;
        return std::numeric_limits<double>::quiet_NaN();
    };
    QCOMPARE(value("m2"), 2.0);
    QCOMPARE(value("l1"), 0.25);
    QCOMPARE(value("M"), 1.0);
    QCOMPARE(makePlant("pendubot", {{"g", 1.62}})->parameters().back().value, 1.62);
}

void TestPlant::errors_data()
{
    QTest::addColumn<std::string>("id");
    QTest::addColumn<std::string>("name");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("mentions");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QTest::newRow("unknown plant") << std::string("acrobot") << std::string() << 0.0 << "acrobot";
    QTest::newRow("empty plant id") << std::string("") << std::string() << 0.0 << "unknown plant";
    QTest::newRow("unknown parameter") << std::string("pendubot") << std::string("m1") << 1.0 << "m1";
    QTest::newRow("cart parameter on pendubot") << std::string("pendubot") << std::string("l1") << 0.1 << "l1";
    QTest::newRow("negative mass") << std::string("cart-double-pendulum") << std::string("m1") << -1.0 << "m1";
    QTest::newRow("zero length") << std::string("cart-double-pendulum") << std::string("l2") << 0.0 << "l2";
    QTest::newRow("nan gravity") << std::string("pendubot") << std::string("g") << nan << "g";
    QTest::newRow("infinite inertia") << std::string("pendubot") << std::string("theta1") << inf << "theta1";
    // θ1 θ2 ≤ θ3²: the inertia matrix is no longer positive definite.
    QTest::newRow("indefinite inertia") << std::string("pendubot") << std::string("theta3") << 0.02 << "θ3";
}

void TestPlant::errors()
{
    QFETCH(std::string, id);
    QFETCH(std::string, name);
    QFETCH(double, value);
    QFETCH(QString, mentions);
    std::map<std::string, double> overrides;
    if (!name.empty()) overrides[name] = value;
    try {
        (void)makePlant(id, overrides);
        QFAIL("makePlant accepted it");
    } catch (const std::invalid_argument& e) {
        QVERIFY2(QString::fromUtf8(e.what()).contains(mentions), e.what());
    }
}

QTEST_APPLESS_MAIN(TestPlant)
#include "tst_plant.moc"
