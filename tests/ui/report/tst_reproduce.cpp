// SPDX-License-Identifier: MIT
// Each criterion of the claim table on hand-made metric tables (numbers at and beyond each stated
// margin), the seeds' and the grid's judgement, claims.json's shape; options out of range are
// refused naming the option. (The runs themselves: tst_reproductionrunner.)
#include "ClaimJudgement.h"
#include "Claims.h"
#include "ReproduceOptions.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include <cmath>
#include <limits>

using namespace hsmc;
using report::Outcome;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One lane's metrics: position settling times, u's last second, the states' last second.
core::Metrics lane(int states, std::vector<double> settle, double rmsU, int switches)
{
    core::Metrics m;
    m.states = states;
    m.settlingTime.fill(kNaN);
    for (std::size_t i = 0; i < settle.size(); ++i) m.settlingTime[2 * i] = settle[i];
    m.rmsULastSecond = rmsU;
    m.signChangesLastSecond = switches;
    for (int j = 0; j < states; ++j) {
        m.rmsXLastSecond[static_cast<std::size_t>(j)] = 1e-3;
        m.signChangesXLastSecond[static_cast<std::size_t>(j)] = 40;
        m.overshoot[static_cast<std::size_t>(j)] = 0.01;
    }
    return m;
}

// A neutral table: every lane alike (HRSMC chattering, RMS u 1, 1000 switches).
report::SettingMetrics neutral()
{
    report::SettingMetrics s;
    for (auto* m : {&s.pendubot.hrsmc, &s.pendubot.hrfsmcK1Small, &s.pendubot.hrfsmcK1Large})
        *m = lane(4, {0.6, 1.5}, 1.0, 1000);
    for (auto* m :
         {&s.cartDoublePendulum.hrsmc, &s.cartDoublePendulum.hrfsmcK1Small, &s.cartDoublePendulum.hrfsmcK1Large})
        *m = lane(6, {3.0, 3.2, 3.5}, 1.0, 1000);
    return s;
}

const report::ClaimSpec& spec(const char* id)
{
    for (const auto& c : report::claimTable())
        if (QLatin1String(c.id) == QLatin1String(id)) return c;
    qFatal("no claim %s", id);
}

Outcome judge(const char* id, const report::SettingMetrics& m)
{
    return report::judgeClaim(spec(id), m).outcome;
}

}  // namespace

class TestReproduce : public QObject {
    Q_OBJECT

private slots:
    void theTableHoldsEveryClaimOnce()
    {
        const QStringList want{"P1", "P2", "P3", "P4", "P5", "P6", "P7", "P8", "P9", "G1", "G2", "G3",
                               "G4", "G5", "G6", "D1", "D2", "D3", "D4", "D5", "D6", "D7", "D8", "C1"};
        QStringList ids;
        for (const auto& c : report::claimTable()) {
            ids << QString::fromLatin1(c.id);
            QVERIFY(QString::fromUtf8(c.sentence).size() > 10);
            QVERIFY(QString::fromUtf8(c.figures).startsWith("Figure"));
            QVERIFY(!QString::fromUtf8(c.quantity).isEmpty());
            QVERIFY(!report::criterionText(c).isEmpty());
            QVERIFY(!report::criterionText(c).contains("SPEC"));
            // "About" claims are compared with the paper's time, every other with HRSMC.
            if (c.test == report::ClaimTest::About)
                QCOMPARE(QString::fromUtf8(c.comparator), QString("paper: %1 s").arg(c.seconds));
            else
                QCOMPARE(QString::fromUtf8(c.comparator), QString("hrsmc"));
        }
        QCOMPARE(ids, want);
        // The sentences the issue singles out, in the paper's words.
        QVERIFY(
            QString::fromUtf8(spec("P9").sentence).contains("responds faster than the HRSMC controller with k1 = 5"));
        QVERIFY(QString::fromUtf8(spec("D8").sentence).contains("responds equally"));
        QVERIFY(QString::fromUtf8(spec("C1").sentence).contains("completely eliminated chattering"));
        QVERIFY(QString::fromUtf8(spec("G3").quantity).contains("against HRSMC"));
        QVERIFY(QString::fromUtf8(spec("G5").quantity).contains("against HRSMC"));
    }

