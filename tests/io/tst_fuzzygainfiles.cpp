// SPDX-License-Identifier: MIT
// ui/io/FuzzyGainFiles: the fuzzy gain saved to and loaded from disk. A save goes through
// QSaveFile (refused parameters leave the old file as it was); a load reads only a bounded
// regular file — a folder, a FIFO, an oversized or a missing file is refused with the path —
// and takes the format from the text before the suffix.
#include "io/FuzzyGainFiles.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

using hsmc::core::FuzzyFileFormat;
using hsmc::core::FuzzyParams;
using hsmc::io::FuzzyGainFiles;

class TestFuzzyGainFiles : public QObject {
    Q_OBJECT
private slots:
    void saveThenLoad_data();
    void saveThenLoad();
    void refusedParametersKeepTheOldFile();
    void unwritablePathIsNamed();
    void loadRefusals();
    void formatFromTextBeforeSuffix();
};

void TestFuzzyGainFiles::saveThenLoad_data()
{
    QTest::addColumn<FuzzyFileFormat>("format");
    QTest::newRow("fis") << FuzzyFileFormat::Fis;
    QTest::newRow("fll") << FuzzyFileFormat::Fll;
}

void TestFuzzyGainFiles::saveThenLoad()
{
    QFETCH(FuzzyFileFormat, format);
    QTemporaryDir dir;
    FuzzyParams f;
    f.peaks = {-1.1, -0.6, -0.2, 0.05, 0.3, 0.7, 0.9};
    f.centres = {1.0, 0.5, 0.25, 0.0, 0.125, 0.75, 2.0};
    f.k1 = 0.3;
    const QString path = dir.filePath(QStringLiteral("gain.out"));
    QString error;
    QVERIFY2(FuzzyGainFiles::save(path, f, 0.02, format, &error), qPrintable(error));
    const auto got = FuzzyGainFiles::load(path, &error);
    QVERIFY2(got.ok(), qPrintable(error));
    QCOMPARE(got.sScale, 0.02);
    QCOMPARE(got.fuzzy.k1, 0.3);
    for (int j = 0; j < hsmc::core::kFuzzySets; ++j) {
        QVERIFY(got.fuzzy.peaks[j] == f.peaks[j]);
        QVERIFY(got.fuzzy.centres[j] == f.centres[j]);
    }
}

void TestFuzzyGainFiles::refusedParametersKeepTheOldFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("gain.fis"));
    QVERIFY(FuzzyGainFiles::save(path, FuzzyParams{}, 1.0, FuzzyFileFormat::Fis));
    QFile before(path);
    QVERIFY(before.open(QIODevice::ReadOnly));
    const QByteArray old = before.readAll();
    before.close();
    FuzzyParams bad;
    bad.k1 = -1.0;
    QString error;
    QVERIFY(!FuzzyGainFiles::save(path, bad, 1.0, FuzzyFileFormat::Fis, &error));
    QVERIFY2(error.contains(QStringLiteral("not saved")) && error.contains(QStringLiteral("k1")), qPrintable(error));
    QFile after(path);
    QVERIFY(after.open(QIODevice::ReadOnly));
    QCOMPARE(after.readAll(), old);
}

void TestFuzzyGainFiles::unwritablePathIsNamed()
{
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("plain"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.close();
    const QString path = file + QStringLiteral("/gain.fll");  // a file is no folder, even for root
    QString error;
    QVERIFY(!FuzzyGainFiles::save(path, FuzzyParams{}, 1.0, FuzzyFileFormat::Fll, &error));
    QVERIFY2(error.contains(path), qPrintable(error));
}

void TestFuzzyGainFiles::loadRefusals()
{
    QTemporaryDir dir;
    QString error;
    QVERIFY(!FuzzyGainFiles::load(dir.filePath(QStringLiteral("none.fis")), &error).ok());
    QVERIFY2(error.endsWith(QStringLiteral("none.fis: no such file")), qPrintable(error));
    QVERIFY(!FuzzyGainFiles::load(dir.path(), &error).ok());
    QVERIFY2(error.contains(QStringLiteral("is a folder")), qPrintable(error));
    const QString fifo = dir.filePath(QStringLiteral("pipe.fll"));
    QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QVERIFY(!FuzzyGainFiles::load(fifo, &error).ok());  // returns at once: nothing opens the FIFO
    QVERIFY2(error.contains(QStringLiteral("is not a regular file")), qPrintable(error));
    QFile big(dir.filePath(QStringLiteral("big.fis")));
    QVERIFY(big.open(QIODevice::WriteOnly));
    QVERIFY(big.resize(FuzzyGainFiles::kMaxBytes + 1));
    big.close();
    QVERIFY(!FuzzyGainFiles::load(big.fileName(), &error).ok());
    QVERIFY2(error.contains(QStringLiteral("too large")), qPrintable(error));
    QFile other(dir.filePath(QStringLiteral("notes.txt")));
    QVERIFY(other.open(QIODevice::WriteOnly));
    other.write("FUNCTION_BLOCK tipper\n");
    other.close();
    QVERIFY(!FuzzyGainFiles::load(other.fileName(), &error).ok());
    QVERIFY2(error.contains(QStringLiteral("is neither a .fis file")), qPrintable(error));
    // A refusal of the structure names the path and the line.
    QFile wrong(dir.filePath(QStringLiteral("wrong.fll")));
    QVERIFY(wrong.open(QIODevice::WriteOnly));
    wrong.write("Engine: x\nInputVariable: a\n  range: -1 1\n  term: A Triangle -1 0 1\nInputVariable: b\n");
    wrong.close();
    QVERIFY(!FuzzyGainFiles::load(wrong.fileName(), &error).ok());
    QCOMPARE(error, QDir::toNativeSeparators(wrong.fileName()) + QStringLiteral(": line 5: input 'b' has no range"));
}

void TestFuzzyGainFiles::formatFromTextBeforeSuffix()
{
    QTemporaryDir dir;
    const QString fll = dir.filePath(QStringLiteral("gain.fll"));
    QVERIFY(FuzzyGainFiles::save(fll, FuzzyParams{}, 1.0, FuzzyFileFormat::Fll));
    const QString misnamed = dir.filePath(QStringLiteral("gain.fis"));
    QVERIFY(QFile::copy(fll, misnamed));
    QString error;
    QVERIFY2(FuzzyGainFiles::load(misnamed, &error).ok(), qPrintable(error));
    QCOMPARE(FuzzyGainFiles::formatOf(QStringLiteral("/x/y.FLL")), FuzzyFileFormat::Fll);
    QVERIFY(!FuzzyGainFiles::formatOf(QStringLiteral("/x.fis/y")));
}

QTEST_GUILESS_MAIN(TestFuzzyGainFiles)
#include "tst_fuzzygainfiles.moc"
