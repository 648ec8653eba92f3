// SPDX-License-Identifier: MIT
// The `faults` suite, the lab's own write paths: image export (PlotExport) and the run
// recording (RunRecorder, its roll within the budget and its CSV export), under real faults.
#include "FaultEnv.h"

#include "PlotExport.h"
#include "RunRecorder.h"
#include "io/Preset.h"
#include "io/RunBudget.h"
#include "io/TraceExport.h"

#include <QTemporaryDir>
#include <QTest>

#include <qwt_plot.h>
#include <qwt_plot_curve.h>

using namespace hsmc;
using namespace hsmc::ui;

namespace {

const QByteArray kOld = "the old image\n";

ImageExportOptions smallImage()
{
    ImageExportOptions o;
    o.unit = ImageExportOptions::Unit::Pixels;
    o.size = {320, 200};
    o.dpi = 96;
    return o;
}

SamplePair pairAt(double t)
{
    SamplePair p;
    p.lane[0].t = p.lane[1].t = t;
    p.lane[0].x[0] = t;
    p.lane[1].x[0] = -t;
    return p;
}

}  // namespace

class TestFaultsLab : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void imageExportOntoAFullDisk_data();
    void imageExportOntoAFullDisk();
    void imageExportOntoAFileSizeLimit_data();
    void imageExportOntoAFileSizeLimit();
    void imageExportOntoDevicesAndFifos();
    void theRecordingRollsWithinItsBudget();
    void aRecordingExportOntoAFullDiskKeepsTheOldFile();

private:
    QwtPlot* plot_ = nullptr;
    std::unique_ptr<QwtPlot> owner_;
};

void TestFaultsLab::initTestCase()
{
    owner_ = std::make_unique<QwtPlot>();
    plot_ = owner_.get();
    auto* curve = new QwtPlotCurve(QStringLiteral("x"));
    QVector<double> x, y;
    for (int i = 0; i < 200; ++i) {
        x << i * 0.01;
        y << std::sin(i * 0.1);
    }
    curve->setSamples(x, y);
    curve->attach(plot_);
    plot_->resize(400, 300);
    plot_->replot();
}

void TestFaultsLab::imageExportOntoAFullDisk_data()
{
    QTest::addColumn<QString>("suffix");
    for (const char* s : {"png", "svg", "pdf"}) QTest::newRow(s) << s;
}

void TestFaultsLab::imageExportOntoAFullDisk()
{
    QFETCH(QString, suffix);
    test::FullDisk disk;
    if (!disk.ok()) QSKIP(qPrintable("no full tmpfs: " + disk.why() + " (the file-size limit case covers it)"));
    const QString path = disk.filePath(QStringLiteral("old.") + suffix);
    QVERIFY(test::putFile(path, kOld));
    QVERIFY(disk.fill());
    const QStringList before = test::filesIn(disk.path());
    QString error;
    QVERIFY(!exportPlot(plot_, path, smallImage(), &error));
    QVERIFY2(error.contains(QStringLiteral("NOT saved")) && error.contains(QStringLiteral("No space left on device")),
             qPrintable(error));
    QCOMPARE(test::fileBytes(path), kOld);
    QCOMPARE(test::filesIn(disk.path()), before);
}

void TestFaultsLab::imageExportOntoAFileSizeLimit_data()
{
    imageExportOntoAFullDisk_data();
}

void TestFaultsLab::imageExportOntoAFileSizeLimit()
{
    QFETCH(QString, suffix);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("old.") + suffix);
    QVERIFY(test::putFile(path, kOld));
    QString error;
    bool ok = true;
    {
        test::FileSizeLimit limit(200);  // every format here is larger than 200 bytes
        ok = exportPlot(plot_, path, smallImage(), &error);
    }
    QVERIFY2(!ok, "the export reported success");
    QVERIFY2(error.contains(QStringLiteral("NOT saved")) && error.contains(QStringLiteral("File too large")),
             qPrintable(error));
    QCOMPARE(test::fileBytes(path), kOld);
    QCOMPARE(test::filesIn(dir.path()), QStringList{QFileInfo(path).fileName()});
    // Without the limit the same export works (the failure was the fault's).
    QVERIFY2(exportPlot(plot_, path, smallImage(), &error), qPrintable(error));
    QVERIFY(test::fileBytes(path) != kOld);
}

