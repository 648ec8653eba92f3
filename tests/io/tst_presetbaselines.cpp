// SPDX-License-Identifier: MIT
// The baseline controllers' built-in presets (pendubot-lqr.json, …): each is the paper's case with
// the baseline on lane 0 and HRSMC on lane 1, its gains those of the help's table (method,
// section 9), typed here from it; written and read again each is the same scenario.
#include "Preset.h"
#include "ScenarioCompare.h"

#include <QTest>

#include <vector>

using namespace hsmc;
using namespace hsmc::io;
using core::Scenario;

namespace {
using Values = std::vector<double>;
}  // namespace

class TestPresetBaselines : public QObject {
    Q_OBJECT
private slots:
    void baselinePresets_data();
    void baselinePresets();
};

void TestPresetBaselines::baselinePresets_data()
{
    QTest::addColumn<QString>("plant");
    QTest::addColumn<QString>("controller");
    for (const char* plant : {"pendubot", "cart-double-pendulum"})
        for (const char* c : {"lqr", "smc", "super-twisting"}) QTest::addRow("%s %s", plant, c) << plant << c;
}

void TestPresetBaselines::baselinePresets()
{
    // Each baseline's preset: the paper's case with the baseline on lane 0 and HRSMC on lane 1,
    // the gains of the help's table (method, section 9) typed from it.
    QFETCH(QString, plant);
    QFETCH(QString, controller);
    const auto r = loadPreset(QStringLiteral(":/presets/%1-%2.json").arg(plant, controller));
    QVERIFY2(r.ok(), qPrintable(r.error));
    const Scenario& s = *r.scenario;
    QVERIFY2(!core::validate(s), core::validate(s).value_or("").c_str());
    QCOMPARE(s.lanes.size(), std::size_t{2});
    QCOMPARE(QString::fromStdString(s.lanes[0].controller), controller);
    QCOMPARE(s.lanes[1].controller, std::string("hrsmc"));
    const bool pendubot = plant == QLatin1String("pendubot");
    const core::ControllerParams& p = s.lanes[0].params;
    if (controller == "lqr") {
        const Values q = pendubot ? Values{10, 1, 10, 1} : Values{10, 1, 10, 1, 100, 10};
        for (std::size_t j = 0; j < q.size(); ++j) QCOMPARE(p.lqr.q[j], q[j]);
        QCOMPARE(p.lqr.r, 1.0);
    } else if (controller == "smc") {
        // a_i = alpha_i / alpha_1 of the paper's lambdas: (1, 1/1.826) and (1, 1/0.819, 1/(0.819·0.317)).
        QCOMPARE(p.smc.a[0], 1.0);
        QCOMPARE(p.smc.a[1], pendubot ? 1.0 / 1.826 : 1.0 / 0.819);
        if (!pendubot) QCOMPARE(p.smc.a[2], 1.0 / (0.819 * 0.317));
        QCOMPARE(p.smc.k, 2.0);
        QCOMPARE(p.smc.phi, 0.05);
    } else {
        QCOMPARE(p.twisting.k1, 4.7);
        QCOMPARE(p.twisting.k2, 11.0);
    }
    // Written and read again it is the same scenario (the baseline's block on its lane).
    const QByteArray json = presetToJson(s);
    QVERIFY(
        json.contains(controller == "super-twisting" ? "\"super_twisting\"" : "\"" + controller.toUtf8() + "\": {"));
    const auto again = presetFromJson(json);
    QVERIFY2(again.ok(), qPrintable(again.error));
    QCOMPARE(test::firstDifference(*again.scenario, s), QString());
}

QTEST_APPLESS_MAIN(TestPresetBaselines)
#include "tst_presetbaselines.moc"