    void neutralTable()
    {
        // Alike lanes: no "faster", "greater", "smaller" or "gone"; "equally" holds; the times
        // are the paper's, so every "about" claim holds.
        const auto m = neutral();
        for (const char* id : {"P1", "P2", "D5", "D8"}) QVERIFY2(judge(id, m) == Outcome::Reproduced, id);
        for (const char* id : {"P3", "P4", "P5", "P7", "P8", "P9", "G1", "G2", "G3", "G4", "G5", "G6", "D2", "D3", "D4",
                               "D6", "D7", "C1"})
            QVERIFY2(judge(id, m) == Outcome::NotReproduced, id);
        QCOMPARE(report::judgeClaims(m).size(), std::size_t{24});
    }

    // "About T s": within ±25 % reproduced; faster than that, none slower: partly (faster than
    // the paper); slower or never settled: not reproduced. P1 judges link 1 under HRSMC and
    // HRFSMC k1 = 0.01 against 0.6 s: the band is 0.45 … 0.75 s.
    void aboutSeconds_data()
    {
        QTest::addColumn<double>("hrsmc");
        QTest::addColumn<double>("fuzzy");
        QTest::addColumn<int>("outcome");
        QTest::addColumn<bool>("early");
        QTest::newRow("both at 0.6 s") << 0.6 << 0.6 << int(Outcome::Reproduced) << false;
        QTest::newRow("0.45 and 0.75 s, the band's ends") << 0.45 << 0.75 << int(Outcome::Reproduced) << false;
        QTest::newRow("0.76 s is slower") << 0.6 << 0.76 << int(Outcome::NotReproduced) << false;
        QTest::newRow("0.44 s is faster") << 0.44 << 0.6 << int(Outcome::Partly) << true;
        QTest::newRow("both faster") << 0.3 << 0.2 << int(Outcome::Partly) << true;
        QTest::newRow("one faster, one slower") << 0.3 << 0.9 << int(Outcome::NotReproduced) << false;
        QTest::newRow("never settled") << 0.6 << kNaN << int(Outcome::NotReproduced) << false;
    }
    void aboutSeconds()
    {
        QFETCH(double, hrsmc);
        QFETCH(double, fuzzy);
        QFETCH(int, outcome);
        QFETCH(bool, early);
        auto m = neutral();
        m.pendubot.hrsmc.settlingTime[0] = hrsmc;
        m.pendubot.hrfsmcK1Small.settlingTime[0] = fuzzy;
        const auto v = report::judgeClaim(spec("P1"), m);
        QCOMPARE(int(v.outcome), outcome);
        QCOMPARE(v.fasterThanPaper, early);
        QCOMPARE(v.checks.size(), std::size_t{2});
        if (early)
            QCOMPARE(report::verdictText(v.outcome, v.fasterThanPaper), QString("partly (faster than the paper)"));
        // k1 = 5 is not part of P1: its time does not count.
        m.pendubot.hrfsmcK1Large.settlingTime[0] = 9.0;
        QCOMPARE(int(report::judgeClaim(spec("P1"), m).outcome), outcome);
    }

    void aboutWholePlant()
    {
        // D1: the whole cart double pendulum (the largest of θ2 − θ1, θ1, cart) about 3.5 s:
        // 2.625 … 4.375 s.
        auto m = neutral();
        m.cartDoublePendulum.hrsmc.settlingTime[4] = 4.3;
        QVERIFY(judge("D1", m) == Outcome::Reproduced);
        m.cartDoublePendulum.hrfsmcK1Small.settlingTime[2] = 4.4;  // θ1 now the last to settle
        QVERIFY(judge("D1", m) == Outcome::NotReproduced);
        QVERIFY(judge("D5", m) == Outcome::Reproduced);  // k1 = 5's run is another
    }

