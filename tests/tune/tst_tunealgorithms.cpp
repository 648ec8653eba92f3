// SPDX-License-Identifier: MIT
// The product's optimiser setup (runAlgorithm: the algorithm settings, the population and
// generations from the budget, the seeding — the route tune() takes) on problems whose optimum is
// known in closed form: NSGA-II recovers the Pareto front of Schaffer's N.1 problem (f1 = x²,
// f2 = (x − 2)²; front x ∈ [0, 2], f2 = (√f1 − 2)²) and of ZDT1 (front f2 = 1 − √f1, all other
// variables 0), spread over f1's whole range; each single-objective algorithm finds the minimum of
// a shifted sphere and of Rosenbrock's valley (minimum 0 at (1, 1)); none spends more than its budget.
#include "tune/TuneAlgorithmRun.h"

#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <QTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>

using namespace hsmc;
using pagmo::vector_double;

namespace {

using Counter = std::shared_ptr<std::atomic<std::size_t>>;

// Schaffer N.1 on x ∈ [−10, 10].
struct Schaffer {
    Counter calls = std::make_shared<std::atomic<std::size_t>>(0);
    vector_double fitness(const vector_double& x) const
    {
        ++*calls;
        return {x[0] * x[0], (x[0] - 2.0) * (x[0] - 2.0)};
    }
    std::pair<vector_double, vector_double> get_bounds() const { return {{-10.0}, {10.0}}; }
    vector_double::size_type get_nobj() const { return 2; }
};

// ZDT1 with four variables in [0, 1]: f1 = x1, g = 1 + 9·mean(x2..x4), f2 = g·(1 − √(f1/g)).
struct Zdt1 {
    vector_double fitness(const vector_double& x) const
    {
        double sum = 0.0;
        for (std::size_t i = 1; i < x.size(); ++i) sum += x[i];
        const double g = 1.0 + 9.0 * sum / double(x.size() - 1);
        return {x[0], g * (1.0 - std::sqrt(x[0] / g))};
    }
    std::pair<vector_double, vector_double> get_bounds() const
    {
        return {vector_double(4, 0.0), vector_double(4, 1.0)};
    }
    vector_double::size_type get_nobj() const { return 2; }
};

// Σ (x_i − c_i)² on the unit box, minimum 0 at c.
const vector_double kCentre{0.2, 0.7, 0.45, 0.6};
struct Sphere {
    Counter calls = std::make_shared<std::atomic<std::size_t>>(0);
    vector_double fitness(const vector_double& x) const
    {
        ++*calls;
        double f = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) f += (x[i] - kCentre[i]) * (x[i] - kCentre[i]);
        return {f};
    }
    std::pair<vector_double, vector_double> get_bounds() const
    {
        return {vector_double(4, 0.0), vector_double(4, 1.0)};
    }
};

// Rosenbrock's valley on [−2, 2]², minimum 0 at (1, 1).
struct Rosenbrock {
    vector_double fitness(const vector_double& x) const
    {
        const double a = 1.0 - x[0];
        const double b = x[1] - x[0] * x[0];
        return {a * a + 100.0 * b * b};
    }
    std::pair<vector_double, vector_double> get_bounds() const { return {{-2.0, -2.0}, {2.0, 2.0}}; }
};

// The non-dominated members of a final population.
std::vector<vector_double> front(const pagmo::population& pop)
{
    const auto fronts = std::get<0>(pagmo::fast_non_dominated_sorting(pop.get_f()));
    std::vector<vector_double> out;
    for (const auto i : fronts.front()) out.push_back(pop.get_f()[i]);
    std::sort(out.begin(), out.end());
    return out;
}

// The largest step in f1 between neighbours of the front, its ends included.
double largestGap(const std::vector<vector_double>& f, double lo, double hi)
{
    double gap = f.front()[0] - lo;
    for (std::size_t i = 1; i < f.size(); ++i) gap = std::max(gap, f[i][0] - f[i - 1][0]);
    return std::max(gap, hi - f.back()[0]);
}

constexpr core::TuneAlgorithm kSingle[] = {core::TuneAlgorithm::Cmaes, core::TuneAlgorithm::Xnes,
                                           core::TuneAlgorithm::De,    core::TuneAlgorithm::Sade,
                                           core::TuneAlgorithm::Pso,   core::TuneAlgorithm::Sga};

}  // namespace

