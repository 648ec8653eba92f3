// SPDX-License-Identifier: MIT
// PaperReproduction with stand-ins for hsmc-cli (small shell scripts), on the offscreen platform:
// success is an exit code of 0 with report.md written — and is reported as success, with the
// offer to open the report; a cancel is reported only when the user pressed Cancel; a failure
// (an exit code, no report) is shown with the command's last lines. The progress bar follows the
// command's "[done/total] step" lines.
#include "PaperReproduction.h"

#include <QFile>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUrl>
#include <QtTest>

using hsmc::ui::LabPrompts;
using hsmc::ui::PaperReproduction;
using Outcome = hsmc::ui::PaperReproduction::Outcome;

Q_DECLARE_METATYPE(hsmc::ui::PaperReproduction::Outcome)

class TestPaperReproduction : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    LabPrompts prompts_;
    QStringList questions_, warnings_;
    QList<QUrl> opened_;
    QString outDir_;
    QWidget parent_;

    /// A stand-in for hsmc-cli: `script` runs with $OUT the --out folder.
    QString fakeCli(const QString& name, const QString& script)
    {
        const QString path = dir_.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly)) return {};
        f.write(("#!/bin/sh\nOUT=\"$3\"\n" + script + "\n").toUtf8());
        f.close();
        f.setPermissions(f.permissions() | QFileDevice::ExeOwner);
        return path;
    }
    static Outcome outcome(const QSignalSpy& spy) { return spy.first().first().value<Outcome>(); }

