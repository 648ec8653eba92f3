// SPDX-License-Identifier: MIT
// A study's cells without running them: grid values (ends, linear and log spacing, index
// order), Monte-Carlo draws (a cell's draw is its own; means and spreads of 10 000 draws within
// statistical bounds), seeds, scenarios (every lane, controllerReads, refusals), the coarse-to-
// fine order, validation messages, the variables a plant offers and a map's guide lines.
#include "Near.h"
#include "plants/Plant.h"
#include "study/StudySpec.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

using namespace hsmc;

namespace {

core::StudySpec grid(std::vector<core::GridAxis> axes)
{
    core::StudySpec s;
    s.base = core::Scenario::paper("pendubot");
    s.axes = std::move(axes);
    return s;
}

core::StudySpec monteCarlo(std::size_t runs, std::vector<core::RandomVariable> random)
{
    core::StudySpec s;
    s.base = core::Scenario::paper("pendubot");
    s.form = core::StudyForm::MonteCarlo;
    s.runs = runs;
    s.random = std::move(random);
    s.seed = 20261223;
    return s;
}

struct Moments {
    double mean = 0.0, sd = 0.0;
};
Moments moments(const std::vector<double>& x)
{
    Moments m;
    for (double v : x) m.mean += v;
    m.mean /= static_cast<double>(x.size());
    for (double v : x) m.sd += (v - m.mean) * (v - m.mean);
    m.sd = std::sqrt(m.sd / static_cast<double>(x.size() - 1));
    return m;
}

}  // namespace

class TestStudySpec : public QObject {
    Q_OBJECT
private slots:
    void gridValues();
    void gridLogSpacing();
    void monteCarloDrawIsTheCellsOwn();
    void monteCarloMoments();
    void cellSeeds();
    void scenarioSetsEveryLaneThatReads();
    void scenarioSimulationAndInitialState();
    void scenarioRefusesABadValue();
    void coarseToFineOrder();
    void validateNamesTheProblem_data();
    void validateNamesTheProblem();
    void variablesOfThePendubot();
    void guides();
};

void TestStudySpec::gridValues()
{
    core::StudySpec s = grid({{"c1", 4.0, 6.0, 5}, {"k", 1.0, 8.0, 3}});
    QVERIFY(!core::validate(s));
    QCOMPARE(core::cellCount(s), std::size_t{15});
    QCOMPARE(core::variableNames(s), (std::vector<std::string>{"c1", "k"}));
    // Cell index = iy·nx + ix: x steps of 0.5 from 4, y steps of 3.5 from 1.
    QCOMPARE(core::cellValues(s, 0), (std::vector<double>{4.0, 1.0}));
    QCOMPARE(core::cellValues(s, 4), (std::vector<double>{6.0, 1.0}));
    QCOMPARE(core::cellValues(s, 5), (std::vector<double>{4.0, 4.5}));
    QCOMPARE(core::cellValues(s, 7), (std::vector<double>{5.0, 4.5}));
    QCOMPARE(core::cellValues(s, 14), (std::vector<double>{6.0, 8.0}));
    // The ends are the user's numbers exactly, even when lo + (hi − lo) would round.
    s.axes = {{"k", 0.1, 0.7, 7}};
    QCOMPARE(core::cellValues(s, 6)[0], 0.7);
    QCOMPARE(core::cellValues(s, 0)[0], 0.1);
    HSMC_COMPARE_NEAR(core::cellValues(s, 3)[0], 0.4, 1e-15);
}

void TestStudySpec::gridLogSpacing()
{
    core::StudySpec s = grid({{"k1", 0.001, 10.0, 5, core::Spacing::Log}});
    QVERIFY(!core::validate(s));
    const double expected[] = {0.001, 0.01, 0.1, 1.0, 10.0};  // a decade per step
    for (std::size_t i = 0; i < 5; ++i) HSMC_COMPARE_NEAR(core::cellValues(s, i)[0], expected[i], 1e-14 * expected[i]);
    QCOMPARE(core::cellValues(s, 0)[0], 0.001);
    QCOMPARE(core::cellValues(s, 4)[0], 10.0);
}

void TestStudySpec::monteCarloDrawIsTheCellsOwn()
{
    const core::StudySpec small = monteCarlo(10, {{"x0.1", core::DistributionKind::Uniform, -0.2, 0.2},
                                                  {"err.theta1", core::DistributionKind::Normal, 0.0, 0.05}});
    core::StudySpec large = small;
    large.runs = 100000;
    // Cell 7's draw alone, after others, in a larger study, in reverse: always the same bits.
    const std::vector<double> alone = core::cellValues(small, 7);
    QCOMPARE(alone.size(), std::size_t{2});
    for (std::size_t i = 99999;; --i) {
        const std::vector<double> v = core::cellValues(large, i);
        if (i == 7) {
            QCOMPARE(v, alone);
            break;
        }
    }
    QCOMPARE(core::cellValues(large, 7), alone);
    // Different cells and different variables differ; another study seed gives another draw.
    QVERIFY(core::cellValues(small, 8) != alone);
    QVERIFY(alone[0] != alone[1]);
    core::StudySpec other = small;
    other.seed = small.seed + 1;
    QVERIFY(core::cellValues(other, 7) != alone);
}

