// SPDX-License-Identifier: MIT
// LabWindow's files: presets, the session, the autosave, CSV and image export, the paper
// reproduction. Every dialog goes through prompts_ (see LabPrompts in LabWindow.h).
#include "LabWindow.h"

#include "ParameterPanel.h"
#include "PlotPanel.h"

#include "io/SessionSettings.h"
#include "io/TraceExport.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QContextMenuEvent>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMouseEvent>
#include <QProcess>
#include <QProgressDialog>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QUrl>

#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_text.h>

#include <utility>

namespace hsmc::ui {

namespace {
constexpr int kAutosaveMs = 5000;
const QString kPresetFilter = QObject::tr("HSMC Lab presets (*.json);;All files (*)");
const QString kImageFilter = QObject::tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)");

QString withSuffix(QString path, const QString& suffix)
{
    if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + suffix;
    return path;
}
QString native(const QString& path)
{
    return QDir::toNativeSeparators(path);
}
}  // namespace

// ---- menus -------------------------------------------------------------------------------

void LabWindow::buildFileMenu(QMenu* file)
{
    auto add = [this, file](const QString& name, const QString& text, const QKeySequence& key, auto slot) {
        QAction* a = file->addAction(text, this, slot);
        a->setObjectName(name);
        a->setShortcut(key);
        addAction(a);
        return a;
    };
    add(QStringLiteral("actionOpen"), tr("&Open preset…"), QKeySequence::Open, &LabWindow::openPreset);
    QMenu* builtIn = file->addMenu(tr("&Built-in presets"));
    builtIn->setObjectName(QStringLiteral("builtInPresetsMenu"));
    for (const QString& path : io::builtInPresets()) {
        const io::PresetInfo info = io::presetInfoFromFile(path);
        const QString base = QFileInfo(path).completeBaseName();
        QAction* a = builtIn->addAction(info.name.isEmpty() ? base : info.name, this, [this, path] {
            if (maybeSave()) openPresetFile(path);
        });
        a->setObjectName(QStringLiteral("actionPreset_") + base);
        a->setStatusTip(info.description);
        a->setToolTip(info.description);
    }
    builtIn->setToolTipsVisible(true);
    add(QStringLiteral("actionOpenFromCsv"), tr("Open preset from &CSV…"), QKeySequence(),
        &LabWindow::openPresetFromCsv)
        ->setStatusTip(tr("Load the preset stored in the comments of a trace CSV exported by HSMC Lab"));
    file->addSeparator();
    add(QStringLiteral("actionSave"), tr("&Save preset"), QKeySequence::Save, [this] { save(); });
    add(QStringLiteral("actionSaveAs"), tr("Save preset &as…"), QKeySequence(tr("Ctrl+Shift+S")), [this] {
        const QString path =
            withSuffix(prompts_.file(tr("Save preset as"), kPresetFilter, true,
                                     currentFile_.isEmpty() ? QStringLiteral("preset.json") : currentFile_),
                       QStringLiteral("json"));
        if (!path.isEmpty()) savePresetAs(path);
    });
    file->addSeparator();
    add(QStringLiteral("actionExportCsv"), tr("Export run to &CSV…"), QKeySequence(tr("Ctrl+E")),
        &LabWindow::exportRunCsvDialog)
        ->setStatusTip(tr("Both controllers' samples since the last load or reset, with the preset in the comments"));
    QMenu* exp = file->addMenu(tr("E&xport image"));
    exp->setObjectName(QStringLiteral("exportImageMenu"));
    QAction* dash = exp->addAction(tr("The whole &dashboard…"), this, &LabWindow::exportDashboardDialog);
    dash->setObjectName(QStringLiteral("actionExportDashboard"));
    dash->setShortcut(QKeySequence(tr("Ctrl+Shift+E")));
    addAction(dash);
    exp->addSeparator();
    // One entry per visible plot, rebuilt on opening (the rows depend on the plant and the overlay).
    connect(exp, &QMenu::aboutToShow, this, [this, exp, dash] {
        for (QAction* a : exp->actions())
            if (a != dash && !a->isSeparator()) {
                exp->removeAction(a);
                a->deleteLater();
            }
        for (const DashboardCell& c : dashboardCells()) {
            QwtPlot* p = c.plot;
            exp->addAction(tr("Plot: %1…").arg(plotName(p)), this, [this, p] { exportPlotDialog(p); });
        }
    });
}