class TestTuneAlgorithms : public QObject {
    Q_OBJECT

private slots:
    void nsga2RecoversSchafferFront()
    {
        const Schaffer udp;
        const pagmo::problem prob{udp};
        const std::size_t budget = 2000;
        const pagmo::population pop = core::runAlgorithm(prob, core::TuneAlgorithm::Nsga2, budget, 7);
        QVERIFY(*udp.calls <= budget);
        const auto f = front(pop);
        QVERIFY(f.size() >= 20);  // of a population of 40
        // Every point within 0.01 of the curve (t², (t − 2)²), t ∈ [0, 2] (the front spans 4 × 4):
        // the distance by a scan of t in steps of 1e-4, fine against the tolerance.
        double worst = 0.0;
        for (const auto& p : f) {
            double d = INFINITY;
            for (int i = 0; i <= 20000; ++i) {
                const double t = 1e-4 * i;
                d = std::min(d, std::hypot(p[0] - t * t, p[1] - (t - 2.0) * (t - 2.0)));
            }
            QVERIFY2(d < 0.01, qPrintable(QString("f1 %1 f2 %2: %3 from the front").arg(p[0]).arg(p[1]).arg(d)));
            worst = std::max(worst, d);
        }
        qInfo("Schaffer: %zu non-dominated points, at most %.3g from the front, largest gap in f1 %.3g", f.size(),
              worst, largestGap(f, 0.0, 4.0));
        // Covered: from the end x = 0 (f1 = 0) to the end x = 2 (f1 = 4), no gap wider than an eighth
        // of that range (40 points spread evenly along the curve would leave gaps under 0.2).
        QVERIFY2(largestGap(f, 0.0, 4.0) < 0.5, qPrintable(QString::number(largestGap(f, 0.0, 4.0))));
    }

    void nsga2RecoversZdt1Front()
    {
        const pagmo::problem prob{Zdt1{}};
        const pagmo::population pop = core::runAlgorithm(prob, core::TuneAlgorithm::Nsga2, 4000, 3);
        const auto f = front(pop);
        QVERIFY(f.size() >= 20);
        // Above the front f2 = 1 − √f1 by g − 1 at most (times ≤ 1): within 0.02 of it in f2.
        double worst = 0.0;
        for (const auto& p : f) {
            const double curve = 1.0 - std::sqrt(p[0]);
            worst = std::max(worst, p[1] - curve);
            QVERIFY2(p[1] >= curve - 1e-12 && p[1] - curve < 0.02,
                     qPrintable(QString("f1 %1 f2 %2 curve %3").arg(p[0]).arg(p[1]).arg(curve)));
        }
        qInfo("ZDT1: %zu non-dominated points, at most %.3g above the front, largest gap in f1 %.3g", f.size(), worst,
              largestGap(f, 0.0, 1.0));
        QVERIFY2(largestGap(f, 0.0, 1.0) < 0.1, qPrintable(QString::number(largestGap(f, 0.0, 1.0))));
    }

    void singleObjectiveFindsSphereMinimum_data()
    {
        QTest::addColumn<int>("algorithm");
        for (const auto a : kSingle) QTest::newRow(std::string(core::toString(a)).c_str()) << int(a);
    }
    void singleObjectiveFindsSphereMinimum()
    {
        QFETCH(int, algorithm);
        const Sphere udp;
        const pagmo::problem prob{udp};
        const std::size_t budget = 1600;
        const pagmo::population pop = core::runAlgorithm(prob, core::TuneAlgorithm(algorithm), budget, 5);
        QVERIFY(*udp.calls <= budget);
        const vector_double x = pop.champion_x();
        for (std::size_t i = 0; i < x.size(); ++i)
            QVERIFY2(std::abs(x[i] - kCentre[i]) < 0.03,
                     qPrintable(QString("x%1 = %2, minimum at %3").arg(i).arg(x[i]).arg(kCentre[i])));
    }

    void singleObjectiveFindsRosenbrockMinimum_data()
    {
        // Tolerances on the distance to (1, 1) and on f: tight for the step-size adapting and
        // differential algorithms; PSO and the genetic algorithm, without step-size adaptation,
        // reach the curved valley but creep along it.
        QTest::addColumn<int>("algorithm");
        QTest::addColumn<double>("within");
        QTest::addColumn<double>("fAbove");
        for (const auto a : kSingle) {
            const bool loose = a == core::TuneAlgorithm::Pso || a == core::TuneAlgorithm::Sga;
            QTest::newRow(std::string(core::toString(a)).c_str())
                << int(a) << (loose ? 0.3 : 0.05) << (loose ? 0.05 : 0.005);
        }
    }
    void singleObjectiveFindsRosenbrockMinimum()
    {
        QFETCH(int, algorithm);
        QFETCH(double, within);
        QFETCH(double, fAbove);
        const pagmo::problem prob{Rosenbrock{}};
        const pagmo::population pop = core::runAlgorithm(prob, core::TuneAlgorithm(algorithm), 1600, 5);
        const vector_double x = pop.champion_x();
        QVERIFY2(std::hypot(x[0] - 1.0, x[1] - 1.0) < within && pop.champion_f()[0] < fAbove,
                 qPrintable(QString("(%1, %2), f %3").arg(x[0]).arg(x[1]).arg(pop.champion_f()[0])));
    }

    void firstPointsJoinTheInitialPopulation()
    {
        // The minimiser handed in as a first point is the champion at once.
        const pagmo::problem prob{Sphere{}};
        const pagmo::population pop = core::runAlgorithm(prob, core::TuneAlgorithm::Cmaes, 1600, 5, {kCentre});
        QCOMPARE(pop.champion_f()[0], 0.0);
    }

    void tooSmallBudgetIsRefused()
    {
        const pagmo::problem prob{Sphere{}};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)core::runAlgorithm(prob, core::TuneAlgorithm::De, 15, 1));
    }
};

QTEST_GUILESS_MAIN(TestTuneAlgorithms)
#include "tst_tunealgorithms.moc"
