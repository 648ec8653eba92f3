// SPDX-License-Identifier: MIT
// LabDocument's words for people: the document's name when it has no file, and how the scenario
// differs from its plant's built-in case (the paper's, or the lab's own default for a plant the
// paper does not treat). Apart from LabDocument.cpp, which keeps the file and session handling.
#include "LabDocument.h"

#include "control/ControllerKind.h"
#include "plants/Plant.h"
#include "sim/PaperCases.h"
#include "sim/TruePlant.h"

#include <QFileInfo>

#include <exception>
#include <stdexcept>
#include <string>

namespace hsmc::ui {

namespace {
// Whether the plant's built-in case is the paper's (its gains) or the lab's own default.
bool caseFromPaper(const std::string& plant)
{
    try {
        return core::paperCase(plant).fromPaper;
    } catch (const std::invalid_argument&) {
        return true;
    }
}
}  // namespace

QString LabDocument::displayName() const
{
    if (!name_.isEmpty()) return name_;
    if (!file_.isEmpty()) return QFileInfo(file_).completeBaseName();
    return caseFromPaper(scenario_.plant) ? tr("%1, paper case").arg(plantName_)
                                          : tr("%1, default case").arg(plantName_);
}

QString LabDocument::changesFromPaper() const
{
    std::vector<core::ParameterChange> changes;
    try {
        changes = core::differencesFromPaper(scenario_);
    } catch (const std::exception&) {
        return {};
    }
    const bool paper = caseFromPaper(scenario_.plant);  // or the lab's default case of the plant
    // The plant the controllers met, when it is not their model.
    QString real;
    if (!scenario_.truePlant.ideal()) {
        try {
            real = tr(" True plant: %1.")
                       .arg(QString::fromStdString(
                           core::describe(scenario_.truePlant, *core::makePlant(scenario_.plant))));
        } catch (const std::exception&) {
        }
    }
    if (changes.empty()) return (paper ? tr("The paper's gains.") : tr("The lab's default gains.")) + real;
    auto number = [](double v) { return QString::number(v, 'g', 6); };
    QStringList parts;
    std::vector<bool> done(changes.size(), false);
    for (std::size_t i = 0; i < changes.size(); ++i) {
        if (done[i]) continue;
        const core::ParameterChange& c = changes[i];
        // The same value on every lane that reads it: said once, for all.
        std::size_t same = 1;
        for (std::size_t j = i + 1; j < changes.size(); ++j)
            if (changes[j].name == c.name && changes[j].value == c.value) ++same;
        std::size_t readers = 0;
        for (const core::Lane& lane : scenario_.lanes) readers += core::controllerReads(lane.controller, c.name);
        QString who;
        if (same > 1 && same == readers) {
            who = readers == scenario_.lanes.size() ? tr("both") : QString();
            for (std::size_t j = i + 1; j < changes.size(); ++j)
                if (changes[j].name == c.name && changes[j].value == c.value) done[j] = true;
        } else {
            const core::ControllerKind* kind = core::findControllerKind(c.controller);
            who = kind ? QString::fromUtf8(kind->displayName.data(), static_cast<qsizetype>(kind->displayName.size()))
                       : QString::fromStdString(c.controller);
        }
        const QString name = QString::fromStdString(c.name);
        parts << (paper ? tr("%1%2 = %3 (paper %4)") : tr("%1%2 = %3 (default %4)"))
                     .arg(who.isEmpty() ? QString() : who + QLatin1Char(' '), name, number(c.value), number(c.paper));
    }
    return (paper ? tr("Differs from the paper's case: %1.") : tr("Differs from the default case: %1."))
               .arg(parts.join(QStringLiteral("; "))) +
           real;
}

}  // namespace hsmc::ui
