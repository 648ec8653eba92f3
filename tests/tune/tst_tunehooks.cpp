// SPDX-License-Identifier: MIT
// The tuner's live hook: each batch's evaluations reach TuneHooks::evaluated once, in order, just
// before progress reports the count after that batch; together they are the result's record, and a
// cancel set from the hook stops the tuning with every evaluation delivered so far in the result.
#include "tune/Tuner.h"

#include <QTest>

#include <atomic>

using namespace hsmc;

namespace {
core::TuneSetup smallSetup(std::size_t budget)
{
    core::TuneSetup t;
    t.base = core::Scenario::paper("pendubot");
    t.base.lanes = {t.base.lanes[0]};
    t.base.duration = 1.0;
    t.free = {{"c1", 3.0, 7.0}, {"k", 1.0, 6.0}};
    t.cost.terms = {{core::TuneMetric::Iae, 1.0}};
    t.budget = budget;
    t.seed = 5;
    t.threads = 2;
    return t;
}
}  // namespace

class TestTuneHooks : public QObject {
    Q_OBJECT
private slots:
    void everyEvaluationArrivesOnceInOrderBeforeItsProgress()
    {
        std::vector<core::TuneEvaluation> seen;
        std::vector<std::size_t> batchEnds, progressDone;
        core::TuneHooks hooks;
        hooks.evaluated = [&](std::span<const core::TuneEvaluation> batch) {
            QVERIFY(!batch.empty());
            seen.insert(seen.end(), batch.begin(), batch.end());
            batchEnds.push_back(seen.size());
        };
        hooks.progress = [&](std::size_t done, std::size_t, double) { progressDone.push_back(done); };
        // CMA-ES on 24 evaluations: a population of 8 (the smallest), then two generations of 8.
        auto out = core::tune(smallSetup(24), hooks);
        QVERIFY(std::holds_alternative<core::TuneResult>(out));
        const core::TuneResult& r = std::get<core::TuneResult>(out);
        QCOMPARE(r.evaluations.size(), std::size_t{24});
        QCOMPARE(seen.size(), r.evaluations.size());
        // The initial population comes as one batch; then CMA-ES's candidates (one batch each, or
        // a generation at once) up to the budget.
        QVERIFY(batchEnds.size() >= 3);
        QCOMPARE(batchEnds.front(), std::size_t{8});
        QCOMPARE(batchEnds.back(), std::size_t{24});
        for (std::size_t b = 1; b < batchEnds.size(); ++b) QVERIFY(batchEnds[b] > batchEnds[b - 1]);
        QCOMPARE(progressDone, batchEnds);  // progress follows each batch with its count
        for (std::size_t i = 0; i < seen.size(); ++i) {
            QCOMPARE(seen[i].index, i);
            QCOMPARE(seen[i].values, r.evaluations[i].values);
            QCOMPARE(seen[i].cost.cost, r.evaluations[i].cost.cost);
        }
    }

    void aCancelFromTheHookKeepsWhatWasDelivered()
    {
        std::atomic<bool> cancel{false};
        std::size_t delivered = 0;
        core::TuneHooks hooks;
        hooks.cancel = &cancel;
        hooks.evaluated = [&](std::span<const core::TuneEvaluation> batch) {
            delivered += batch.size();
            cancel = true;  // after the first batch
        };
        auto out = core::tune(smallSetup(400), hooks);
        QVERIFY(std::holds_alternative<core::TuneResult>(out));
        const core::TuneResult& r = std::get<core::TuneResult>(out);
        QVERIFY(r.cancelled);
        QCOMPARE(r.evaluations.size(), delivered);
        QVERIFY(delivered < std::size_t{400});
    }
};

QTEST_GUILESS_MAIN(TestTuneHooks)
#include "tst_tunehooks.moc"
