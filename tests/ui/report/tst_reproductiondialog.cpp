// SPDX-License-Identifier: MIT
// ReproductionDialog through its prompts: on success it asks "Done — open the report?" and opens
// report.html; a cancel says "cancelled" and nothing else; a failure warns with the error naming
// the folder. The progress dialog's own Cancel button is clicked, as a user would.
#include "ReproductionDialog.h"

#include <QDir>
#include <QFile>
#include <QProgressDialog>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QWidget>
#include <QtTest>

#include <memory>

using namespace hsmc;
using report::ReproductionDialog;
using report::ReproductionResult;

namespace {

constexpr int kWaitMs = 300000;

// What the prompts were asked, and the answers they give.
struct Script {
    QString folder;
    QMessageBox::StandardButton durations = QMessageBox::Yes;
    QMessageBox::StandardButton done = QMessageBox::Open;
    QStringList asked, warned, informed, folderTitles;
    QList<QUrl> opened;

    report::ReproductionPrompts prompts()
    {
        report::ReproductionPrompts p;
        p.directory = [this](const QString& title) {
            folderTitles << title;
            return folder;
        };
        p.ask = [this](const QString&, const QString& text, QMessageBox::StandardButtons, QMessageBox::StandardButton) {
            asked << text;
            if (text.contains("full durations")) return durations;
            if (text.startsWith(QStringLiteral("Done — open the report?"))) return done;
            return QMessageBox::Cancel;
        };
        p.warn = [this](const QString&, const QString& text) { warned << text; };
        p.inform = [this](const QString&, const QString& text) { informed << text; };
        p.openUrl = [this](const QUrl& url) { opened << url; };
        return p;
    }
};

report::ReproduceOptions small()
{
    report::ReproduceOptions o;
    o.durationScale = 0.05;
    o.figureSize = {320, 200, 72.0};
    o.svg = false;
    return o;
}

}  // namespace

class TestReproductionDialog : public QObject {
    Q_OBJECT

private slots:
    void successAsksToOpenTheReport()
    {
        QTemporaryDir tmp;
        QWidget window;
        window.show();
        Script s;
        s.folder = tmp.filePath("out");
        ReproductionDialog* d = ReproductionDialog::start(&window, s.prompts(), small());
        QVERIFY(d);
        QSignalSpy finished(d, &ReproductionDialog::finished);
        QVERIFY(d->progressDialog());
        QCOMPARE(d->progressDialog()->objectName(), QString("reproduceProgress"));
        QVERIFY(d->progressDialog()->isVisible());
        QVERIFY(finished.wait(kWaitMs));
        const auto r = finished.first().first().value<ReproductionResult>();
        QVERIFY2(r.succeeded(), qPrintable(r.message));
        QCOMPARE(s.asked.size(), 2);
        QVERIFY(s.asked[1].startsWith("Done — open the report?"));
        QVERIFY2(s.asked[1].contains(QDir::toNativeSeparators(s.folder)), qPrintable(s.asked[1]));
        QCOMPARE(s.opened, (QList<QUrl>{QUrl::fromLocalFile(QDir(s.folder).filePath("report.html"))}));
        QVERIFY(QFile::exists(QDir(s.folder).filePath("report.html")));
        QVERIFY(s.warned.isEmpty());
        QVERIFY(s.informed.isEmpty());
        QTRY_VERIFY(window.findChildren<QProgressDialog*>().isEmpty());  // gone once it has said how it ended
    }

    void closeLeavesTheReportUnopened()
    {
        QTemporaryDir tmp;
        QWidget window;
        Script s;
        s.folder = tmp.filePath("out");
        s.done = QMessageBox::Close;
        ReproductionDialog* d = ReproductionDialog::start(&window, s.prompts(), small());
        QVERIFY(d);
        QSignalSpy finished(d, &ReproductionDialog::finished);
        QVERIFY(finished.wait(kWaitMs));
        QCOMPARE(s.asked.size(), 2);
        QVERIFY(s.opened.isEmpty());
    }