void LabWindow::buildReproduceAction(QMenu* sim)
{
    QAction* a = sim->addAction(tr("Reproduce the paper's &figures…"), this, &LabWindow::reproduceDialog);
    a->setObjectName(QStringLiteral("actionReproduce"));
    a->setStatusTip(tr("Run the paper's eight cases in the background and write figures, traces and a report"));
}

// ---- presets -----------------------------------------------------------------------------

bool LabWindow::openPresetFile(const QString& path)
{
    const io::PresetResult r = io::loadPreset(path);
    QString error = r.error;
    if (!r.ok() || !loadScenario(*r.scenario, &error)) {
        prompts_.warn(tr("Open preset"), tr("%1 was not loaded; nothing changed.\n\n%2").arg(native(path), error));
        return false;
    }
    const io::PresetInfo info = io::presetInfoFromFile(path);
    setDocument(path.startsWith(QLatin1Char(':')) ? QString() : path, info.name, info.description);
    statusBar()->showMessage(tr("Opened %1").arg(native(path)), 5000);
    return true;
}

bool LabWindow::savePresetAs(const QString& path)
{
    io::PresetInfo info{documentName_, documentDescription_};
    if (QFileInfo(path) != QFileInfo(currentFile_)) {
        // A new file is a new preset: its name is the file's, and it says where it came from.
        const QString from = documentName_.isEmpty() ? windowTitle().remove(QStringLiteral("[*]")) : documentName_;
        info.name = QFileInfo(path).completeBaseName();
        info.description = tr("Saved from HSMC Lab, starting from: %1").arg(from);
    }
    QString error;
    if (!io::savePreset(path, bridge_->scenario(), info, &error)) {
        prompts_.warn(tr("Save preset"), tr("The preset was not saved.\n\n%1").arg(error));
        return false;
    }
    currentFile_ = path;
    documentName_ = info.name;
    documentDescription_ = info.description;
    savedJson_ = io::presetToJson(bridge_->scenario());
    QFile::remove(autosavePath());  // saved: nothing to recover any more
    autosavedJson_.clear();
    updateModified();
    statusBar()->showMessage(tr("Saved %1").arg(native(path)), 5000);
    return true;
}

bool LabWindow::save()
{
    if (currentFile_.isEmpty()) {
        const QString path =
            withSuffix(prompts_.file(tr("Save preset"), kPresetFilter, true, QStringLiteral("preset.json")),
                       QStringLiteral("json"));
        return !path.isEmpty() && savePresetAs(path);
    }
    return savePresetAs(currentFile_);
}

void LabWindow::openPresetFromCsv()
{
    if (!maybeSave()) return;
    const QString path = prompts_.file(tr("Open preset from CSV"), tr("Trace CSV (*.csv);;All files (*)"), false, {});
    if (path.isEmpty()) return;
    const io::PresetResult r = io::presetFromCsvComments(path);
    QString error = r.error;
    if (!r.ok() || !loadScenario(*r.scenario, &error)) {
        prompts_.warn(tr("Open preset from CSV"),
                      tr("No preset was loaded from %1; nothing changed.\n\n%2").arg(native(path), error));
        return;
    }
    // Not the CSV as the file Save writes to: a preset is JSON.
    setDocument({}, tr("%1 (from CSV)").arg(QFileInfo(path).completeBaseName()), {});
}

void LabWindow::setDocument(const QString& path, const QString& name, const QString& description)
{
    currentFile_ = path;
    documentName_ = name;
    documentDescription_ = description;
    savedJson_ = io::presetToJson(bridge_->scenario());
    updateModified();
}

