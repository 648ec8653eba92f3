// SPDX-License-Identifier: MIT
// LabDocument without a window: the unsaved state, the title, saving (a new file is a new preset),
// opening through a loader, the session kept in QSettings, the autosave and its offer after a run
// that did not end cleanly, and a plant's default scenario. A private QSettings path and
// QStandardPaths' test mode keep the user's own settings and autosave untouched; every question
// is answered through LabPrompts.
#include "LabDocument.h"

#include "io/Preset.h"
#include "sim/PaperCases.h"
#include "sim/Scenario.h"

#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <stdexcept>

using namespace hsmc;
using hsmc::ui::LabDocument;
using hsmc::ui::LabPrompts;

namespace {
core::Scenario edited(double c1)
{
    core::Scenario s = core::Scenario::paper("pendubot");
    s.lanes[0].params.c[0] = c1;
    s.lanes[1].params.c[0] = c1;
    return s;
}
QByteArray json(const core::Scenario& s)
{
    return io::presetToJson(s);
}
}  // namespace

class TestLabDocument : public QObject {
    Q_OBJECT

    QTemporaryDir settingsDir_;
    QTemporaryDir dir_;
    LabPrompts prompts_;
    QString nextFile_;
    QStringList questions_, warnings_;
    QMessageBox::StandardButton answer_ = QMessageBox::Cancel;
    std::vector<core::Scenario> loads_;  // what the loader was given

    /// A document whose loader accepts every scenario (as the window's would) and records it.
    std::unique_ptr<LabDocument> makeDocument()
    {
        auto d = std::make_unique<LabDocument>();
        d->setLoader([this, doc = d.get()](const core::Scenario& s, QString*) {
            loads_.push_back(s);
            doc->loaded(s);
            return true;
        });
        d->loaded(core::Scenario::paper("pendubot"));
        return d;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("hsmc-lab-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_labdocument"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir_.path());
        QVERIFY(settingsDir_.isValid() && dir_.isValid());
        QVERIFY(QSettings().fileName().startsWith(settingsDir_.path()));
        prompts_.file = [this](const QString&, const QString&, bool, const QString&) { return nextFile_; };
        prompts_.ask = [this](const QString&, const QString& text, QMessageBox::StandardButtons,
                              QMessageBox::StandardButton) {
            questions_ << text;
            return answer_;
        };
        prompts_.warn = [this](const QString&, const QString& text) { warnings_ << text; };
    }
    void init()
    {
        QSettings().clear();
        QFile::remove(LabDocument::autosavePath());
        QFile::remove(LabDocument::autosavePath() + QStringLiteral(".source"));
        QFile::remove(LabDocument::offeredAutosavePath());
        questions_.clear();
        warnings_.clear();
        loads_.clear();
        answer_ = QMessageBox::Cancel;
        nextFile_.clear();
    }

    void anEditIsUnsavedUntilItIsUndone()
    {
        auto d = makeDocument();
        QVERIFY(!d->isModified());
        QCOMPARE(d->title(), QStringLiteral("Pendubot, paper case[*] — HSMC Lab"));
        QSignalSpy modified(d.get(), &LabDocument::modifiedChanged);
        d->setScenario(edited(4.5));
        QVERIFY(d->isModified());
        QCOMPARE(modified.count(), 1);
        QCOMPARE(modified.last().first().toBool(), true);
        d->setScenario(edited(4.5));  // the same again: no new signal
        QCOMPARE(modified.count(), 1);
        // Back to the loaded numbers: nothing to save.
        d->setScenario(core::Scenario::paper("pendubot"));
        QVERIFY(!d->isModified());
        QCOMPARE(modified.count(), 2);
    }

    void aNewFileIsANewPreset()
    {
        auto d = makeDocument();
        d->setScenario(edited(4.5));
        const QString path = dir_.filePath(QStringLiteral("mine.json"));
        QString error;
        QVERIFY2(d->writeTo(path, &error), qPrintable(error));
        QVERIFY(!d->isModified());
        QCOMPARE(d->file(), path);
        QCOMPARE(d->name(), QStringLiteral("mine"));
        QCOMPARE(d->description(), QStringLiteral("Saved from HSMC Lab, starting from: Pendubot, paper case"));
        QCOMPARE(d->title(), QStringLiteral("mine[*] — HSMC Lab"));
        const io::PresetResult back = io::loadPreset(path);
        QVERIFY2(back.ok(), qPrintable(back.error));
        QCOMPARE(back.scenario->lanes[0].params.c[0], 4.5);
        QCOMPARE(io::presetInfoFromFile(path).name, QStringLiteral("mine"));
        // Saving to the same file again keeps its words.
        d->setScenario(edited(3.25));
        QVERIFY(d->writeTo(path, &error));
        QCOMPARE(d->name(), QStringLiteral("mine"));
        QCOMPARE(io::loadPreset(path).scenario->lanes[0].params.c[0], 3.25);
    }