void TestStudySpec::monteCarloMoments()
{
    // U[2, 4]: mean 3, sd 2/√12 = 0.57735; N(1, 0.5). With N = 10 000 the sample mean's standard
    // error is sd/100, the sample sd's about sd/√(2N) = sd/141: bounds of 5 standard errors.
    const std::size_t n = 10000;
    const core::StudySpec s = monteCarlo(n, {{"amplitude", core::DistributionKind::Uniform, 2.0, 4.0},
                                             {"err.theta2", core::DistributionKind::Normal, 1.0, 0.5}});
    QVERIFY(!core::validate(s));
    std::vector<double> u, g;
    double cross = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::vector<double> v = core::cellValues(s, i);
        QVERIFY(v[0] >= 2.0 && v[0] <= 4.0);
        u.push_back(v[0]);
        g.push_back(v[1]);
    }
    const Moments mu = moments(u), mg = moments(g);
    const double sdU = 2.0 / std::sqrt(12.0);
    HSMC_COMPARE_NEAR(mu.mean, 3.0, 5 * sdU / 100);
    HSMC_COMPARE_NEAR(mu.sd, sdU, 5 * sdU / std::sqrt(2.0 * n));
    HSMC_COMPARE_NEAR(mg.mean, 1.0, 5 * 0.5 / 100);
    HSMC_COMPARE_NEAR(mg.sd, 0.5, 5 * 0.5 / std::sqrt(2.0 * n));
    // The two variables of a cell are independent: correlation within 5/√N of 0.
    for (std::size_t i = 0; i < n; ++i) cross += (u[i] - mu.mean) * (g[i] - mg.mean);
    const double correlation = cross / (static_cast<double>(n - 1) * mu.sd * mg.sd);
    HSMC_COMPARE_NEAR(correlation, 0.0, 5.0 / 100);
    // A normal's tails: 2.5 % beyond each of mean ± 1.96 sd, binomial sd √(N·0.025·0.975) = 15.6.
    const auto above = std::count_if(g.begin(), g.end(), [](double x) { return x > 1.0 + 1.959964 * 0.5; });
    QVERIFY2(std::abs(static_cast<double>(above) - 250.0) < 5 * 15.6, std::to_string(above).c_str());
}

void TestStudySpec::cellSeeds()
{
    core::StudySpec s = grid({{"k", 1.0, 8.0, 64}});
    std::set<std::uint64_t> seeds;
    for (std::size_t i = 0; i < 64; ++i) {
        const std::uint64_t seed = core::cellSeed(s, i);
        QVERIFY(seed != 0);
        QVERIFY(seed < (std::uint64_t{1} << 53));  // survives a JSON number
        seeds.insert(seed);
        QCOMPARE(core::cellScenario(s, i).scenario.sim.seed, seed);
    }
    QCOMPARE(seeds.size(), std::size_t{64});
    s.perCellSeed = false;
    s.base.sim.seed = 42;
    QCOMPARE(core::cellScenario(s, 5).scenario.sim.seed, std::uint64_t{42});
    // A study variable named seed overrides both rules.
    s.axes = {{"seed", 10.0, 13.0, 4}};
    s.perCellSeed = true;
    QVERIFY(!core::validate(s));
    QCOMPARE(core::cellScenario(s, 2).scenario.sim.seed, std::uint64_t{12});
}

void TestStudySpec::scenarioSetsEveryLaneThatReads()
{
    // Lanes HRSMC | HRFSMC (the paper's case). c1 is read by both; eta only by HRSMC; k1 only by HRFSMC.
    core::StudySpec s = grid({{"c1", 5.0, 6.0, 2}, {"eta", 2.0, 3.0, 2}});
    QVERIFY(!core::validate(s));
    const core::CellScenario c = core::cellScenario(s, 3);  // c1 = 6, eta = 3
    QVERIFY(!c.refused);
    QCOMPARE(c.scenario.lanes[0].params.c[0], 6.0);
    QCOMPARE(c.scenario.lanes[1].params.c[0], 6.0);
    QCOMPARE(c.scenario.lanes[0].params.eta, 3.0);
    QCOMPARE(c.scenario.lanes[1].params.eta, 1.427);  // the paper's, left alone
    s.axes = {{"k1", 0.01, 1.0, 2}};
    const core::CellScenario f = core::cellScenario(s, 1);
    QCOMPARE(f.scenario.lanes[1].params.fuzzy.k1, 1.0);
    QCOMPARE(f.scenario.lanes[0].params.fuzzy.k1, 0.01);
}

