// SPDX-License-Identifier: MIT
#include "LabDocument.h"

#include "io/SessionSettings.h"
#include "io/TraceExport.h"
#include "plants/Plant.h"
#include "sim/TruePlant.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>

#include <exception>
#include <stdexcept>
#include <string>

namespace hsmc::ui {

namespace {
constexpr int kAutosaveMs = 5000;

QString withSuffix(QString path, const QString& suffix)
{
    if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + suffix;
    return path;
}

QString plantDisplayName(const std::string& id)
{
    try {
        const auto plant = core::makePlant(id);
        const std::string_view n = plant->displayName();
        return QString::fromUtf8(n.data(), static_cast<qsizetype>(n.size()));
    } catch (const std::exception&) {
        return QString::fromStdString(id);
    }
}
}  // namespace

LabDocument::LabDocument(QObject* parent) : QObject(parent)
{
    autosaveTimer_ = new QTimer(this);
    autosaveTimer_->setInterval(kAutosaveMs);
    connect(autosaveTimer_, &QTimer::timeout, this, [this] { autosave(); });
}

void LabDocument::setScenario(const core::Scenario& s)
{
    if (s.plant != scenario_.plant || plantName_.isEmpty()) plantName_ = plantDisplayName(s.plant);
    scenario_ = s;
    json_ = toJson(s);
    update();
}

QByteArray LabDocument::toJson(const core::Scenario& s) const
{
    return io::presetToJson(io::PresetDocument{s, {}, events_, plots_});
}

void LabDocument::setPlots(std::vector<std::vector<std::string>> rows)
{
    plots_ = std::move(rows);
    json_ = toJson(scenario_);
    update();
}

void LabDocument::takePlots(const std::vector<std::vector<std::string>>& rows)
{
    plots_ = rows;
    json_ = toJson(scenario_);
    if (!rows.empty()) emit plotsLoaded(plots_);
}

void LabDocument::loaded(const core::Scenario& s)
{
    plots_.clear();   // a new scenario starts on its plant's default rows
    events_.clear();  // and without the events of another preset
    savedJson_ = toJson(s);
    setScenario(s);
}

void LabDocument::setSource(const QString& path, const QString& name, const QString& description)
{
    file_ = path;
    name_ = name;
    description_ = description;
    savedJson_ = json_;
    update();
}

std::function<void()> LabDocument::sourceSnapshot()
{
    return [this, file = file_, name = name_, description = description_, saved = savedJson_] {
        file_ = file;
        name_ = name;
        description_ = description;
        savedJson_ = saved;
        update();
    };
}

void LabDocument::markUnsaved()
{
    savedJson_.clear();
    update();
}

QString LabDocument::title() const
{
    return tr("%1[*] — HSMC Lab").arg(displayName());
}

void LabDocument::update()
{
    const bool modified = json_ != savedJson_;
    const QString title = this->title();
    if (modified != modified_) {
        modified_ = modified;
        emit modifiedChanged(modified_);
    }
    if (title != title_) {
        title_ = title;
        emit titleChanged(title_);
    }
}

// ---- opening ------------------------------------------------------------------------------

bool LabDocument::load(const core::Scenario& s, QString* error)
{
    if (!loader_) {
        if (error) *error = tr("nothing can load a scenario here");
        return false;
    }
    return loader_(s, error);
}

bool LabDocument::openFile(const QString& path, const LabPrompts& prompts)
{
    const io::PresetResult r = io::loadPreset(path);
    QString error = r.error;
    if (!r.ok() || !load(*r.scenario, &error)) {
        prompts.warn(tr("Open preset"),
                     tr("%1 was not loaded; nothing changed.\n\n%2").arg(QDir::toNativeSeparators(path), error));
        return false;
    }
    events_ = r.events;  // kept, and saved again with the preset
    takePlots(r.plots);
    const io::PresetInfo info = io::presetInfoFromFile(path);
    setSource(path.startsWith(QLatin1Char(':')) ? QString() : path, info.name, info.description);
    emit message(r.events.empty()
                     ? tr("Opened %1").arg(QDir::toNativeSeparators(path))
                     : tr("Opened %1: its %n event(s) (edits, kicks) are kept with it and replayed by hsmc-cli run "
                          "--preset; the lab runs from its starting values",
                          nullptr, static_cast<int>(r.events.size()))
                           .arg(QDir::toNativeSeparators(path)),
                 r.events.empty() ? 5000 : 12000);
    return true;
}

void LabDocument::openDialog(const LabPrompts& prompts)
{
    if (!maybeSave(prompts)) return;
    const QString path = prompts.file(tr("Open preset"), presetFilter(), false, QFileInfo(file_).absolutePath());
    if (!path.isEmpty()) openFile(path, prompts);
}

void LabDocument::openFromCsvDialog(const LabPrompts& prompts)
{
    if (!maybeSave(prompts)) return;
    const QString path = prompts.file(tr("Open preset from CSV"), tr("Trace CSV (*.csv);;All files (*)"), false, {});
    if (path.isEmpty()) return;
    const io::PresetResult r = io::presetFromCsvComments(path);
    QString error = r.error;
    if (!r.ok() || !load(*r.scenario, &error)) {
        prompts.warn(
            tr("Open preset from CSV"),
            tr("No preset was loaded from %1; nothing changed.\n\n%2").arg(QDir::toNativeSeparators(path), error));
        return;
    }
    events_ = r.events;  // the run's edits and kicks: kept, and saved with the preset
    takePlots(r.plots);
    // Not the CSV as the file Save writes to: a preset is JSON.
    setSource({}, tr("%1 (from CSV)").arg(QFileInfo(path).completeBaseName()), {});
}

core::Scenario LabDocument::defaultScenario(const QString& plantId)
{
    core::Scenario s = core::Scenario::paper(plantId.toStdString());
    // Found by the plant id each preset declares, not by its file name.
    for (const QString& path : io::builtInPresets()) {
        const io::PresetResult r = io::loadPreset(path);
        if (r.ok() && r.scenario->plant == s.plant) return *r.scenario;
    }
    return s;
}

// ---- saving -------------------------------------------------------------------------------

QString LabDocument::presetFilter()
{
    return tr("HSMC Lab presets (*.json);;All files (*)");
}

bool LabDocument::writeTo(const QString& path, QString* error)
{
    io::PresetInfo info{name_, description_};
    if (QFileInfo(path) != QFileInfo(file_)) {
        // A new file is a new preset: its name is the file's, and it says where it came from.
        const QString from = displayName();
        info.name = QFileInfo(path).completeBaseName();
        info.description = tr("Saved from HSMC Lab, starting from: %1").arg(from);
    }
    if (!io::savePreset(path, io::PresetDocument{scenario_, info, events_, plots_}, error)) return false;
    file_ = path;
    name_ = info.name;
    description_ = info.description;
    savedJson_ = json_;
    removeAutosave(autosavePath());  // saved: nothing to recover any more
    autosavedJson_.clear();
    autosavedFile_.clear();
    update();
    emit message(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

bool LabDocument::saveAs(const QString& path, const LabPrompts& prompts)
{
    QString error;
    if (!writeTo(path, &error)) {
        prompts.warn(tr("Save preset"), tr("The preset was not saved.\n\n%1").arg(error));
        return false;
    }
    return true;
}

bool LabDocument::save(const LabPrompts& prompts)
{
    if (!file_.isEmpty()) return saveAs(file_, prompts);
    const QString path = withSuffix(
        prompts.file(tr("Save preset"), presetFilter(), true, QStringLiteral("preset.json")), QStringLiteral("json"));
    return !path.isEmpty() && saveAs(path, prompts);
}

bool LabDocument::saveAsDialog(const LabPrompts& prompts)
{
    const QString path = withSuffix(prompts.file(tr("Save preset as"), presetFilter(), true,
                                                 file_.isEmpty() ? QStringLiteral("preset.json") : file_),
                                    QStringLiteral("json"));
    return !path.isEmpty() && saveAs(path, prompts);
}

bool LabDocument::maybeSave(const LabPrompts& prompts)
{
    if (!modified_) return true;
    const auto b =
        prompts.ask(tr("Unsaved changes"), tr("The scenario has edits that are not saved in a preset. Save them?"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (b == QMessageBox::Save) return save(prompts);
    return b == QMessageBox::Discard;
}

// ---- session and autosave -----------------------------------------------------------------

QStringList LabDocument::startSession(QSettings& s, bool restoreScenario, const LabPrompts& prompts, RestoreOffer offer)
{
    QStringList problems;
    QString problem;
    if (restoreScenario && s.contains(QStringLiteral("session/scenario"))) {
        const io::PresetResult r = io::presetFromJson(s.value(QStringLiteral("session/scenario")).toByteArray());
        QString error = r.error;
        if (r.ok() && load(*r.scenario, &error)) {
            takePlots(r.plots);
            file_ = s.value(QStringLiteral("session/file")).toString();
            name_ = s.value(QStringLiteral("session/name")).toString();
            description_ = s.value(QStringLiteral("session/description")).toString();
            savedJson_ = s.value(QStringLiteral("session/saved"), json_).toByteArray();
            update();
        } else {
            emit message(tr("The last session's scenario could not be restored: %1").arg(error), 10000);
        }
    }

    // An autosave left by a session that did not end cleanly is moved aside before this session
    // writes its own; one offered before and never answered is offered again.
    const QString autosaved = autosavePath();
    const bool clean = io::SessionSettings::boolValue(s, QStringLiteral("session/cleanExit"), true, &problem);
    if (!problem.isEmpty()) problems << problem;
    if (!clean && QFile::exists(autosaved)) {
        removeAutosave(offeredAutosavePath());
        const bool moved = QFile::rename(autosaved, offeredAutosavePath());
        offeredPath_ = moved ? offeredAutosavePath() : autosaved;
        if (moved) QFile::rename(sourcePath(autosaved), sourcePath(offeredPath_));
    } else if (QFile::exists(offeredAutosavePath())) {
        offeredPath_ = offeredAutosavePath();
    }
    if (!offeredPath_.isEmpty()) {
        offeredFile_ = readSource(offeredPath_);
        const QString when = QFileInfo(offeredPath_).lastModified().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
        QString what = io::presetInfoFromFile(offeredPath_).name;
        if (what.isEmpty()) what = offeredFile_.isEmpty() ? tr("a scenario") : QFileInfo(offeredFile_).fileName();
        if (offer == RestoreOffer::Offer) {
            emit autosaveOffered(when, what);
        } else {
            const auto b = prompts.ask(tr("Restore unsaved work?"),
                                       tr("HSMC Lab did not exit cleanly last time. An autosave of the scenario you "
                                          "were editing is there (%1, written %2).\n\nRestore it?")
                                           .arg(what, when),
                                       QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
            if (b == QMessageBox::Yes)
                restoreAutosave(prompts);
            else
                discardAutosave();
        }
    }
    s.setValue(QStringLiteral("session/cleanExit"), false);
    if (const QString why = io::SessionSettings::sync(s); !why.isEmpty()) problems << why;
    sessionStarted_ = true;
    autosaveTimer_->start();
    return problems;
}

bool LabDocument::restoreAutosave(const LabPrompts& prompts)
{
    if (offeredPath_.isEmpty() || !maybeSave(prompts)) return false;
    const io::PresetResult r = io::loadPreset(offeredPath_);
    QString error = r.error;
    if (!r.ok() || !load(*r.scenario, &error)) {
        // Kept: the next start offers it again, and nothing is lost.
        prompts.warn(tr("Restore unsaved work"), tr("The autosave could not be restored; it is kept (%1).\n\n%2")
                                                     .arg(QDir::toNativeSeparators(offeredPath_), error));
        offeredPath_.clear();
        return false;
    }
    takePlots(r.plots);
    const io::PresetInfo info = io::presetInfoFromFile(offeredPath_);
    // The edits' own preset: its name in the title, and Save writes back to its file.
    file_ = QFileInfo::exists(offeredFile_) ? offeredFile_ : QString();
    name_ = info.name;
    description_ = info.description;
    markUnsaved();  // restored edits are unsaved edits
    const QString offered = std::exchange(offeredPath_, {});
    autosavedJson_.clear();
    autosave();  // this session's autosave holds them from now on
    if (offered != autosavePath()) removeAutosave(offered);
    emit message(tr("Restored the autosaved scenario."), 8000);
    return true;
}

void LabDocument::discardAutosave()
{
    if (offeredPath_.isEmpty()) return;
    removeAutosave(offeredPath_);
    offeredPath_.clear();
}

QString LabDocument::sourcePath(const QString& autosave)
{
    return autosave + QStringLiteral(".source");
}

QString LabDocument::readSource(const QString& autosave)
{
    // A path, one line: anything longer than a path can be is not one.
    QFile f(sourcePath(autosave));
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QString::fromUtf8(f.read(8192)).trimmed();
}

void LabDocument::removeAutosave(const QString& autosave)
{
    QFile::remove(autosave);
    QFile::remove(sourcePath(autosave));
}

QString LabDocument::endSession(QSettings& s)
{
    if (!sessionStarted_) return {};
    // Closing after "Discard": the next start opens what was saved, not the discarded edits.
    const bool discard = modified_ && !savedJson_.isEmpty();
    s.setValue(QStringLiteral("session/scenario"), discard ? savedJson_ : json_);
    s.setValue(QStringLiteral("session/saved"), savedJson_);
    s.setValue(QStringLiteral("session/file"), file_);
    s.setValue(QStringLiteral("session/name"), name_);
    s.setValue(QStringLiteral("session/description"), description_);
    s.setValue(QStringLiteral("session/cleanExit"), true);
    const QString why = io::SessionSettings::sync(s);
    autosaveTimer_->stop();
    if (!why.isEmpty()) return why;  // the autosave stays for the next start
    removeAutosave(autosavePath());
    autosavedJson_.clear();
    autosavedFile_.clear();
    return {};
}

QString LabDocument::autosavePath()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("autosave.json"));
}

QString LabDocument::offeredAutosavePath()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("autosave-offered.json"));
}

void LabDocument::setAutosaveInterval(int ms)
{
    autosaveTimer_->setInterval(ms);
}

bool LabDocument::autosave()
{
    if (!modified_ || json_ == autosavedJson_) return true;
    // An offer that could not be moved aside is never overwritten before it is answered.
    if (offeredPath_ == autosavePath()) return true;
    QDir().mkpath(QFileInfo(autosavePath()).absolutePath());
    QString error;
    // With the preset's name and, in the session, its file: a restore puts both back.
    if (!io::writeFileAtomically(autosavePath(),
                                 io::presetToJson(io::PresetDocument{scenario_, info(), events_, plots_}), &error)) {
        emit autosaveFailed(error);
        return false;
    }
    // Beside it, the preset file the edits started from (a restore makes Save write there again).
    if (file_ != autosavedFile_) {
        if (!io::writeFileAtomically(sourcePath(autosavePath()), file_.toUtf8(), &error)) {
            emit autosaveFailed(error);
            return false;
        }
        autosavedFile_ = file_;
    }
    autosavedJson_ = json_;
    return true;
}

}  // namespace hsmc::ui
