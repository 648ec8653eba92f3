// SPDX-License-Identifier: MIT
// LabWindow's files on the offscreen platform: presets (save → reopen, refusal), the modified
// marker, the session and the autosave (with a private QSettings path and QStandardPaths test
// mode, so the user's own settings are never touched), image export of a plot and of the
// dashboard, the run's CSV, failed exports, and a typed value outside a slider's range.
// Every dialog is answered through LabWindow::prompts().
#include "EditHistory.h"
#include "LabDocument.h"
#include "LabDriving.h"
#include "LabTuning.h"
#include "LabWindow.h"
#include "ParameterPanel.h"
#include "ParameterSlider.h"
#include "PlotExport.h"
#include "PlotPanel.h"
#include "RestoreOfferBar.h"

#include "io/Csv.h"
#include "io/Preset.h"
#include "io/SessionSettings.h"
#include "io/TraceExport.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QMenu>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include "Near.h"

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>

#include <fstream>
#include <set>

using namespace hsmc;
using hsmc::test::typeInto;
using hsmc::ui::ImageExportOptions;
using hsmc::ui::LabWindow;

namespace {
QByteArray json(const LabWindow& w)
{
    return io::presetToJson(w.bridge()->scenario());
}
QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}
void writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}
}  // namespace

class TestLabFiles : public QObject {
    Q_OBJECT

    QTemporaryDir settingsDir_;
    QTemporaryDir dir_;
    QString nextFile_;  // what the file prompt answers
    QStringList warnings_;
    QStringList questions_;
    QMessageBox::StandardButton answer_ = QMessageBox::Cancel;
    ImageExportOptions image_;