void TestFaultsLab::imageExportOntoDevicesAndFifos()
{
    QTemporaryDir dir;
    QString error;
    // A FIFO nobody reads: refused at once; one with a reader gets the PNG.
    const QString fifo = test::makeFifo(dir, QStringLiteral("image.png"));
    QVERIFY(!exportPlot(plot_, fifo, smallImage(), &error));
    QVERIFY2(error.contains(QStringLiteral("no program is reading")), qPrintable(error));
    {
        test::FifoDrain drain(fifo);
        QVERIFY2(exportPlot(plot_, fifo, smallImage(), &error), qPrintable(error));
        QVERIFY(drain.take().startsWith("\x89PNG"));
    }
    QVERIFY(test::isFifo(fifo));
    if (!test::isRoot()) QSKIP("mknod needs root: no device node of the test's own");
    QTemporaryDir devices;
    const QString null = test::makeCharDevice(devices, QStringLiteral("null.svg"), 1, 3);
    const QString full = test::makeCharDevice(devices, QStringLiteral("full.pdf"), 1, 7);
    QVERIFY2(exportPlot(plot_, null, smallImage(), &error), qPrintable(error));
    QVERIFY(test::isCharDevice(null, 1, 3));
    QVERIFY(!exportPlot(plot_, full, smallImage(), &error));
    QVERIFY2(error.contains(QStringLiteral("No space left on device")), qPrintable(error));
    QVERIFY(test::isCharDevice(full, 1, 7));
    QCOMPARE(test::filesIn(devices.path()), (QStringList{QStringLiteral("full.pdf"), QStringLiteral("null.svg")}));
}

void TestFaultsLab::theRecordingRollsWithinItsBudget()
{
    // The real budget: 1.25 GiB of raw pairs; a run of 30 min at Ts = 1 ms fits.
    QCOMPARE(static_cast<qint64>(RunRecorder::kCapacity * RunRecorder::kPairBytes) <= io::RunBudget::kRecordingBytes,
             true);
    QVERIFY(RunRecorder::kCapacity >= 1'800'000);
    // A small ring shows the roll: 250 pairs into 100 slots keeps pairs 150..249.
    RunRecorder rec;
    rec.setCapacity(100);
    const core::Scenario s = core::Scenario::paper("pendubot");
    rec.start(s);
    for (int k = 0; k < 250; ++k) {
        rec.add(pairAt(k * 1e-3));
        if (k % 7 == 6) rec.flush();  // batches that wrap around the ring's end
    }
    rec.flush();
    QCOMPARE(rec.total(), std::uint64_t{250});
    QCOMPARE(rec.count(), std::size_t{100});
    QVERIFY(rec.rolled());
    QCOMPARE(rec.firstTime(), 150e-3);
    QCOMPARE(rec.lastTime(), 249e-3);
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("run.csv"));
    QString error;
    QVERIFY2(rec.exportCsv(csv, {}, &error), qPrintable(error));
    const QByteArray text = test::fileBytes(csv);
    QVERIFY(text.contains("# The recording rolled: it keeps the most recent 100 samples per controller"));
    QVERIFY(text.contains("the 150 samples before them were dropped"));
    // The rows: pairs 150..249 in order, each as HRSMC then HRFSMC, x1 = ±t.
    QList<QByteArray> rows;
    for (const QByteArray& line : text.split('\n'))
        if (line.startsWith("HRSMC,") || line.startsWith("HRFSMC,")) rows << line;
    QCOMPARE(rows.size(), 200);
    for (int i = 0; i < 100; ++i) {
        const double t = (150 + i) * 1e-3;
        const QList<QByteArray> a = rows[2 * i].split(',');
        const QList<QByteArray> b = rows[2 * i + 1].split(',');
        QCOMPARE(a[0], QByteArray("HRSMC"));
        QCOMPARE(b[0], QByteArray("HRFSMC"));
        QCOMPARE(a[1].toDouble(), t);
        QCOMPARE(a[2].toDouble(), t);
        QCOMPARE(b[2].toDouble(), -t);
    }
    // The preset in the comments is still the run's start.
    const auto back = io::presetFromCsvComments(csv);
    QVERIFY2(back.ok(), qPrintable(back.error));
}

void TestFaultsLab::aRecordingExportOntoAFullDiskKeepsTheOldFile()
{
    RunRecorder rec;
    rec.start(core::Scenario::paper("pendubot"));
    for (int k = 0; k < 500; ++k) rec.add(pairAt(k * 1e-3));
    rec.flush();
    QString error;
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("old.csv"));
    QVERIFY(test::putFile(path, kOld));
    bool ok = true;
    {
        test::FileSizeLimit limit(4096);
        ok = rec.exportCsv(path, {}, &error);
    }
    QVERIFY(!ok);
    QVERIFY2(error.contains(QStringLiteral("NOT saved")) && error.contains(QStringLiteral("File too large")),
             qPrintable(error));
    QCOMPARE(test::fileBytes(path), kOld);
    test::FullDisk disk;
    if (!disk.ok()) return;
    const QString onFull = disk.filePath(QStringLiteral("old.csv"));
    QVERIFY(test::putFile(onFull, kOld));
    QVERIFY(disk.fill());
    QVERIFY(!rec.exportCsv(onFull, {}, &error));
    QVERIFY2(error.contains(QStringLiteral("No space left on device")), qPrintable(error));
    QCOMPARE(test::fileBytes(onFull), kOld);
}

QTEST_MAIN(TestFaultsLab)
#include "tst_faults_lab.moc"