void TestStudySpec::scenarioSimulationAndInitialState()
{
    core::StudySpec s = grid({{"x0.3", -0.4, 0.4, 3}, {"err.theta1", -0.1, 0.1, 3}});
    QVERIFY(!core::validate(s));
    const core::CellScenario c = core::cellScenario(s, 5);  // x0.3 = 0.4, err.theta1 = 0
    QVERIFY(!c.refused);
    QCOMPARE(c.scenario.x0[2], 0.4);
    QCOMPARE(c.scenario.x0[0], 0.1);                        // the paper's x1(0), left alone
    const core::CellScenario e = core::cellScenario(s, 6);  // x0.3 = −0.4, err.theta1 = 0.1
    QCOMPARE(e.scenario.truePlant.error.at("theta1"), 0.1);
    s.axes = {{"amplitude", 0.0, 0.3, 4}};
    QCOMPARE(core::cellScenario(s, 3).scenario.sim.amplitude, 0.3);
}

void TestStudySpec::scenarioRefusesABadValue()
{
    // k from −1: the corner k = −1 is refused by the controller's own check, so the study is too.
    core::StudySpec s = grid({{"k", -1.0, 1.0, 3}});
    const auto why = core::validate(s);
    QVERIFY(why);
    QVERIFY2(why->find("k") != std::string::npos, why->c_str());
    const core::CellScenario c = core::cellScenario(s, 0);
    QVERIFY(c.refused);
    QVERIFY2(c.refused->find("k = -1") != std::string::npos, c.refused->c_str());
    QVERIFY(!core::cellScenario(s, 2).refused);
    // Outside the study: refused, not a crash.
    QVERIFY(core::cellScenario(s, 3).refused);
    // A fractional seed is not a seed: refused with its reason.
    core::StudySpec seeds = grid({{"seed", 1.0, 2.0, 3}});
    QVERIFY(core::cellScenario(seeds, 1).refused);
}