    void aFailedSaveChangesNothing()
    {
        auto d = makeDocument();
        d->setScenario(edited(4.5));
        const QString blocker = dir_.filePath(QStringLiteral("a-file"));
        QFile f(blocker);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        QString error;
        QVERIFY(!d->writeTo(blocker + QStringLiteral("/p.json"), &error));
        QVERIFY2(error.contains(QStringLiteral("a-file")), qPrintable(error));
        QVERIFY(d->isModified());
        QVERIFY(d->file().isEmpty());
        // Through save(): asks for a file, shows the failure.
        nextFile_ = blocker + QStringLiteral("/p");
        QVERIFY(!d->save(prompts_));
        QCOMPARE(warnings_.size(), 1);
        QVERIFY(d->isModified());
    }

    void maybeSaveAsksOnlyWhenThereIsSomethingToLose()
    {
        auto d = makeDocument();
        QVERIFY(d->maybeSave(prompts_));
        QVERIFY(questions_.isEmpty());
        d->setScenario(edited(4.5));
        answer_ = QMessageBox::Cancel;
        QVERIFY(!d->maybeSave(prompts_));
        answer_ = QMessageBox::Discard;
        QVERIFY(d->maybeSave(prompts_));
        QVERIFY(d->isModified());  // discarding is the caller's business
        answer_ = QMessageBox::Save;
        nextFile_ = dir_.filePath(QStringLiteral("asked"));  // ".json" is added
        QVERIFY(d->maybeSave(prompts_));
        QCOMPARE(d->file(), dir_.filePath(QStringLiteral("asked.json")));
        QVERIFY(!d->isModified());
        QCOMPARE(questions_.size(), 3);
    }

