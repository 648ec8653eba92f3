// SPDX-License-Identifier: MIT
// sim/EventLog: the text form documented in EventLog.h, worked by hand, and the log's order.
#include "sim/EventLog.h"

#include <QtTest>

using namespace hsmc::core;

class TestEventLog : public QObject {
    Q_OBJECT
private slots:
    void textFormIsTheDocumentedOne()
    {
        Event edit;
        edit.sample = 1200;
        edit.lanes = 2;
        edit.changes = {{"k1", "5"}, {"mismatch", "sat"}};
        QCOMPARE(QString::fromStdString(toText(edit)), QString("@1200 edit lanes=2 k1=5 mismatch=sat"));
        Event kick;
        kick.sample = 7;
        kick.kind = EventKind::Kick;
        kick.joint = 1;
        kick.size = -0.25;
        kick.duration = 0.05;
        QCOMPARE(QString::fromStdString(toText(kick)), QString("@7 kick joint=1 size=-0.25 duration=0.05"));
        for (const Event& e : {edit, kick}) {
            std::string why;
            const auto back = parseEvent(toText(e), &why);
            QVERIFY2(back, why.c_str());
            QVERIFY(*back == e);
        }
    }

    void badLinesAreRefusedWithAReason_data()
    {
        QTest::addColumn<QString>("line");
        QTest::addColumn<QString>("reason");
        QTest::newRow("empty") << ""
                               << "starts with @";
        QTest::newRow("no index") << "@ edit lanes=1 k=1"
                                  << "starts with @";
        QTest::newRow("negative index") << "@-1 edit lanes=1 k=1"
                                        << "starts with @";
        QTest::newRow("unknown kind") << "@3 nudge"
                                      << "unknown event kind 'nudge'";
        QTest::newRow("edit without lanes") << "@3 edit k=1"
                                            << "lanes=<mask>";
        QTest::newRow("edit without change") << "@3 edit lanes=1"
                                             << "no name=value";
        QTest::newRow("edit, not a pair") << "@3 edit lanes=1 k"
                                          << "'k' is not name=value";
        QTest::newRow("edit, empty value") << "@3 edit lanes=1 k="
                                           << "'k=' is not name=value";
        QTest::newRow("kick without duration") << "@3 kick joint=0 size=1"
                                               << "needs joint=";
        QTest::newRow("kick, zero duration") << "@3 kick joint=0 size=1 duration=0"
                                             << "duration=<seconds > 0>";
        QTest::newRow("kick, nan size") << "@3 kick joint=0 size=nan duration=0.05"
                                        << "size=<number>";
        QTest::newRow("kick, twice a joint") << "@3 kick joint=0 joint=1 size=1 duration=1"
                                             << "each once";
    }
    void badLinesAreRefusedWithAReason()
    {
        QFETCH(QString, line);
        QFETCH(QString, reason);
        std::string why;
        QVERIFY(!parseEvent(line.toStdString(), &why));
        QVERIFY2(QString::fromStdString(why).contains(reason), why.c_str());
    }

    void logStaysOrderedBySampleAndKeepsInsertionOrderWithinOne()
    {
        EventLog log;
        auto edit = [](std::uint64_t k, const char* value) {
            Event e;
            e.sample = k;
            e.lanes = 3;
            e.changes = {{"k", value}};
            return e;
        };
        log.add(edit(50, "a"));
        log.add(edit(10, "b"));
        log.add(edit(50, "c"));
        log.add(edit(30, "d"));
        QStringList order;
        for (const Event& e : log.events()) order << QString::fromStdString(e.changes[0].value);
        QCOMPARE(order.join(""), QString("bdac"));
        const auto [lo, hi] = log.at(50);
        QCOMPARE(hi - lo, std::size_t{2});
        QCOMPARE(log.events()[lo].changes[0].value, std::string("a"));
        const auto none = log.at(20);
        QCOMPARE(none.first, none.second);
        QCOMPARE(log.before(50).size(), std::size_t{2});
        QCOMPARE(log.before(0).size(), std::size_t{0});
    }
};

QTEST_APPLESS_MAIN(TestEventLog)
#include "tst_eventlog.moc"