    void cancelSaysCancelled_data()
    {
        QTest::addColumn<QString>("how");
        QTest::newRow("Cancel button") << "button";
        QTest::newRow("Escape") << "escape";
        QTest::newRow("closing the dialog") << "close";
    }
    void cancelSaysCancelled()
    {
        QFETCH(QString, how);
        QTemporaryDir tmp;
        QWidget window;
        window.show();
        Script s;
        s.folder = tmp.filePath("out");
        ReproductionDialog* d = ReproductionDialog::start(&window, s.prompts(), small());
        QVERIFY(d);
        QSignalSpy finished(d, &ReproductionDialog::finished);
        QPointer<QProgressDialog> progress = d->progressDialog();
        bool clicked = false;
        // The user cancels once the first figure is drawn.
        connect(&d->runner(), &report::ReproductionRunner::progress, this, [&](int, int, const QString& what) {
            if (clicked || !what.startsWith("drew ") || !progress) return;
            clicked = true;
            if (how == "button") {
                auto* button = progress->findChild<QPushButton*>();
                QVERIFY(button);
                QTest::mouseClick(button, Qt::LeftButton);
            } else if (how == "escape") {
                QTest::keyClick(progress, Qt::Key_Escape);
            } else {
                progress->close();
            }
        });
        QVERIFY(finished.wait(kWaitMs));
        QVERIFY(clicked);
        const auto r = finished.first().first().value<ReproductionResult>();
        QVERIFY(r.status == ReproductionResult::Status::Cancelled);
        QCOMPARE(s.asked.size(), 1);  // the durations only: no "Done"
        QCOMPARE(s.informed.size(), 1);
        QVERIFY2(s.informed[0].contains("cancelled"), qPrintable(s.informed[0]));
        QVERIFY(s.warned.isEmpty());
        QVERIFY(s.opened.isEmpty());
        QVERIFY(!QFile::exists(QDir(s.folder).filePath("report.md")));
    }

    void failureWarnsNamingTheFolder()
    {
        QTemporaryDir tmp;
        QFile blocker(tmp.filePath("a-file"));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        QWidget window;
        Script s;
        s.folder = tmp.filePath("a-file/out");  // a parent is a file: cannot be made
        ReproductionDialog* d = ReproductionDialog::start(&window, s.prompts(), small());
        QVERIFY(d);
        QSignalSpy finished(d, &ReproductionDialog::finished);
        QVERIFY(finished.wait(kWaitMs));
        QCOMPARE(s.warned.size(), 1);
        QVERIFY2(s.warned[0].contains(QDir::toNativeSeparators(s.folder)), qPrintable(s.warned[0]));
        QVERIFY(!s.warned[0].contains("cancelled"));
        QCOMPARE(s.asked.size(), 1);
        QVERIFY(s.informed.isEmpty());
        QVERIFY(s.opened.isEmpty());
    }

    void declinedQuestionsStartNothing_data()
    {
        QTest::addColumn<QString>("folder");
        QTest::addColumn<int>("durations");
        QTest::addColumn<int>("asked");
        QTest::newRow("no folder chosen") << QString() << int(QMessageBox::Yes) << 0;
        QTest::newRow("durations cancelled") << "out" << int(QMessageBox::Cancel) << 1;
    }
    void declinedQuestionsStartNothing()
    {
        QFETCH(QString, folder);
        QFETCH(int, durations);
        QFETCH(int, asked);
        QTemporaryDir tmp;
        QWidget window;
        Script s;
        s.folder = folder.isEmpty() ? QString() : tmp.filePath(folder);
        s.durations = QMessageBox::StandardButton(durations);
        QVERIFY(!ReproductionDialog::start(&window, s.prompts(), small()));
        QCOMPARE(s.asked.size(), asked);
        QVERIFY(window.findChildren<QProgressDialog*>().isEmpty());
        QVERIFY(s.folder.isEmpty() || !QFileInfo::exists(s.folder));
    }

    void quickLookShortensTheRuns()
    {
        QTemporaryDir tmp;
        QWidget window;
        Script s;
        s.folder = tmp.filePath("out");
        s.durations = QMessageBox::No;
        auto base = small();
        base.durationScale = 1.0;  // the quick look is 0.2 × the paper's durations
        ReproductionDialog* d = ReproductionDialog::start(&window, s.prompts(), base);
        QVERIFY(d);
        QSignalSpy finished(d, &ReproductionDialog::finished);
        QVERIFY(finished.wait(kWaitMs));
        const auto r = finished.first().first().value<ReproductionResult>();
        QVERIFY2(r.succeeded(), qPrintable(r.message));
        QFile csv(QDir(s.folder).filePath("default/pendubot-paper-k1-0.01.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        // Pendubot: 5 s × 0.2 = 1 s, rows t = 0 … 1 s at Ts = 1 ms for two lanes, plus the header.
        int rows = 0;
        while (!csv.atEnd())
            if (!csv.readLine().startsWith('#')) ++rows;
        QCOMPARE(rows, 1 + 2 * 1001);
    }

    void aSecondStartRaisesTheRunningOne()
    {
        QTemporaryDir tmp;
        QWidget window;
        Script s;
        s.folder = tmp.filePath("out");
        ReproductionDialog* d = ReproductionDialog::start(&window, s.prompts(), small());
        QVERIFY(d);
        QSignalSpy finished(d, &ReproductionDialog::finished);
        Script again;
        again.folder = tmp.filePath("other");
        QCOMPARE(ReproductionDialog::start(&window, again.prompts(), small()), d);
        QVERIFY(again.folderTitles.isEmpty());  // asked nothing
        QVERIFY(finished.wait(kWaitMs));
        QVERIFY(!QFileInfo::exists(again.folder));
    }
};

QTEST_MAIN(TestReproductionDialog)
#include "tst_reproductiondialog.moc"