void LabWindow::updateModified()
{
    setWindowModified(io::presetToJson(bridge_->scenario()) != savedJson_);
    updateTitle();
}

void LabWindow::updateTitle()
{
    QString name = documentName_;
    if (name.isEmpty() && !currentFile_.isEmpty()) name = QFileInfo(currentFile_).completeBaseName();
    if (name.isEmpty() && plant_)
        name = tr("%1, paper case")
                   .arg(QString::fromUtf8(plant_->displayName().data(),
                                          static_cast<qsizetype>(plant_->displayName().size())));
    setWindowTitle(tr("%1[*] — HSMC Lab").arg(name));
}

bool LabWindow::maybeSave()
{
    if (!isWindowModified()) return true;
    const auto b =
        prompts_.ask(tr("Unsaved changes"), tr("The scenario has edits that are not saved in a preset. Save them?"),
                     QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (b == QMessageBox::Save) return save();
    return b == QMessageBox::Discard;
}

// ---- session and autosave ----------------------------------------------------------------

QString LabWindow::autosavePath()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("autosave.json"));
}

void LabWindow::setAutosaveInterval(int ms)
{
    if (autosaveTimer_) autosaveTimer_->setInterval(ms);
}

void LabWindow::startSession(bool restoreScenario)
{
    // The session file goes through io::SessionSettings: a failed write keeps the old file and
    // says so; a hand-edited value that is not what it should be is reported, not guessed.
    const auto settings = io::SessionSettings::open();
    QSettings& s = *settings;
    QStringList problems;
    auto note = [&problems](const QString& p) {
        if (!p.isEmpty()) problems << p;
    };
    QString problem;
    if (s.contains(QStringLiteral("window/geometry")))
        restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    if (s.contains(QStringLiteral("window/state"))) restoreState(s.value(QStringLiteral("window/state")).toByteArray());
    if (s.contains(QStringLiteral("plots/window"))) {
        const int i = windowBox_->findData(
            io::SessionSettings::numberValue(s, QStringLiteral("plots/window"), plots_->window(), &problem));
        note(std::exchange(problem, {}));
        if (i >= 0) windowBox_->setCurrentIndex(i);
    }
    overlayAct_->setChecked(io::SessionSettings::boolValue(s, QStringLiteral("plots/overlay"), false, &problem));
    note(std::exchange(problem, {}));
    presentationAct_->setChecked(
        io::SessionSettings::boolValue(s, QStringLiteral("plots/presentation"), false, &problem));
    note(std::exchange(problem, {}));
    if (s.contains(QStringLiteral("plots/rate"))) {
        const double rate = io::SessionSettings::numberValue(s, QStringLiteral("plots/rate"), 1.0, &problem);
        note(std::exchange(problem, {}));
        setRate(rate);
    }

    if (restoreScenario && s.contains(QStringLiteral("session/scenario"))) {
        const io::PresetResult r = io::presetFromJson(s.value(QStringLiteral("session/scenario")).toByteArray());
        if (r.ok() && loadScenario(*r.scenario)) {
            currentFile_ = s.value(QStringLiteral("session/file")).toString();
            documentName_ = s.value(QStringLiteral("session/name")).toString();
            documentDescription_ = s.value(QStringLiteral("session/description")).toString();
            savedJson_ = s.value(QStringLiteral("session/saved"), io::presetToJson(*r.scenario)).toByteArray();
            updateModified();
        } else {
            statusBar()->showMessage(tr("The last session's scenario could not be restored: %1").arg(r.error), 10000);
        }
    }

    const bool clean = io::SessionSettings::boolValue(s, QStringLiteral("session/cleanExit"), true, &problem);
    note(std::exchange(problem, {}));
    const QString autosaved = autosavePath();
    if (!clean && QFile::exists(autosaved)) {
        const QString when = QFileInfo(autosaved).lastModified().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
        const auto b = prompts_.ask(tr("Restore unsaved work?"),
                                    tr("HSMC Lab did not exit cleanly last time. An autosave of the scenario you "
                                       "were editing is there (%1).\n\nRestore it?")
                                        .arg(when),
                                    QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
        if (b == QMessageBox::Yes) {
            const io::PresetResult r = io::loadPreset(autosaved);
            QString error = r.error;
            if (r.ok() && loadScenario(*r.scenario, &error)) {
                savedJson_.clear();  // restored edits are unsaved edits
                updateModified();
                statusBar()->showMessage(tr("Restored the autosaved scenario."), 8000);
            } else {
                prompts_.warn(tr("Restore unsaved work"), tr("The autosave could not be restored.\n\n%1").arg(error));
            }
        } else {
            QFile::remove(autosaved);
        }
    }
    s.setValue(QStringLiteral("session/cleanExit"), false);
    note(io::SessionSettings::sync(s));
    if (!problems.isEmpty()) statusBar()->showMessage(problems.join(QStringLiteral("; ")), 15000);
    sessionStarted_ = true;
    if (!autosaveTimer_) {
        autosaveTimer_ = new QTimer(this);
        autosaveTimer_->setInterval(kAutosaveMs);
        connect(autosaveTimer_, &QTimer::timeout, this, &LabWindow::autosave);
    }
    autosaveTimer_->start();
}

void LabWindow::autosave()
{
    if (!isWindowModified()) return;
    const QByteArray json = io::presetToJson(bridge_->scenario());
    if (json == autosavedJson_) return;
    QDir().mkpath(QFileInfo(autosavePath()).absolutePath());
    QString error;
    if (!io::writeFileAtomically(autosavePath(), json, &error)) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 10000);
        return;
    }
    autosavedJson_ = json;
}