    // "Completely disappeared": RMS over the last second < 5 % of HRSMC's and sign changes
    // there < 25 % of HRSMC's.
    void gone_data()
    {
        QTest::addColumn<double>("rms");
        QTest::addColumn<int>("switches");
        QTest::addColumn<bool>("met");
        QTest::newRow("4.9 %, 249 of 1000") << 0.049 << 249 << true;
        QTest::newRow("5.1 %") << 0.051 << 10 << false;
        QTest::newRow("small but still switching (250 of 1000)") << 0.01 << 250 << false;
        QTest::newRow("28 %, switching (the default Pendubot)") << 0.28 << 900 << false;
    }
    void gone()
    {
        QFETCH(double, rms);
        QFETCH(int, switches);
        QFETCH(bool, met);
        auto m = neutral();
        m.pendubot.hrfsmcK1Small.rmsULastSecond = rms;
        m.pendubot.hrfsmcK1Small.signChangesLastSecond = switches;
        QCOMPARE(judge("P3", m) == Outcome::Reproduced, met);
        // C1 asks it of both plants: on the Pendubot only it is partly.
        QCOMPARE(int(judge("C1", m)), int(met ? Outcome::Partly : Outcome::NotReproduced));
        m.cartDoublePendulum.hrfsmcK1Small.rmsULastSecond = 0.01;
        m.cartDoublePendulum.hrfsmcK1Small.signChangesLastSecond = 3;
        QCOMPARE(int(judge("C1", m)), int(met ? Outcome::Reproduced : Outcome::Partly));
        QVERIFY(judge("D2", m) == Outcome::Reproduced);
    }

    void goneForTheAnglesNamed()
    {
        // P4: links 1 and 2 (x1, x3); D3: pendulum 1 (x3) and the cart (x5), not θ2 − θ1 (x1).
        auto m = neutral();
        auto& p = m.pendubot.hrfsmcK1Small;
        p.rmsXLastSecond[0] = 1e-5;  // 1 % of HRSMC's
        p.signChangesXLastSecond[0] = 2;
        QVERIFY(judge("P4", m) == Outcome::Partly);
        p.rmsXLastSecond[2] = 1e-5;
        p.signChangesXLastSecond[2] = 2;
        QVERIFY(judge("P4", m) == Outcome::Reproduced);
        QVERIFY(judge("P3", m) == Outcome::NotReproduced);  // u still chatters: another claim
        auto& d = m.cartDoublePendulum.hrfsmcK1Small;
        d.rmsXLastSecond[0] = 1e-5;
        d.signChangesXLastSecond[0] = 0;
        QVERIFY(judge("D3", m) == Outcome::NotReproduced);
        for (const std::size_t j : {2, 4}) {
            d.rmsXLastSecond[j] = 1e-5;
            d.signChangesXLastSecond[j] = 0;
        }
        QVERIFY(judge("D3", m) == Outcome::Reproduced);
    }

    // "Greater" / "smaller": beyond a 10 % margin of HRSMC's.
    void greaterAndSmaller_data()
    {
        QTest::addColumn<double>("ratio");
        QTest::addColumn<bool>("greater");
        QTest::addColumn<bool>("smaller");
        QTest::newRow("1.11 ×") << 1.11 << true << false;
        QTest::newRow("1.09 ×") << 1.09 << false << false;
        QTest::newRow("0.91 ×") << 0.91 << false << false;
        QTest::newRow("0.89 ×") << 0.89 << false << true;
    }
    void greaterAndSmaller()
    {
        QFETCH(double, ratio);
        QFETCH(bool, greater);
        QFETCH(bool, smaller);
        auto m = neutral();
        m.pendubot.hrfsmcK1Large.rmsULastSecond = ratio;
        m.cartDoublePendulum.hrfsmcK1Large.rmsULastSecond = ratio;
        for (const std::size_t j : {0, 2, 4}) {
            m.pendubot.hrfsmcK1Large.rmsXLastSecond[j] = ratio * 1e-3;
            m.cartDoublePendulum.hrfsmcK1Large.rmsXLastSecond[j] = ratio * 1e-3;
        }
        QCOMPARE(judge("P7", m) == Outcome::Reproduced, greater);
        QCOMPARE(judge("P8", m) == Outcome::Reproduced, greater);
        QCOMPARE(judge("G6", m) == Outcome::Reproduced, greater);
        QCOMPARE(judge("D6", m) == Outcome::Reproduced, smaller);
        QCOMPARE(judge("D7", m) == Outcome::Reproduced, smaller);
        // G6 on one plant only is partly.
        m.cartDoublePendulum.hrfsmcK1Large.rmsULastSecond = 1.0;
        QCOMPARE(int(judge("G6", m)), int(greater ? Outcome::Partly : Outcome::NotReproduced));
    }