private slots:
    void initTestCase()
    {
        qRegisterMetaType<Outcome>();
        QVERIFY(dir_.isValid());
        prompts_.directory = [this](const QString&) { return outDir_; };
        prompts_.ask = [this](const QString&, const QString& text, QMessageBox::StandardButtons buttons,
                              QMessageBox::StandardButton) {
            questions_ << text;
            return buttons.testFlag(QMessageBox::Open) ? QMessageBox::Open : QMessageBox::No;  // the short run
        };
        prompts_.warn = [this](const QString&, const QString& text) { warnings_ << text; };
        prompts_.openUrl = [this](const QUrl& url) { opened_ << url; };
    }
    void init()
    {
        questions_.clear();
        warnings_.clear();
        opened_.clear();
        static int n = 0;
        outDir_ = dir_.filePath(QStringLiteral("out%1").arg(++n));
        QDir().mkpath(outDir_);
    }

    void aRunThatWritesItsReportSucceeds()
    {
        PaperReproduction r(prompts_, &parent_);
        r.setProgram(fakeCli(QStringLiteral("ok.sh"), QStringLiteral("echo '[  1/  2] pendubot' >&2\n"
                                                                     "echo '[  2/  2] report' >&2\n"
                                                                     "echo '# report' > \"$OUT/report.md\"\n"
                                                                     "echo '<html/>' > \"$OUT/report.html\"\n"
                                                                     "exit 0")));
        QSignalSpy finished(&r, &PaperReproduction::finished);
        QSignalSpy message(&r, &PaperReproduction::message);
        r.start();
        QVERIFY(r.running());
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        QCOMPARE(outcome(finished), Outcome::Succeeded);
        QVERIFY(!r.running());
        QVERIFY(warnings_.isEmpty());
        for (const QVariantList& m : message) QVERIFY(!m.first().toString().contains(QStringLiteral("cancel")));
        // The promised question, and the report opened.
        QCOMPARE(questions_.size(), 2);  // full or short, then done
        QVERIFY2(questions_[1].startsWith(QStringLiteral("Done")), qPrintable(questions_[1]));
        QVERIFY(questions_[1].contains(QStringLiteral("Open the report?")));
        QCOMPARE(opened_.size(), 1);
        QCOMPARE(opened_[0], QUrl::fromLocalFile(QDir(outDir_).filePath(QStringLiteral("report.html"))));
    }

    void theProgressBarFollowsTheSteps()
    {
        PaperReproduction r(prompts_, &parent_);
        r.setProgram(fakeCli(QStringLiteral("slow.sh"), QStringLiteral("echo '[  3/  8] figures' >&2\n"
                                                                       "sleep 2\n"
                                                                       "echo '# report' > \"$OUT/report.md\"")));
        QSignalSpy finished(&r, &PaperReproduction::finished);
        r.start();
        QProgressDialog* dlg = parent_.findChild<QProgressDialog*>(QStringLiteral("reproduceProgress"));
        QVERIFY(dlg);
        QTRY_COMPARE_WITH_TIMEOUT(dlg->maximum(), 8, 10000);
        QCOMPARE(dlg->value(), 3);
        QCOMPARE(dlg->labelText(), QStringLiteral("figures"));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        QCOMPARE(outcome(finished), Outcome::Succeeded);
    }

    void cancelIsReportedOnlyWhenPressed()
    {
        PaperReproduction r(prompts_, &parent_);
        r.setProgram(
            fakeCli(QStringLiteral("long.sh"), QStringLiteral("echo '[  1/ 40] pendubot' >&2\nexec sleep 60")));
        QSignalSpy finished(&r, &PaperReproduction::finished);
        QSignalSpy message(&r, &PaperReproduction::message);
        r.start();
        QProgressDialog* dlg = parent_.findChild<QProgressDialog*>(QStringLiteral("reproduceProgress"));
        QVERIFY(dlg);
        QTRY_COMPARE_WITH_TIMEOUT(dlg->maximum(), 40, 10000);
        auto* cancel = dlg->findChild<QPushButton*>();
        QVERIFY(cancel);
        QTest::mouseClick(cancel, Qt::LeftButton);  // the user's press
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        QCOMPARE(outcome(finished), Outcome::Cancelled);
        QVERIFY(warnings_.isEmpty());
        QCOMPARE(questions_.size(), 1);  // no "Done"
        QVERIFY(!message.isEmpty());
        QVERIFY(message.last().first().toString().contains(QStringLiteral("cancelled")));
    }

    void failuresSayWhatHappened_data()
    {
        QTest::addColumn<QString>("script");
        QTest::addColumn<QString>("expected");
        QTest::newRow("exit code") << "echo 'hsmc-cli: cannot write the figures' >&2\nexit 1"
                                   << "exit code 1";
        QTest::newRow("no report") << "echo '[  1/  1] nothing' >&2\nexit 0"
                                   << "no report.md";
        QTest::newRow("crash") << "kill -SEGV $$"
                               << "crashed";
    }
    void failuresSayWhatHappened()
    {
        QFETCH(QString, script);
        QFETCH(QString, expected);
        PaperReproduction r(prompts_, &parent_);
        r.setProgram(fakeCli(QStringLiteral("bad.sh"), script));
        QSignalSpy finished(&r, &PaperReproduction::finished);
        r.start();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 20000);
        QCOMPARE(outcome(finished), Outcome::Failed);
        QCOMPARE(warnings_.size(), 1);
        QVERIFY2(warnings_[0].contains(expected), qPrintable(warnings_[0]));
        if (expected == QStringLiteral("exit code 1")) QVERIFY(warnings_[0].contains(QStringLiteral("cannot write")));
        QCOMPARE(questions_.size(), 1);
    }

    void aMissingCommandIsSaid()
    {
        PaperReproduction r(prompts_, &parent_);
        r.setProgram(dir_.filePath(QStringLiteral("not-there")));
        QSignalSpy finished(&r, &PaperReproduction::finished);
        r.start();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 10000);
        QCOMPARE(outcome(finished), Outcome::Failed);
        QCOMPARE(warnings_.size(), 1);
        QVERIFY(warnings_[0].contains(QStringLiteral("did not start")));
    }
};

QTEST_MAIN(TestPaperReproduction)
#include "tst_paperreproduction.moc"
