// SPDX-License-Identifier: MIT
// The words the lab's tables write for a run's status, as the README documents runs.csv's
// status column, and that every word reads back as its status.
#include "sim/RunStatusWord.h"

#include <QTest>

using hsmc::core::RunStatus;

class TestRunStatusWord : public QObject {
    Q_OBJECT
private slots:
    void wordsAreTheDocumentedOnes()
    {
        QCOMPARE(hsmc::core::statusWord(RunStatus::Running), std::string_view("finished"));
        QCOMPARE(hsmc::core::statusWord(RunStatus::Diverged), std::string_view("diverged"));
        QCOMPARE(hsmc::core::statusWord(RunStatus::Fell), std::string_view("fell"));
        QCOMPARE(hsmc::core::statusWord(RunStatus::Singular), std::string_view("singular"));
        QCOMPARE(hsmc::core::statusWord(RunStatus::Refused), std::string_view("refused"));
        QCOMPARE(hsmc::core::statusWord(RunStatus::Cancelled), std::string_view("cancelled"));
    }
    void everyWordReadsBack()
    {
        for (RunStatus s : {RunStatus::Running, RunStatus::Diverged, RunStatus::Fell, RunStatus::Singular,
                            RunStatus::Refused, RunStatus::Cancelled})
            QCOMPARE(hsmc::core::statusFromWord(hsmc::core::statusWord(s)), std::optional<RunStatus>(s));
        QVERIFY(!hsmc::core::statusFromWord("running"));  // the simulator's name is not a file's word
        QVERIFY(!hsmc::core::statusFromWord("Fell"));
        QVERIFY(!hsmc::core::statusFromWord(""));
    }
};

QTEST_GUILESS_MAIN(TestRunStatusWord)
#include "tst_runstatusword.moc"