    void transientAgainstHrsmc()
    {
        // G3 / G5: the largest overshoot of a position, against HRSMC's, on each plant.
        auto m = neutral();
        m.pendubot.hrfsmcK1Small.overshoot[2] = 0.02;  // 2 × HRSMC's largest
        QVERIFY(judge("G3", m) == Outcome::Partly);
        m.cartDoublePendulum.hrfsmcK1Small.overshoot[4] = 0.012;
        QVERIFY(judge("G3", m) == Outcome::Reproduced);
        QVERIFY(judge("G5", m) == Outcome::NotReproduced);  // k1 = 5 unchanged
        m.pendubot.hrsmc.overshoot[0] = 0.03;               // HRSMC's transient now the larger on the Pendubot
        QVERIFY(judge("G3", m) == Outcome::Partly);
    }

    // "Faster" / "slower": whole-plant settling against HRSMC's; "equally": within ±10 %.
    void speed_data()
    {
        QTest::addColumn<double>("hrsmc");
        QTest::addColumn<double>("fuzzy");
        QTest::addColumn<bool>("faster");
        QTest::addColumn<bool>("slower");
        QTest::addColumn<bool>("equally");
        // The numbers: k1 = 5 at 0.588 s, HRSMC at 0.562 s: not faster.
        QTest::newRow("0.588 vs 0.562") << 0.562 << 0.588 << false << true << true;
        QTest::newRow("0.5 vs 0.6") << 0.6 << 0.5 << true << false << false;
        QTest::newRow("0.55 vs 0.6 (within 10 %)") << 0.6 << 0.55 << true << false << true;
        QTest::newRow("the same") << 0.6 << 0.6 << false << false << true;
        QTest::newRow("11 % slower") << 1.0 << 1.11 << false << true << false;
        QTest::newRow("HRSMC never settled") << kNaN << 0.9 << true << false << false;
        QTest::newRow("HRFSMC never settled") << 0.9 << kNaN << false << true << false;
    }
    void speed()
    {
        QFETCH(double, hrsmc);
        QFETCH(double, fuzzy);
        QFETCH(bool, faster);
        QFETCH(bool, slower);
        QFETCH(bool, equally);
        auto m = neutral();
        m.pendubot.hrsmc.settlingTime = {};
        m.pendubot.hrsmc.settlingTime[0] = hrsmc;
        m.pendubot.hrfsmcK1Large.settlingTime = {};
        m.pendubot.hrfsmcK1Large.settlingTime[0] = fuzzy;
        m.pendubot.hrfsmcK1Small.settlingTime = m.pendubot.hrfsmcK1Large.settlingTime;
        m.cartDoublePendulum.hrsmc.settlingTime = m.pendubot.hrsmc.settlingTime;
        m.cartDoublePendulum.hrfsmcK1Large.settlingTime = m.pendubot.hrfsmcK1Large.settlingTime;
        m.cartDoublePendulum.hrfsmcK1Small.settlingTime = m.pendubot.hrfsmcK1Large.settlingTime;
        QCOMPARE(judge("P9", m) == Outcome::Reproduced, faster);  // C4: against HRSMC
        QCOMPARE(judge("G4", m) == Outcome::Reproduced, faster);
        QCOMPARE(judge("P5", m) == Outcome::Reproduced, slower);  // HRSMC faster than k1 = 0.01
        QCOMPARE(judge("D4", m) == Outcome::Reproduced, slower);
        QCOMPARE(judge("G2", m) == Outcome::Reproduced, slower);
        QCOMPARE(judge("D8", m) == Outcome::Reproduced, equally);
    }