    void openingGoesThroughTheLoader()
    {
        auto d = makeDocument();
        const QString path = dir_.filePath(QStringLiteral("cart.json"));
        QVERIFY(io::savePreset(path, core::Scenario::paper("cart-double-pendulum"), {QStringLiteral("Cart"), {}}));
        QVERIFY(d->openFile(path, prompts_));
        QCOMPARE(loads_.size(), std::size_t{1});
        QCOMPARE(loads_[0].plant, std::string("cart-double-pendulum"));
        QCOMPARE(d->file(), path);
        QCOMPARE(d->name(), QStringLiteral("Cart"));
        QVERIFY(!d->isModified());
        // A refused file: a warning naming the field, no load, nothing changes.
        QByteArray bad = io::presetToJson(core::Scenario::paper("pendubot"));
        bad.replace("\"duration\": 5", "\"duration\": -3");
        QFile f(dir_.filePath(QStringLiteral("bad.json")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(bad);
        f.close();
        QVERIFY(!d->openFile(f.fileName(), prompts_));
        QCOMPARE(warnings_.size(), 1);
        QVERIFY(warnings_[0].contains(QStringLiteral("duration")));
        QCOMPARE(loads_.size(), std::size_t{1});
        QCOMPARE(d->file(), path);
        // A built-in resource is opened but is not a file Save writes to.
        QVERIFY(d->openFile(io::builtInPresets().front(), prompts_));
        QVERIFY(d->file().isEmpty());
        QVERIFY(!d->name().isEmpty());
    }

    void theSessionComesBack()
    {
        const QString path = dir_.filePath(QStringLiteral("session.json"));
        {
            auto d = makeDocument();
            QSettings s;
            QVERIFY(d->startSession(s, true, prompts_).isEmpty());
            QVERIFY(!LabDocument::autosavePath().isEmpty());
            d->setScenario(edited(4.5));
            QVERIFY(d->writeTo(path));
            QVERIFY(d->endSession(s).isEmpty());
        }
        QSettings s;
        QVERIFY(s.value(QStringLiteral("session/cleanExit")).toBool());
        auto d = makeDocument();
        loads_.clear();
        QVERIFY(d->startSession(s, true, prompts_).isEmpty());
        QVERIFY(questions_.isEmpty());  // a clean exit: nothing to offer
        QCOMPARE(loads_.size(), std::size_t{1});
        QCOMPARE(loads_[0].lanes[0].params.c[0], 4.5);
        QCOMPARE(d->file(), path);
        QCOMPARE(d->name(), QStringLiteral("session"));
        QVERIFY(!d->isModified());
        // Without restoring the scenario (a preset on the command line wins).
        auto d2 = makeDocument();
        loads_.clear();
        QVERIFY(d2->startSession(s, false, prompts_).isEmpty());
        QVERIFY(loads_.empty());
    }

    void discardedEditsDoNotComeBack()
    {
        {
            auto d = makeDocument();
            QSettings s;
            QVERIFY(d->startSession(s, true, prompts_).isEmpty());
            d->setScenario(edited(4.5));  // never saved; the user chose Discard on closing
            QVERIFY(d->endSession(s).isEmpty());
        }
        QSettings s;
        auto d = makeDocument();
        loads_.clear();
        QVERIFY(d->startSession(s, true, prompts_).isEmpty());
        QCOMPARE(loads_.size(), std::size_t{1});
        QCOMPARE(json(loads_[0]), json(core::Scenario::paper("pendubot")));
        QVERIFY(!d->isModified());
    }

    void anAutosaveIsWrittenAndOfferedAfterACrash()
    {
        const core::Scenario unsaved = edited(4.75);
        {
            auto d = makeDocument();
            QSettings s;
            QVERIFY(d->startSession(s, true, prompts_).isEmpty());
            QVERIFY(d->autosave());
            QVERIFY(!QFile::exists(LabDocument::autosavePath()));  // nothing unsaved: nothing written
            d->setScenario(unsaved);
            QVERIFY(d->autosave());
            QFile f(LabDocument::autosavePath());
            QVERIFY(f.open(QIODevice::ReadOnly));
            QCOMPARE(f.readAll(), json(unsaved));
            // A crash: no endSession, the session stays unclean.
        }
        QSettings s;
        QVERIFY(!s.value(QStringLiteral("session/cleanExit")).toBool());
        auto d = makeDocument();
        loads_.clear();
        answer_ = QMessageBox::Yes;
        QVERIFY(d->startSession(s, false, prompts_).isEmpty());
        QCOMPARE(questions_.size(), 1);
        QVERIFY(questions_[0].contains(QStringLiteral("did not exit cleanly")));
        QCOMPARE(loads_.size(), std::size_t{1});
        QCOMPARE(json(loads_[0]), json(unsaved));
        QVERIFY(d->isModified());  // restored edits are unsaved edits
        // Saving them removes the autosave.
        QVERIFY(d->writeTo(dir_.filePath(QStringLiteral("rescued.json"))));
        QVERIFY(!QFile::exists(LabDocument::autosavePath()));
    }

    void aDeclinedAutosaveIsRemoved()
    {
        {
            auto d = makeDocument();
            QSettings s;
            QVERIFY(d->startSession(s, true, prompts_).isEmpty());
            d->setScenario(edited(4.75));
            QVERIFY(d->autosave());
        }
        QSettings s;
        auto d = makeDocument();
        loads_.clear();
        answer_ = QMessageBox::No;
        QVERIFY(d->startSession(s, false, prompts_).isEmpty());
        QCOMPARE(questions_.size(), 1);
        QVERIFY(loads_.empty());
        QVERIFY(!QFile::exists(LabDocument::autosavePath()));
        QVERIFY(!d->isModified());
    }

    void anOfferDoesNotAskAndKeepsThePresetsNameAndFile()
    {
        // Edits of a preset saved in a file, left by a session that crashed.
        const QString presetFile = dir_.filePath(QStringLiteral("lecture.json"));
        const core::Scenario unsaved = edited(4.25);
        {
            auto d = makeDocument();
            QSettings s;
            QVERIFY(d->startSession(s, true, prompts_).isEmpty());
            QVERIFY(d->writeTo(presetFile));
            QCOMPARE(d->name(), QStringLiteral("lecture"));
            d->setScenario(unsaved);
            QVERIFY(d->autosave());
        }
        // The next start offers it without a question...
        QSettings s;
        auto d = makeDocument();
        loads_.clear();
        QSignalSpy offered(d.get(), &LabDocument::autosaveOffered);
        QVERIFY(d->startSession(s, false, prompts_, LabDocument::RestoreOffer::Offer).isEmpty());
        QVERIFY(questions_.isEmpty());
        QCOMPARE(offered.size(), 1);
        QCOMPARE(offered[0][1].toString(), QStringLiteral("lecture"));
        QVERIFY(d->hasAutosaveOffer());
        QVERIFY(loads_.empty());  // nothing replaced the scenario yet
        // ... and this session's own autosave does not overwrite the offer meanwhile.
        d->setScenario(edited(6.0));
        QVERIFY(d->autosave());
        QVERIFY(QFile::exists(LabDocument::offeredAutosavePath()));
        // Restored: the edits, unsaved, under the preset's name, and Save writes to its file.
        answer_ = QMessageBox::Discard;
        QVERIFY(d->restoreAutosave(prompts_));  // asked first: the 6.0 edit is unsaved
        QCOMPARE(questions_.size(), 1);
        QCOMPARE(json(loads_.back()), json(unsaved));
        QVERIFY(d->isModified());
        QCOMPARE(d->name(), QStringLiteral("lecture"));
        QCOMPARE(d->file(), presetFile);
        QVERIFY(d->title().startsWith(QStringLiteral("lecture[*]")));
        QVERIFY(!d->hasAutosaveOffer());
        QVERIFY(!QFile::exists(LabDocument::offeredAutosavePath()));
        QVERIFY(d->save(prompts_));
        QCOMPARE(io::loadPreset(presetFile).scenario->lanes[0].params.c[0], 4.25);
    }

    void anUnansweredOfferComesBack()
    {
        {
            auto d = makeDocument();
            QSettings s;
            QVERIFY(d->startSession(s, true, prompts_).isEmpty());
            d->setScenario(edited(4.5));
            QVERIFY(d->autosave());
        }
        {
            // Offered, not answered, then a clean exit.
            QSettings s;
            auto d = makeDocument();
            QVERIFY(d->startSession(s, false, prompts_, LabDocument::RestoreOffer::Offer).isEmpty());
            QVERIFY(d->hasAutosaveOffer());
            QVERIFY(d->endSession(s).isEmpty());
        }
        QSettings s;
        QVERIFY(s.value(QStringLiteral("session/cleanExit")).toBool());
        auto d = makeDocument();
        loads_.clear();
        answer_ = QMessageBox::Yes;
        QVERIFY(d->startSession(s, false, prompts_).isEmpty());
        QCOMPARE(questions_.size(), 1);
        QCOMPARE(loads_.size(), std::size_t{1});
        QCOMPARE(loads_[0].lanes[0].params.c[0], 4.5);
    }

    void theExportNamesTheGainsThatDifferFromThePaper()
    {
        auto d = makeDocument();
        QCOMPARE(d->changesFromPaper(), QStringLiteral("The paper's gains."));
        core::Scenario s = core::Scenario::paper("pendubot");
        // The paper's Pendubot gains: c1 = 5.807, k = 3.687, eta = 1.427, k1 = 0.01.
        s.lanes[0].params.k = 3.88;
        s.lanes[0].params.c[0] = 4.5;
        s.lanes[1].params.c[0] = 4.5;
        s.lanes[1].params.fuzzy.k1 = 5.0;
        s.lanes[1].params.eta = 2.0;  // HRFSMC does not read eta: not a difference that shows
        d->setScenario(s);
        const QString text = d->changesFromPaper();
        QVERIFY2(text.contains(QStringLiteral("both c1 = 4.5 (paper 5.807)")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("HRSMC k = 3.88 (paper 3.687)")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("HRFSMC k1 = 5 (paper 0.01)")), qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("eta")), qPrintable(text));
    }

    void aPlantThePaperDoesNotTreatSaysDefaultCase()
    {
        // The cart triple pendulum's built-in case is the lab's, not the paper's: no word may
        // credit the paper with its gains.
        auto d = makeDocument();
        core::Scenario s = core::Scenario::paper("cart-triple-pendulum");
        d->loaded(s);
        QCOMPARE(d->displayName(), QStringLiteral("Cart triple inverted pendulum, default case"));
        QCOMPARE(d->changesFromPaper(), QStringLiteral("The lab's default gains."));
        s.lanes[0].params.k = 9.5;  // the default is k = 9.2
        d->setScenario(s);
        const QString text = d->changesFromPaper();
        QVERIFY2(text.contains(QStringLiteral("HRSMC k = 9.5 (default 9.2)")), qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("paper")), qPrintable(text));
    }

    void aPlantsDefaultIsFoundByTheIdItsPresetDeclares_data()
    {
        QTest::addColumn<QString>("plant");
        QTest::newRow("pendubot") << "pendubot";
        QTest::newRow("cart") << "cart-double-pendulum";
    }
    void aPlantsDefaultIsFoundByTheIdItsPresetDeclares()
    {
        QFETCH(QString, plant);
        const core::Scenario s = LabDocument::defaultScenario(plant);
        QCOMPARE(QString::fromStdString(s.plant), plant);
        // The paper's case with k1 = 0.01 (the default of the paper's comparisons).
        const core::PaperCase& paper = core::paperCase(plant.toStdString());
        for (int i = 0; i < s.lanes[0].params.n; ++i) QCOMPARE(s.lanes[0].params.c[i], paper.c[i]);
        QCOMPARE(s.lanes[1].params.fuzzy.k1, 0.01);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (void)LabDocument::defaultScenario(QStringLiteral("crane")));
    }
};

QTEST_GUILESS_MAIN(TestLabDocument)
#include "tst_labdocument.moc"