void LabWindow::saveSession()
{
    if (!sessionStarted_) return;
    const auto settings = io::SessionSettings::open();
    QSettings& s = *settings;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    s.setValue(QStringLiteral("plots/window"), plots_->window());
    s.setValue(QStringLiteral("plots/overlay"), overlayAct_->isChecked());
    s.setValue(QStringLiteral("plots/presentation"), presentationAct_->isChecked());
    s.setValue(QStringLiteral("plots/rate"), rateBox_->currentData().toDouble());
    // Closing after "Discard": the next start opens what was saved, not the discarded edits.
    const bool discard = isWindowModified() && !savedJson_.isEmpty();
    s.setValue(QStringLiteral("session/scenario"), discard ? savedJson_ : io::presetToJson(bridge_->scenario()));
    s.setValue(QStringLiteral("session/saved"), savedJson_);
    s.setValue(QStringLiteral("session/file"), currentFile_);
    s.setValue(QStringLiteral("session/name"), documentName_);
    s.setValue(QStringLiteral("session/description"), documentDescription_);
    s.setValue(QStringLiteral("session/cleanExit"), true);
    if (const QString why = io::SessionSettings::sync(s); !why.isEmpty()) {
        // The autosave stays: the next start still offers the edits back.
        prompts_.warn(tr("Save the session"),
                      tr("The session (window layout, plot options, the scenario) was NOT saved.\n\n%1").arg(why));
        if (autosaveTimer_) autosaveTimer_->stop();
        return;
    }
    QFile::remove(autosavePath());
    if (autosaveTimer_) autosaveTimer_->stop();
}

// ---- CSV ---------------------------------------------------------------------------------

void LabWindow::exportRunCsvDialog()
{
    const QString base = currentFile_.isEmpty() ? QStringLiteral("run") : QFileInfo(currentFile_).completeBaseName();
    const QString path =
        withSuffix(prompts_.file(tr("Export run to CSV"), tr("CSV (*.csv)"), true, base + QStringLiteral("-trace.csv")),
                   QStringLiteral("csv"));
    if (!path.isEmpty()) exportRunCsv(path);
}