    void seedsThatDiffer()
    {
        report::Verdict r, p, n;
        r.outcome = Outcome::Reproduced;
        p.outcome = Outcome::Partly;
        p.fasterThanPaper = true;
        n.outcome = Outcome::NotReproduced;
        const auto agree = report::combineSeeds({1, 2, 3}, {r, r, r});
        QVERIFY(agree.seedsAgree);
        QVERIFY(agree.outcome == Outcome::Reproduced);
        QCOMPARE(agree.text(), QString("reproduced"));
        const auto none = report::combineSeeds({1, 2}, {n, n});
        QVERIFY(none.seedsAgree && none.outcome == Outcome::NotReproduced);
        // Four of five hold: partly, and it says which seed did not.
        const auto mixed = report::combineSeeds({1, 2, 3, 4, 5}, {r, r, n, r, r});
        QVERIFY(!mixed.seedsAgree);
        QVERIFY(mixed.outcome == Outcome::Partly);
        QVERIFY(!mixed.fasterThanPaper);
        QVERIFY2(mixed.text().startsWith("partly — differs between seeds: "), qPrintable(mixed.text()));
        QVERIFY2(mixed.text().contains("seed 3 not reproduced"), qPrintable(mixed.text()));
        // Missed on some seeds by being early only: partly (faster than the paper).
        const auto early = report::combineSeeds({1, 2}, {r, p});
        QVERIFY(early.outcome == Outcome::Partly && early.fasterThanPaper);
    }

    void gridSaysWhereAFailingClaimHolds()
    {
        // P3 fails on the table judged; on the grid it holds where u stops switching.
        report::ClaimJudgementInput in;
        in.settings = {"default"};
        in.seeds = {{1, 2}};
        in.metrics = {{neutral(), neutral()}};
        in.gridSeeds = {1, 2};
        auto quiet = neutral();
        quiet.pendubot.hrfsmcK1Small.rmsULastSecond = 0.01;
        quiet.pendubot.hrfsmcK1Small.signChangesLastSecond = 5;
        const auto grid = report::claimGrid();
        QCOMPARE(grid.size(), std::size_t{12});
        for (const auto& g : grid) {
            const bool calm = g.mismatch != core::MismatchTerm::Sgn && g.sScale <= 0.01;
            // One grid point holds on seed 1 only: not "holds".
            const bool halfway = g.mismatch == core::MismatchTerm::Sgn && g.sScale == 0.001;
            in.grid.push_back({calm || halfway ? quiet : neutral(), calm ? quiet : neutral()});
        }
        const auto j = report::judgeAll(in);
        QCOMPARE(j.claims.size(), std::size_t{24});
        const auto* p3 = j.find("P3", "default");
        QVERIFY(p3);
        QVERIFY(p3->verdict.outcome == Outcome::NotReproduced);
        QCOMPARE(p3->holdsAt(), QStringList({"mismatch sat, S_scale 0.01", "mismatch sat, S_scale 0.001",
                                             "mismatch none, S_scale 0.01", "mismatch none, S_scale 0.001"}));

        // claims.json: a list of objects with what a script needs.
        QJsonParseError e;
        const QJsonArray list = QJsonDocument::fromJson(j.toJson(), &e).array();
        QVERIFY2(e.error == QJsonParseError::NoError, qPrintable(e.errorString()));
        QCOMPARE(list.size(), 24);
        for (const auto& item : list) {
            const QJsonObject o = item.toObject();
            for (const char* key :
                 {"id", "sentence", "setting", "comparator", "verdict", "measured", "grid", "holds_at"})
                QVERIFY2(o.contains(key), key);
            QCOMPARE(o["setting"].toString(), QString("default"));
            QCOMPARE(o["measured"].toArray().size(), 2);  // one per seed
            QCOMPARE(o["grid"].toArray().size(), 12);
        }
        const QJsonObject first = list.at(2).toObject();
        QCOMPARE(first["id"].toString(), QString("P3"));
        QCOMPARE(first["comparator"].toString(), QString("hrsmc"));
        QCOMPARE(first["verdict"].toString(), QString("not reproduced"));
        QCOMPARE(first["holds_at"].toArray().size(), 4);
        const QJsonObject check = first["measured"].toArray().at(0).toObject()["checks"].toArray().at(0).toObject();
        QCOMPARE(check["value"].toDouble(), 1.0);  // HRFSMC's RMS of u
        QCOMPARE(check["sign_changes"].toDouble(), 1000.0);
    }