    /// A window whose dialogs are answered by this test.
    std::unique_ptr<LabWindow> makeWindow()
    {
        auto w = std::make_unique<LabWindow>(core::Scenario::paper("pendubot"));
        ui::LabPrompts& p = w->prompts();
        p.file = [this](const QString&, const QString&, bool, const QString&) { return nextFile_; };
        p.directory = [this](const QString&) { return dir_.path(); };
        p.warn = [this](const QString&, const QString& text) { warnings_ << text; };
        p.ask = [this](const QString&, const QString& text, QMessageBox::StandardButtons, QMessageBox::StandardButton) {
            questions_ << text;
            return answer_;
        };
        p.imageOptions = [this](ImageExportOptions& o, const QString&) {
            o = image_;
            return true;
        };
        p.openUrl = [](const QUrl&) {};
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
        return w;
    }
    /// An accepted edit through the real control: c1 of both controllers.
    static void editC1(LabWindow& w, const QString& value)
    {
        typeInto(w.parameters()->control(QStringLiteral("c1"))->spinBox(), value);
    }
    static void runBriefly(LabWindow& w, std::size_t samples)
    {
        w.run();
        QTRY_VERIFY_WITH_TIMEOUT(w.recorder().count() >= samples, 20000);
        w.pause();
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("hsmc-lab-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_labfiles"));
        // The lab's session format (io::SessionSettings); QSettings() here reads the same file.
        QSettings::setDefaultFormat(io::SessionSettings::format());
        QSettings::setPath(io::SessionSettings::format(), QSettings::UserScope, settingsDir_.path());
        QVERIFY(settingsDir_.isValid() && dir_.isValid());
        QVERIFY(QSettings().fileName().startsWith(settingsDir_.path()));
    }
    void init()
    {
        QSettings().clear();
        QFile::remove(LabWindow::autosavePath());
        QFile::remove(LabWindow::autosavePath() + QStringLiteral(".source"));
        QFile::remove(ui::LabDocument::offeredAutosavePath());
        warnings_.clear();
        questions_.clear();
        answer_ = QMessageBox::Cancel;
        image_ = ImageExportOptions{};
    }

    void saveThenReopenGivesTheSameScenario()
    {
        auto w = makeWindow();
        QVERIFY(w);
        QVERIFY(!w->isWindowModified());
        editC1(*w, QStringLiteral("4.5"));
        QCOMPARE(w->bridge()->scenario().lanes[0].params.c[0], 4.5);
        QVERIFY(w->isWindowModified());
        QVERIFY(w->windowTitle().contains(QStringLiteral("[*]")));

        nextFile_ = dir_.filePath(QStringLiteral("mine"));  // no suffix: .json is added
        w->action(QStringLiteral("actionSave"))->trigger();
        QVERIFY2(warnings_.isEmpty(), qPrintable(warnings_.join('\n')));
        QCOMPARE(w->currentFile(), dir_.filePath(QStringLiteral("mine.json")));
        QVERIFY(!w->isWindowModified());
        QVERIFY(w->windowTitle().startsWith(QStringLiteral("mine")));

        auto w2 = makeWindow();
        nextFile_ = dir_.filePath(QStringLiteral("mine.json"));
        w2->action(QStringLiteral("actionOpen"))->trigger();
        QVERIFY2(warnings_.isEmpty(), qPrintable(warnings_.join('\n')));
        QCOMPARE(json(*w2), json(*w));
        QVERIFY(!w2->isWindowModified());
        // Save writes to the same file again, without asking.
        editC1(*w2, QStringLiteral("3.25"));
        QVERIFY(w2->isWindowModified());
        nextFile_.clear();
        w2->action(QStringLiteral("actionSave"))->trigger();
        QVERIFY(!w2->isWindowModified());
        QCOMPARE(io::loadPreset(dir_.filePath(QStringLiteral("mine.json"))).scenario->lanes[0].params.c[0], 3.25);
    }

    void builtInPresetsAreInTheMenu()
    {
        auto w = makeWindow();
        auto* menu = w->findChild<QMenu*>(QStringLiteral("builtInPresetsMenu"));
        QVERIFY(menu);
        QCOMPARE(menu->actions().size(), io::builtInPresets().size());
        QAction* cart = w->action(QStringLiteral("actionPreset_cart-double-pendulum-paper-k1-5"));
        QVERIFY(cart);
        QCOMPARE(cart->text(),
                 io::presetInfoFromFile(QStringLiteral(":/presets/cart-double-pendulum-paper-k1-5.json")).name);
        cart->trigger();
        QCOMPARE(w->bridge()->scenario().plant, std::string("cart-double-pendulum"));
        QCOMPARE(w->bridge()->scenario().lanes[1].params.fuzzy.k1, 5.0);
        QVERIFY(w->windowTitle().startsWith(cart->text()));
        QVERIFY(!w->isWindowModified());
    }

    void anInvalidPresetIsRefusedAndNothingChanges()
    {
        auto w = makeWindow();
        editC1(*w, QStringLiteral("4.5"));
        const QByteArray before = json(*w);
        const QString title = w->windowTitle();
        QByteArray bad = io::presetToJson(core::Scenario::paper("pendubot"));
        bad.replace("\"duration\": 5", "\"duration\": -3");
        QVERIFY(bad.contains("-3"));
        nextFile_ = dir_.filePath(QStringLiteral("bad.json"));
        writeAll(nextFile_, bad);
        answer_ = QMessageBox::Discard;  // "unsaved changes?" before opening
        w->action(QStringLiteral("actionOpen"))->trigger();
        QCOMPARE(warnings_.size(), 1);
        QVERIFY2(warnings_[0].contains(QStringLiteral("duration")), qPrintable(warnings_[0]));
        QCOMPARE(json(*w), before);
        QCOMPARE(w->windowTitle(), title);
        QVERIFY(w->isWindowModified());
    }

    void closingWithUnsavedEditsAsks()
    {
        auto w = makeWindow();
        editC1(*w, QStringLiteral("4.5"));
        answer_ = QMessageBox::Cancel;
        QVERIFY(!w->close());
        QCOMPARE(questions_.size(), 1);
        QVERIFY(w->isVisible());
        answer_ = QMessageBox::Discard;
        QVERIFY(w->close());
        // Not modified: no question.
        auto w2 = makeWindow();
        questions_.clear();
        QVERIFY(w2->close());
        QVERIFY(questions_.isEmpty());
    }

    void theSessionIsRestored()
    {
        QByteArray scenario;
        QSize size;
        {
            auto w = makeWindow();
            w->startSession(true);
            editC1(*w, QStringLiteral("4.5"));
            w->action(QStringLiteral("actionOverlay"))->setChecked(true);
            auto* win = w->findChild<QComboBox*>(QStringLiteral("windowBox"));
            win->setCurrentIndex(win->findData(20.0));
            w->resize(1100, 760);
            QTRY_COMPARE(w->size(), QSize(1100, 760));
            scenario = json(*w);
            size = w->size();
            nextFile_ = dir_.filePath(QStringLiteral("session.json"));
            answer_ = QMessageBox::Save;  // closing asks; save
            QVERIFY(w->close());
            QCOMPARE(questions_.size(), 1);
        }
        QVERIFY(QSettings().value(QStringLiteral("session/cleanExit")).toBool());
        auto w2 = makeWindow();
        questions_.clear();
        w2->startSession(true);
        QVERIFY(questions_.isEmpty());  // a clean exit: no recovery question
        QCOMPARE(json(*w2), scenario);
        QVERIFY(!w2->isWindowModified());
        QCOMPARE(w2->currentFile(), dir_.filePath(QStringLiteral("session.json")));
        QVERIFY(w2->action(QStringLiteral("actionOverlay"))->isChecked());
        QVERIFY(w2->plots()->overlay());
        QCOMPARE(w2->plots()->window(), 20.0);
        QTRY_COMPARE(w2->size(), size);
        // --preset wins: the session's options, not its scenario.
        w2->close();
        auto w3 = makeWindow();
        w3->startSession(false);
        QCOMPARE(json(*w3), io::presetToJson(core::Scenario::paper("pendubot")));
        QVERIFY(w3->plots()->overlay());
    }

    void anAutosaveIsOfferedAfterACrash()
    {
        QByteArray edited;
        {
            auto w = makeWindow();
            w->startSession(true);
            w->setAutosaveInterval(20);
            QVERIFY(!QFile::exists(LabWindow::autosavePath()));
            editC1(*w, QStringLiteral("4.75"));
            QTRY_VERIFY(QFile::exists(LabWindow::autosavePath()));
            QTRY_COMPARE(readAll(LabWindow::autosavePath()), json(*w));
            edited = json(*w);
            // A crash: the window goes away without closeEvent; the flag stays unclean.
        }
        QVERIFY(!QSettings().value(QStringLiteral("session/cleanExit")).toBool());
        auto w2 = makeWindow();
        answer_ = QMessageBox::Yes;
        w2->startSession(true);
        QCOMPARE(questions_.size(), 1);
        QVERIFY(questions_[0].contains(QStringLiteral("did not exit cleanly")));
        QCOMPARE(json(*w2), edited);
        QVERIFY(w2->isWindowModified());  // restored edits are unsaved
        // A clean exit (discarding) removes the autosave and says so for the next start.
        answer_ = QMessageBox::Discard;
        QVERIFY(w2->close());
        QVERIFY(!QFile::exists(LabWindow::autosavePath()));
        QVERIFY(QSettings().value(QStringLiteral("session/cleanExit")).toBool());
    }

    void undoingAnOpenReturnsToTheFileBefore()
    {
        auto w = makeWindow();
        QVERIFY(w);
        const QString a = dir_.filePath(QStringLiteral("lecture-a.json"));
        const QString b = dir_.filePath(QStringLiteral("lecture-b.json"));
        editC1(*w, QStringLiteral("4.5"));
        QVERIFY(w->savePresetAs(a));
        editC1(*w, QStringLiteral("5.0"));
        QVERIFY(w->savePresetAs(b));
        QVERIFY(w->openPresetFile(a));
        QVERIFY(w->openPresetFile(b));
        QCOMPARE(w->currentFile(), b);
        QUndoStack* stack = w->tuning()->history()->stack();
        stack->undo();  // the open of b
        QCOMPARE(w->bridge()->scenario().lanes[0].params.c[0], 4.5);
        QCOMPARE(w->currentFile(), a);  // Save writes to a again
        QVERIFY(w->windowTitle().startsWith(QStringLiteral("lecture-a")));
        QVERIFY(!w->isWindowModified());
        stack->redo();
        QCOMPARE(w->currentFile(), b);
        QCOMPARE(w->bridge()->scenario().lanes[0].params.c[0], 5.0);
        QVERIFY(!w->isWindowModified());
    }

    void aRunFromTheCommandLineIsNotHeldUpByTheOffer()
    {
        // hsmc-lab --run after a crash: the offer is a bar, the run goes on, Restore answers later.
        QByteArray edited;
        {
            auto w = makeWindow();
            w->startSession(true);
            w->setAutosaveInterval(20);
            editC1(*w, QStringLiteral("4.75"));
            QTRY_VERIFY(QFile::exists(LabWindow::autosavePath()));
            edited = json(*w);
        }
        auto w = makeWindow();
        w->startSession(false, true);
        w->run();
        QVERIFY(questions_.isEmpty());
        ui::RestoreOfferBar* bar = w->restoreOfferBar();
        QVERIFY(bar->isVisible());
        QVERIFY(bar->text().contains(QStringLiteral("did not exit cleanly")));
        // Inside the plots, across their bottom, not covering the window's other parts.
        QVERIFY(w->plots()->rect().contains(bar->geometry()));
        const std::size_t before = w->recorder().count();
        QTRY_VERIFY_WITH_TIMEOUT(w->recorder().count() > before + 50, 20000);
        QCOMPARE(json(*w), io::presetToJson(core::Scenario::paper("pendubot")));
        QTest::mouseClick(bar->restoreButton(), Qt::LeftButton);
        QVERIFY(!bar->isVisible());
        QCOMPARE(json(*w), edited);
        QVERIFY(w->isWindowModified());
        answer_ = QMessageBox::Discard;
        QVERIFY(w->close());
    }

    void exportImages_data()
    {
        QTest::addColumn<QString>("suffix");
        QTest::addColumn<bool>("dashboard");
        for (const char* s : {"png", "svg", "pdf"}) {
            QTest::addRow("plot %s", s) << QString::fromLatin1(s) << false;
            QTest::addRow("dashboard %s", s) << QString::fromLatin1(s) << true;
        }
    }
    void exportImages()
    {
        QFETCH(QString, suffix);
        QFETCH(bool, dashboard);
        auto w = makeWindow();
        runBriefly(*w, 200);
        const QString path = dir_.filePath(QStringLiteral("%1.%2").arg(dashboard ? "dash" : "plot", suffix));
        QFile::remove(path);
        nextFile_ = path;
        // 100 × 60 mm at 254 dpi = 1000 × 600 px; the dashboard in pixels.
        image_.unit = dashboard ? ImageExportOptions::Unit::Pixels : ImageExportOptions::Unit::Millimetres;
        image_.size = dashboard ? QSizeF(1400, 900) : QSizeF(100, 60);
        image_.dpi = dashboard ? 120 : 254;
        const QSize px = dashboard ? QSize(1400, 900) : QSize(1000, 600);
        if (dashboard) {
            w->action(QStringLiteral("actionExportDashboard"))->trigger();
        } else {
            // Ctrl+right-click on a plot's canvas opens its menu (plain right click is the zoomer's).
            QwtPlot* plot = w->plots()->plot(1, 0);
            QTest::mouseClick(plot->canvas(), Qt::RightButton, Qt::ControlModifier, plot->canvas()->rect().center());
            QMenu* menu = nullptr;
            QTRY_VERIFY((menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())));
            auto* a = menu->findChild<QAction*>(QStringLiteral("actionExportThisPlot"));
            QVERIFY(a);
            menu->close();
            a->trigger();
        }
        QVERIFY2(warnings_.isEmpty(), qPrintable(warnings_.join('\n')));
        // HSMC_KEEP_EXPORTS=DIR keeps the files, to look at them.
        if (const QString keep = qEnvironmentVariable("HSMC_KEEP_EXPORTS"); !keep.isEmpty())
            QFile::copy(path, QDir(keep).filePath(QFileInfo(path).fileName()));
        const QByteArray bytes = readAll(path);
        if (suffix == QLatin1String("png")) {
            QImage img;
            QVERIFY(img.loadFromData(bytes, "PNG"));
            HSMC_COMPARE_NEAR(img.width(), px.width(), 1);
            HSMC_COMPARE_NEAR(img.height(), px.height(), 1);
            // Something was drawn: not a blank page.
            std::set<QRgb> colours;
            for (int y = 0; y < img.height(); y += 7)
                for (int x = 0; x < img.width(); x += 7) colours.insert(img.pixel(x, y));
            QVERIFY(colours.size() > 3);
        } else if (suffix == QLatin1String("svg")) {
            QVERIFY(bytes.startsWith("<?xml") || bytes.startsWith("<svg"));
            QVERIFY(bytes.contains("<svg"));
            QVERIFY(bytes.contains(QByteArray::number(px.width())));
        } else {
            QVERIFY(bytes.startsWith("%PDF-"));
            QVERIFY(bytes.size() > 1024);
        }
    }

    void theRunExportsToCsv()
    {
        auto w = makeWindow();
        runBriefly(*w, 300);
        const std::size_t n = w->recorder().count();
        nextFile_ = dir_.filePath(QStringLiteral("run.csv"));
        w->action(QStringLiteral("actionExportCsv"))->trigger();
        QVERIFY2(warnings_.isEmpty(), qPrintable(warnings_.join('\n')));

        std::ifstream in(nextFile_.toStdString());
        std::string error;
        const auto table = core::readCsv(in, error, {"controller"});
        QVERIFY2(table, error.c_str());
        const std::vector<std::string>& h = table->header;
        for (const char* col : {"controller", "t", "x1", "x4", "u", "s1", "s2", "Sn", "S1", "eta", "u_eq", "u_reach",
                                "u_switch", "u_mismatch", "d1", "d2"})
            QVERIFY2(std::find(h.begin(), h.end(), col) != h.end(), col);
        QCOMPARE(table->rows.size(), 2 * n);
        std::size_t hrsmc = 0, hrfsmc = 0;
        for (const auto& t : table->text) {
            hrsmc += t.at(0) == "HRSMC";
            hrfsmc += t.at(0) == "HRFSMC";
        }
        QCOMPARE(hrsmc, n);
        QCOMPARE(hrfsmc, n);
        // Rows alternate HRSMC, HRFSMC at the same t, starting at t = 0.
        QCOMPARE(table->rows[0][0], 0.0);
        QCOMPARE(table->rows[1][0], 0.0);
        const io::PresetResult back = io::presetFromCsvComments(nextFile_);
        QVERIFY2(back.ok(), qPrintable(back.error));
        QCOMPARE(io::presetToJson(*back.scenario), json(*w));

        // And File ▸ Open preset from CSV reads it back into a fresh window.
        auto w2 = makeWindow();
        editC1(*w2, QStringLiteral("2"));
        answer_ = QMessageBox::Discard;
        w2->action(QStringLiteral("actionOpenFromCsv"))->trigger();
        QCOMPARE(json(*w2), json(*w));
    }

    void editsDuringTheRunAreListedInTheCsv()
    {
        auto w = makeWindow();
        const QByteArray start = json(*w);
        w->run();
        QTRY_VERIFY_WITH_TIMEOUT(w->recorder().count() >= 100, 20000);
        editC1(*w, QStringLiteral("4.5"));
        QTRY_VERIFY_WITH_TIMEOUT(!w->recorder().edits().empty() && w->recorder().count() >= 400, 20000);
        w->pause();
        nextFile_ = dir_.filePath(QStringLiteral("edited.csv"));
        QVERIFY(w->exportRunCsv(nextFile_));
        const QByteArray text = readAll(nextFile_);
        QVERIFY(text.contains("# The preset below is the run's starting point"));
        QVERIFY(text.contains("c1"));
        // The preset is where the run started, not where it ended.
        QCOMPARE(io::presetToJson(*io::presetFromCsvComments(nextFile_).scenario), start);
        // A reset starts a new recording.
        w->action(QStringLiteral("actionReset"))->trigger();
        QTRY_COMPARE(w->recorder().count(), std::size_t{0});
        QVERIFY(w->recorder().edits().empty());
    }

    void aFailedExportSaysWhyAndKeepsTheOldFile()
    {
        auto w = makeWindow();
        runBriefly(*w, 50);
        const QString old = dir_.filePath(QStringLiteral("old.png"));
        writeAll(old, "old content");
        // Too small to draw: refused, old file intact.
        ImageExportOptions tiny;
        tiny.unit = ImageExportOptions::Unit::Pixels;
        tiny.size = {4, 4};
        QVERIFY(!w->exportDashboardImage(old, tiny));
        QCOMPARE(warnings_.size(), 1);
        QCOMPARE(readAll(old), QByteArray("old content"));
        // A folder as the path; a path under a file.
        QDir(dir_.path()).mkdir(QStringLiteral("folder.csv"));
        warnings_.clear();
        QVERIFY(!w->exportRunCsv(dir_.filePath(QStringLiteral("folder.csv"))));
        QCOMPARE(warnings_.size(), 1);
        QVERIFY(warnings_[0].contains(QStringLiteral("folder.csv")));
        warnings_.clear();
        QVERIFY(!w->exportRunCsv(old + QStringLiteral("/under-a-file.csv")));
        QCOMPARE(warnings_.size(), 1);
        QCOMPARE(readAll(old), QByteArray("old content"));
        warnings_.clear();
        QVERIFY(!w->exportPlotImage(w->plots()->plot(0, 0), old + QStringLiteral("/x.svg"), image_));
        QCOMPARE(warnings_.size(), 1);
        // A save to a bad path: refused, still modified.
        editC1(*w, QStringLiteral("4.5"));
        warnings_.clear();
        QVERIFY(!w->savePresetAs(old + QStringLiteral("/p.json")));
        QCOMPARE(warnings_.size(), 1);
        QVERIFY(w->isWindowModified());
    }

    void aTypedValueOutsideTheRangeIsClampedVisibly()
    {
        auto w = makeWindow();
        ui::ParameterSlider* c1 = w->parameters()->control(QStringLiteral("c1"));
        const double max = c1->spinBox()->maximum();
        QVERIFY(max < 999.0);
        typeInto(c1->spinBox(), QStringLiteral("999"));
        QCOMPARE(c1->value(), max);
        QCOMPARE(w->bridge()->scenario().lanes[0].params.c[0], max);
        QVERIFY2(w->parameters()->notice().contains(QStringLiteral("clamped")), qPrintable(w->parameters()->notice()));
        QVERIFY(w->parameters()->notice().contains(QStringLiteral("999")));
        // Below the minimum too.
        typeInto(c1->spinBox(), QStringLiteral("0.001"));
        QCOMPARE(c1->value(), c1->spinBox()->minimum());
        QVERIFY(w->parameters()->notice().contains(QStringLiteral("0.001")));
    }
};

QTEST_MAIN(TestLabFiles)
#include "tst_labfiles.moc"