bool LabWindow::exportRunCsv(const QString& path)
{
    QString error;
    if (recorder_.count() == 0 && recorder_.error().isEmpty()) {
        prompts_.warn(tr("Export run to CSV"), tr("Nothing to export yet: run or step the simulation first."));
        return false;
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const bool ok = recorder_.exportCsv(path, {documentName_, documentDescription_}, &error);
    QApplication::restoreOverrideCursor();
    if (!ok) {
        prompts_.warn(tr("Export run to CSV"), tr("The run was not exported.\n\n%1").arg(error));
        return false;
    }
    statusBar()->showMessage(
        recorder_.rolled() ? tr("Exported %1 — the recording rolled: the last %2 samples per controller, t = %3 … "
                                "%4 s")
                                 .arg(native(path))
                                 .arg(recorder_.count())
                                 .arg(recorder_.firstTime(), 0, 'f', 1)
                                 .arg(recorder_.lastTime(), 0, 'f', 1)
                           : tr("Exported %1 (%2 samples per controller)").arg(native(path)).arg(recorder_.count()),
        8000);
    return true;
}

// ---- images ------------------------------------------------------------------------------

QList<DashboardCell> LabWindow::dashboardCells() const
{
    QList<DashboardCell> cells;
    for (int r = 0; r < plots_->rowCount(); ++r)
        for (int c = 0; c < 2; ++c)
            if (QwtPlot* p = plots_->plot(r, c); p && !p->isHidden())
                cells.push_back({p, r, plots_->overlay() ? 0 : c});
    return cells;
}

QString LabWindow::plotName(QwtPlot* plot) const
{
    for (int r = 0; r < plots_->rowCount(); ++r)
        for (int c = 0; c < 2; ++c)
            if (plots_->plot(r, c) == plot) {
                const QString y = plot->axisTitle(QwtAxis::YLeft).text();
                const QString who = plots_->overlay() ? tr("both") : (c == 0 ? tr("HRSMC") : tr("HRFSMC"));
                return QStringLiteral("%1 (%2)").arg(y.isEmpty() ? tr("row %1").arg(r + 1) : y, who);
            }
    return tr("plot");
}

void LabWindow::exportPlotDialog(QwtPlot* plot)
{
    const QString path = withSuffix(prompts_.file(tr("Export plot"), kImageFilter, true, QStringLiteral("plot.png")),
                                    QStringLiteral("png"));
    if (path.isEmpty()) return;
    ImageExportOptions o = imageOptions_;
    if (!prompts_.imageOptions(o, plotName(plot))) return;
    imageOptions_ = o;
    exportPlotImage(plot, path, o);
}

void LabWindow::exportDashboardDialog()
{
    const QString path =
        withSuffix(prompts_.file(tr("Export the dashboard"), kImageFilter, true, QStringLiteral("dashboard.png")),
                   QStringLiteral("png"));
    if (path.isEmpty()) return;
    ImageExportOptions o = imageOptions_;
    if (o.size.width() < 250 && o.unit == ImageExportOptions::Unit::Millimetres) o.size = {297.0, 210.0};  // A4
    if (!prompts_.imageOptions(o, tr("the dashboard"))) return;
    exportDashboardImage(path, o);
}

bool LabWindow::exportPlotImage(QwtPlot* plot, const QString& path, const ImageExportOptions& options)
{
    QString error;
    if (!exportPlot(plot, path, options, &error)) {
        prompts_.warn(tr("Export plot"), tr("The plot was not exported.\n\n%1").arg(error));
        return false;
    }
    statusBar()->showMessage(tr("Exported %1").arg(native(path)), 6000);
    return true;
}

bool LabWindow::exportDashboardImage(const QString& path, const ImageExportOptions& options)
{
    const QString title = tr("%1 — t = %2 s")
                              .arg(windowTitle().remove(QStringLiteral("[*]")).remove(tr(" — HSMC Lab")))
                              .arg(recorder_.lastTime(), 0, 'f', 2);
    const QStringList columns = plots_->overlay() ? QStringList{tr("HRSMC (blue) and HRFSMC (orange)")}
                                                  : QStringList{tr("HRSMC"), tr("HRFSMC")};
    QString error;
    if (!exportDashboard(dashboardCells(), title, columns, path, options, &error)) {
        prompts_.warn(tr("Export the dashboard"), tr("The dashboard was not exported.\n\n%1").arg(error));
        return false;
    }
    statusBar()->showMessage(tr("Exported %1").arg(native(path)), 6000);
    return true;
}

QMenu* LabWindow::plotMenu(QwtPlot* plot)
{
    auto* menu = new QMenu(this);
    menu->setObjectName(QStringLiteral("plotMenu"));
    menu->setAttribute(Qt::WA_DeleteOnClose);
    QPointer<QwtPlot> p(plot);
    menu->addAction(tr("Export this plot…"), this,
                    [this, p] {
                        if (p) exportPlotDialog(p);
                    })
        ->setObjectName(QStringLiteral("actionExportThisPlot"));
    menu->addAction(tr("Export the dashboard…"), this, &LabWindow::exportDashboardDialog);
    menu->addSeparator();
    menu->addAction(resetZoomAct_);
    return menu;
}

void LabWindow::installPlotMenus()
{
    for (int r = 0; r < plots_->rowCount(); ++r)
        for (int c = 0; c < 2; ++c)
            if (QwtPlot* p = plots_->plot(r, c)) {
                p->installEventFilter(this);  // after the zoomer's: ours sees the events first
                p->canvas()->installEventFilter(this);
            }
}

bool LabWindow::eventFilter(QObject* watched, QEvent* event)
{
    // Plain right click belongs to the zoomer (zoom out); Ctrl+right click, or a right click on
    // the axes or the title, opens the plot's menu.
    if (event->type() == QEvent::MouseButtonPress) {
        auto* me = static_cast<QMouseEvent*>(event);
        if (me->button() == Qt::RightButton && (me->modifiers() & Qt::ControlModifier)) {
            QwtPlot* plot = qobject_cast<QwtPlot*>(watched);
            if (!plot && watched->parent()) plot = qobject_cast<QwtPlot*>(watched->parent());
            if (plot) {
                plotMenu(plot)->popup(me->globalPosition().toPoint());
                return true;
            }
        }
    } else if (event->type() == QEvent::ContextMenu) {
        auto* ce = static_cast<QContextMenuEvent*>(event);
        QwtPlot* plot = qobject_cast<QwtPlot*>(watched);
        const bool onCanvas = !plot;
        if (!plot && watched->parent()) plot = qobject_cast<QwtPlot*>(watched->parent());
        if (plot) {
            const bool mouseOnCanvas = ce->reason() == QContextMenuEvent::Mouse &&
                                       (onCanvas || plot->canvas()->geometry().contains(ce->pos()));
            if (!mouseOnCanvas) plotMenu(plot)->popup(ce->globalPos());
            return true;  // on the canvas the press already did it (or the zoomer has it)
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

// ---- reproduce the paper -----------------------------------------------------------------

void LabWindow::reproduceDialog()
{
    if (reproduce_) {
        if (reproduceProgress_) reproduceProgress_->raise();
        return;
    }
    QString cli = QStandardPaths::findExecutable(QStringLiteral("hsmc-cli"), {QCoreApplication::applicationDirPath()});
    if (cli.isEmpty()) cli = QStandardPaths::findExecutable(QStringLiteral("hsmc-cli"));
    if (cli.isEmpty()) {
        prompts_.warn(tr("Reproduce the paper"),
                      tr("hsmc-cli was not found next to hsmc-lab (%1) nor on the PATH: it runs the reproduction.")
                          .arg(native(QCoreApplication::applicationDirPath())));
        return;
    }
    const QString dir = prompts_.directory(tr("Reproduce the paper's figures — choose an output folder"));
    if (dir.isEmpty()) return;
    const auto full =
        prompts_.ask(tr("Reproduce the paper"),
                     tr("Run the paper's cases for their full durations?\n\nYes: as in the paper (a minute or more).\n"
                        "No: a quick look at 0.2 × the durations (its verdicts do not judge the paper)."),
                     QMessageBox::Yes | QMessageBox::No | QMessageBox::Cancel, QMessageBox::Yes);
    if (full == QMessageBox::Cancel) return;

    auto* proc = new QProcess(this);
    reproduce_ = proc;
    auto* dlg = new QProgressDialog(tr("Starting…"), tr("Cancel"), 0, 0, this);
    dlg->setObjectName(QStringLiteral("reproduceProgress"));
    dlg->setWindowTitle(tr("Reproducing the paper"));
    dlg->setWindowModality(Qt::NonModal);  // the lab keeps working meanwhile
    dlg->setAutoClose(false);
    dlg->setAutoReset(false);
    dlg->setMinimumDuration(0);
    dlg->setAttribute(Qt::WA_DeleteOnClose);
    dlg->setMinimumWidth(460);
    reproduceProgress_ = dlg;
    auto log = std::make_shared<QString>();
    auto cancelled = std::make_shared<bool>(false);
    connect(proc, &QProcess::readyReadStandardError, this, [proc, dlg, log] {
        static const QRegularExpression line(QStringLiteral(R"(^\[\s*(\d+)/\s*(\d+)\]\s*(.*)$)"));
        const QString text = QString::fromUtf8(proc->readAllStandardError());
        *log += text;
        for (const QString& l : text.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
            const auto m = line.match(l.trimmed());
            if (!m.hasMatch()) continue;
            dlg->setMaximum(m.captured(2).toInt());
            dlg->setValue(m.captured(1).toInt());
            dlg->setLabelText(m.captured(3));
        }
    });
    connect(dlg, &QProgressDialog::canceled, this, [proc, cancelled] {
        *cancelled = true;
        proc->kill();
    });
    connect(proc, &QProcess::finished, this, [this, proc, dlg, dir, log, cancelled](int code, QProcess::ExitStatus st) {
        *log += QString::fromUtf8(proc->readAllStandardError());
        dlg->close();
        proc->deleteLater();
        if (*cancelled) {
            statusBar()->showMessage(tr("The reproduction was cancelled; %1 holds what was written.").arg(native(dir)),
                                     8000);
            return;
        }
        reproduceFinished(dir, code, st == QProcess::CrashExit, *log);
    });
    connect(proc, &QProcess::errorOccurred, this, [this, proc, dlg, cli](QProcess::ProcessError e) {
        if (e != QProcess::FailedToStart) return;
        dlg->close();
        proc->deleteLater();
        prompts_.warn(tr("Reproduce the paper"), tr("%1 did not start: %2").arg(native(cli), proc->errorString()));
    });
    QStringList args{QStringLiteral("reproduce"), QStringLiteral("--out"), dir};
    if (full == QMessageBox::No) args << QStringLiteral("--short");
    proc->start(cli, args);
    dlg->show();
}

void LabWindow::reproduceFinished(const QString& outDir, int exitCode, bool crashed, const QString& log)
{
    if (crashed || exitCode != 0) {
        const QStringList lines = log.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        prompts_.warn(tr("Reproduce the paper"),
                      tr("The reproduction failed (%1).\n\n%2")
                          .arg(crashed ? tr("it crashed") : tr("exit code %1").arg(exitCode))
                          .arg(lines.mid(std::max<qsizetype>(0, lines.size() - 6)).join('\n')));
        return;
    }
    const QString report = QDir(outDir).filePath(QStringLiteral("report.html"));
    const auto b =
        prompts_.ask(tr("Reproduce the paper"),
                     tr("Done: figures, traces and the report are in %1.\n\nOpen the report?").arg(native(outDir)),
                     QMessageBox::Open | QMessageBox::Close, QMessageBox::Open);
    if (b == QMessageBox::Open) prompts_.openUrl(QUrl::fromLocalFile(report));
}

}  // namespace hsmc::ui