    void theExpandedPlan()
    {
        // The standard options: the 2 settings drawn, each judged on seeds 1–5 (metrics only),
        // and the 12 grid points on the default presets, each on seeds 1–5.
        report::ReproduceOptions o;
        o.outDir = "x";
        auto e = report::expandPlan(o);
        QCOMPARE(e.settings.size(), std::size_t{2 + 2 * 5 + 12 * 5});
        QCOMPARE(e.judged.size(), std::size_t{2});
        for (std::size_t s = 0; s < 2; ++s) {
            QCOMPARE(e.judged[s].size(), std::size_t{5});
            for (std::size_t i = 0; i < 5; ++i) {
                const auto& j = e.settings[e.judged[s][i]];
                QCOMPARE(j.seed.value_or(0), std::uint64_t(i + 1));
                QVERIFY(!j.outputs);
                QCOMPARE(j.presetInfix, e.settings[s].presetInfix);
            }
        }
        QCOMPARE(e.grid.size(), std::size_t{12});
        const auto& last = e.settings[e.grid[11][4]];  // none × 0.001, seed 5
        QVERIFY(last.mismatch == core::MismatchTerm::None);
        QCOMPARE(last.sScale.value_or(0), 0.001);
        QCOMPARE(last.seed.value_or(0), std::uint64_t{5});
        QCOMPARE(last.presetInfix, QString("paper"));
        QVERIFY(!last.outputs);
        QVERIFY(!report::checkOptions(o));
        // A setting with a seed of its own is judged on that run alone; no seeds: every setting on
        // its own run and the grid on the presets' seed; no grid: none.
        o.settings.front().seed = 7;
        o.seeds.clear();
        o.grid = false;
        e = report::expandPlan(o);
        QCOMPARE(e.settings.size(), std::size_t{2});
        QCOMPARE(e.judged, (std::vector<std::vector<std::size_t>>{{0}, {1}}));
        QVERIFY(e.grid.empty());
        o.grid = true;
        e = report::expandPlan(o);
        QCOMPARE(e.settings.size(), std::size_t{2 + 12});
        QVERIFY(!e.settings.back().seed);
    }

    void badOptionsAreRefused_data()
    {
        QTest::addColumn<double>("scale");
        QTest::addColumn<QString>("out");
        QTest::newRow("zero scale") << 0.0 << "x";
        QTest::newRow("negative scale") << -1.0 << "x";
        QTest::newRow("NaN scale") << double(NAN) << "x";
        QTest::newRow("no out dir") << 1.0 << "";
    }
    void badOptionsAreRefused()
    {
        QFETCH(double, scale);
        QFETCH(QString, out);
        report::ReproduceOptions o;
        o.outDir = out;
        o.durationScale = scale;
        const auto why = report::checkOptions(o);
        QVERIFY(why.has_value());
        QVERIFY2(why->contains(out.isEmpty() ? "--out" : "--duration-scale"), qPrintable(*why));
    }

    void badSettingsAreRefused_data()
    {
        QTest::addColumn<int>("change");
        QTest::addColumn<QString>("named");
        QTest::newRow("two settings with one id") << 0 << "appears twice";
        QTest::newRow("an id that is a path") << 1 << "../x";
        QTest::newRow("S_scale 0") << 2 << "S_scale";
        QTest::newRow("no settings") << 3 << "no settings";
    }
    void badSettingsAreRefused()
    {
        QFETCH(int, change);
        QFETCH(QString, named);
        report::ReproduceOptions o;
        o.outDir = "x";
        QVERIFY(!report::checkOptions(o));  // the standard plan is fine
        switch (change) {
            case 0:
                o.settings.push_back(o.settings.front());
                break;
            case 1:
                o.settings.front().id = "../x";
                break;
            case 2:
                o.settings.front().sScale = 0.0;
                break;
            case 3:
                o.settings.clear();
                break;
        }
        const auto why = report::checkOptions(o);
        QVERIFY(why.has_value());
        QVERIFY2(why->contains(named), qPrintable(*why));
    }
};

QTEST_APPLESS_MAIN(TestReproduce)
#include "tst_reproduce.moc"
