// SPDX-License-Identifier: MIT
#include "StudyFinalFiles.h"

#include "QtText.h"

#include "StudyRunsCsv.h"
#include "StudySummaryFiles.h"

#include "BoundedReader.h"
#include "Preset.h"
#include "SafeFile.h"

#include "control/ControllerKind.h"

#ifdef HSMC_CLI_HAVE_STUDYPLOT
#include "study/StudyFigures.h"
#endif

#include <QDir>
#include <QFileInfo>

namespace hsmc::app {

namespace {

using io::qs;

}  // namespace

std::vector<StudyFinalFiles::Output> StudyFinalFiles::make(const io::StudyDocument& doc, const QByteArray& canonical,
                                                           const std::vector<core::CellResult>& results,
                                                           core::StudyMetric metric)
{
    const core::StudySpec& s = doc.spec;
    std::vector<Output> files;
    QByteArray runs = io::StudyRunsCsv::header(s);
    for (const auto& c : results) runs += io::StudyRunsCsv::row(s, c);
    files.push_back({QStringLiteral("runs.csv"), runs});
    const core::StudySummary summary = core::summarise(results);
    files.push_back({QStringLiteral("summary.json"), StudySummaryFiles::json(s, summary)});
    files.push_back({QStringLiteral("summary.md"), StudySummaryFiles::markdown(s, summary)});
    files.push_back({QStringLiteral("summary.html"), StudySummaryFiles::html(s, summary)});
#ifdef HSMC_CLI_HAVE_STUDYPLOT
    if (s.form == core::StudyForm::Grid) {
        std::vector<core::StudyMetric> maps{core::StudyMetric::Success};
        if (metric != core::StudyMetric::Success) maps.push_back(metric);
        for (const auto m : maps) {
            const QString stem = QStringLiteral("map-") + qs(core::metricId(m));
            files.push_back({stem + ".png", ui::StudyFigures::mapPng(s, results, m)});
            files.push_back({stem + ".svg", ui::StudyFigures::mapSvg(s, results, m)});
        }
    } else {
        files.push_back({QStringLiteral("distributions.png"), ui::StudyFigures::distributionsPng(s, results)});
        files.push_back({QStringLiteral("distributions.svg"), ui::StudyFigures::distributionsSvg(s, results)});
    }
#else
    (void)metric;
#endif
    files.push_back({QStringLiteral("study.json"), canonical});
    return files;
}

bool StudyFinalFiles::write(const io::StudyDocument& doc, const QByteArray& canonical,
                            const std::vector<core::CellResult>& results, core::StudyMetric metric, const QString& dir,
                            QString* error)
{
    if (!QDir().mkpath(dir)) {
        *error = QStringLiteral("cannot create the folder %1").arg(dir);
        return false;
    }
    for (const Output& f : make(doc, canonical, results, metric))
        if (!io::writeFileAtomically(QDir(dir).filePath(f.name), f.bytes, error)) return false;
    return true;
}

QString StudyFinalFiles::report(const io::StudyDocument& doc, const std::vector<core::CellResult>& results,
                                const QString& dir)
{
    const core::StudySummary summary = core::summarise(results);
    QString text =
        QStringLiteral("%1 cells; wrote runs.csv, summary.md and the rest to %2\n").arg(results.size()).arg(dir);
    for (std::size_t l = 0; l < summary.success.size(); ++l) {
        const auto& r = summary.success[l];
        text += QStringLiteral("  %1: %2 of %3 succeeded (Wilson 95 %: %4–%5)\n")
                    .arg(qs(core::controllerKind(doc.spec.base.lanes[l].controller).displayName))
                    .arg(r.successes)
                    .arg(r.n)
                    .arg(r.wilson95.lo, 0, 'f', 3)
                    .arg(r.wilson95.hi, 0, 'f', 3);
    }
    return text;
}

bool StudyFinalFiles::folderIsFree(const QString& dir, const QByteArray& canonical, QString* error)
{
    const QString studyJson = QDir(dir).filePath(QStringLiteral("study.json"));
    if (!QFileInfo::exists(studyJson)) return true;
    io::BoundedReader::Limits limits;
    limits.maxBytes = io::kMaxStudyBytes + io::kMaxPresetBytes;
    limits.what = QStringLiteral("a study");
    QString ignored;
    const auto old = io::BoundedReader::read(studyJson, limits, &ignored);
    if (old && *old == canonical) return true;
    *error = QStringLiteral(
                 "%1 holds the results of a different study (its study.json is not this one); nothing was "
                 "changed — choose another --out folder")
                 .arg(dir);
    return false;
}

}  // namespace hsmc::app