void TestStudySpec::coarseToFineOrder()
{
    const core::StudySpec s = grid({{"c1", 4.5, 7.0, 64}, {"k", 1.0, 8.0, 64}});
    const std::vector<std::size_t> order = core::coarseToFine(s);
    QCOMPARE(order.size(), std::size_t{4096});
    std::vector<std::size_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::size_t> every(4096);
    std::iota(every.begin(), every.end(), std::size_t{0});
    QCOMPARE(sorted, every);  // a permutation
    // The first 1/16 is the stride-4 subgrid (an even 16×16 picture), the first 1/4 stride 2.
    auto onStride = [](std::size_t i, std::size_t stride) { return (i % 64) % stride == 0 && (i / 64) % stride == 0; };
    for (std::size_t k = 0; k < 256; ++k) QVERIFY(onStride(order[k], 4));
    for (std::size_t k = 0; k < 1024; ++k) QVERIFY(onStride(order[k], 2));
    for (std::size_t k = 1024; k < 4096; ++k) QVERIFY(!onStride(order[k], 2));
    QCOMPARE(order[0], std::size_t{0});
    // 5 × 3, worked by hand: stride 4 gives (0,0), (4,0); stride 2 adds (2,0), (0,2), (2,2), (4,2);
    // stride 1 the rest in index order (index = iy·5 + ix).
    const core::StudySpec odd = grid({{"c1", 4.5, 7.0, 5}, {"k", 1.0, 8.0, 3}});
    QCOMPARE(core::coarseToFine(odd), (std::vector<std::size_t>{0, 4, 2, 10, 12, 14, 1, 3, 5, 6, 7, 8, 9, 11, 13}));
    // Too many cells (validate refuses them): no order rather than a huge allocation.
    core::StudySpec huge = monteCarlo(std::size_t{1} << 40, {});
    QVERIFY(core::coarseToFine(huge).empty());
    // Monte-Carlo: in index order.
    const core::StudySpec mc = monteCarlo(5, {});
    QCOMPARE(core::coarseToFine(mc), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

void TestStudySpec::validateNamesTheProblem_data()
{
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("words");
    QTest::newRow("unknown variable") << 0 << "'c9' is not a study variable";
    QTest::newRow("one point") << 1 << "at least 2 points";
    QTest::newRow("log from 0") << 2 << "log axis";
    QTest::newRow("from above to") << 3 << "must be below";
    QTest::newRow("twice") << 4 << "varied twice";
    QTest::newRow("no runs") << 5 << "at least 1 run";
    QTest::newRow("negative sd") << 6 << "standard deviation";
    QTest::newRow("too many cells") << 7 << "more than";
    QTest::newRow("no axis") << 8 << "one or two axes";
    QTest::newRow("nobody reads it") << 9 << "no controller";
}

void TestStudySpec::validateNamesTheProblem()
{
    QFETCH(int, which);
    QFETCH(QString, words);
    core::StudySpec s = grid({{"c1", 4.0, 6.0, 8}});
    switch (which) {
        case 0:
            s.axes[0].name = "c9";
            break;
        case 1:
            s.axes[0].points = 1;
            break;
        case 2:
            s.axes[0] = {"k1", 0.0, 1.0, 4, core::Spacing::Log};
            break;
        case 3:
            s.axes[0] = {"k", 3.0, 1.0, 4};
            break;
        case 4:
            s.axes.push_back({"c1", 4.0, 6.0, 8});
            break;
        case 5:
            s = monteCarlo(0, {});
            break;
        case 6:
            s = monteCarlo(10, {{"amplitude", core::DistributionKind::Normal, 0.1, -0.1}});
            break;
        case 7:
            s.axes = {{"c1", 4.0, 6.0, 2000}, {"k", 1.0, 2.0, 2000}};
            break;
        case 8:
            s.axes.clear();
            break;
        case 9:
            s.base.lanes = {core::Lane{"hrfsmc", s.base.lanes[1].params}};
            s.axes[0] = {"eta", 1.0, 2.0, 4};
            break;
    }
    const auto why = core::validate(s);
    QVERIFY(why);
    QVERIFY2(QString::fromStdString(*why).contains(words), why->c_str());
}

void TestStudySpec::variablesOfThePendubot()
{
    const auto plant = core::makePlant("pendubot");
    const auto vars = core::studyVariables("pendubot");
    auto find = [&](const std::string& name) { return core::studyVariable("pendubot", name); };
    // Every controller parameter, x0 component and true-plant error of the plant is there.
    for (const std::string& name : core::parameterNames(2)) QVERIFY2(find(name), name.c_str());
    for (const char* name : {"x0.1", "x0.2", "x0.3", "x0.4", "amplitude", "seed", "ts", "err.theta1", "err.g",
                             "fric.v1", "fric.c2", "u_max", "lag", "sigma4", "actuation_delay"})
        QVERIFY2(find(name), name);
    QVERIFY(!find("x0.5"));
    QVERIFY(!find("fric.v3"));
    // The paper's values (Vu, Huang & Tran 2019, section 5.1) and a default c1 range around it.
    const auto c1 = find("c1");
    QCOMPARE(c1->paper, 5.807);
    QCOMPARE(c1->unit, std::string("1/s"));
    HSMC_COMPARE_NEAR(c1->lo, 0.7 * 5.807, 1e-12);
    // Up to 1.3 × the paper's (where the Pendubot's runs fail, c1 ≈ 7.5), not to c_10 = 66.97.
    HSMC_COMPARE_NEAR(c1->hi, 1.3 * 5.807, 1e-12);
    QVERIFY(c1->hi < plant->slopeBounds()[0]);
    const auto x1 = find("x0.1");
    QCOMPARE(x1->paper, 0.1);
    QCOMPARE(x1->unit, std::string("rad"));
    HSMC_COMPARE_NEAR(x1->lo, -0.1, 1e-15);
    HSMC_COMPARE_NEAR(x1->hi, 0.3, 1e-15);
    QCOMPARE(find("k")->paper, 3.687);
    for (const auto& v : vars) QVERIFY2(v.lo < v.hi, v.name.c_str());
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)core::studyVariables("no-such-plant"));
}

void TestStudySpec::guides()
{
    // The Pendubot's slope bound c_10 = g·|(t3 t5 − t2 t4)/(t1 t2 − t3²)| = 66.97 (the paper's
    // eq. 4 with its section 5.1 parameters) and the singular layer weight ≈ 1.896 with the
    // paper's other gains.
    core::StudySpec s = grid({{"c1", 4.5, 7.0, 8}, {"lambda1", 1.0, 3.0, 8}});
    const auto g = core::studyGuides(s);
    QCOMPARE(g.size(), std::size_t{2});
    QCOMPARE(g[0].axis, std::size_t{0});
    HSMC_COMPARE_NEAR(g[0].value, 66.97, 0.005);
    QCOMPARE(g[0].label, std::string("c₁₀ = 66.97"));
    QCOMPARE(g[1].axis, std::size_t{1});
    HSMC_COMPARE_NEAR(g[1].value, 1.896, 0.0005);
    const auto plant = core::makePlant("pendubot");
    QVERIFY(std::isnan(core::singularLambda1(*plant, [] {
        core::ControllerParams p;
        p.n = 1;
        return p;
    }())));
    s.axes = {{"k", 1.0, 8.0, 8}};
    QVERIFY(core::studyGuides(s).empty());
}

QTEST_APPLESS_MAIN(TestStudySpec)
#include "tst_studyspec.moc"
