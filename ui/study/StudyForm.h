// SPDX-License-Identifier: MIT
#pragma once
// StudyForm: the Robustness window's form — what a study varies and how it judges a run.
//
// Grid (one or two axes: a study variable, its range, the number of points, linear or log
// spacing) or Monte-Carlo (N runs, up to kRandomRows variables each with a uniform or normal
// distribution); the seed and whether each cell draws its own disturbance; the settling time a
// successful run must reach; the metric the maps are coloured by. The pickers list every
// core::studyVariables(plant) entry with its label and unit; choosing one puts its default range
// in the fields. The form never corrects a value: spec() builds what is shown and the window
// reports core::validate's message. GUI thread only.
#include "study/StudyRunner.h"

#include <QString>
#include <QWidget>

#include <optional>

#include <array>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;
class QStackedWidget;

namespace hsmc::ui {

class StudyForm : public QWidget {
    Q_OBJECT
public:
    explicit StudyForm(QWidget* parent = nullptr);

    static constexpr int kRandomRows = 3;

    /// The variables of this plant in every picker (keeps a chosen name the plant also has).
    void setPlant(const std::string& plantId);
    /// Shows spec (its plant's variables, its form, axes or distributions, seed, success) and the metric.
    void setSpec(const core::StudySpec& spec, core::StudyMetric metric);
    /// The study the form shows, on base.
    [[nodiscard]] core::StudySpec spec(const core::Scenario& base) const;
    [[nodiscard]] core::StudyMetric metric() const;
    /// What the form cannot turn into a study (a seed that is not a number); nullopt when spec() is
    /// what the form shows. core::validate judges the rest.
    [[nodiscard]] std::optional<QString> problem() const;

    // The controls, for the tests.
    [[nodiscard]] QComboBox* formBox() const { return form_; }
    [[nodiscard]] QComboBox* metricBox() const { return metric_; }

signals:
    /// The metric to colour by changed (the maps recolour without running again).
    void metricChanged(hsmc::core::StudyMetric metric);

private:
    struct AxisRow {
        QCheckBox* on = nullptr;  // the second axis only
        QComboBox* name = nullptr;
        QDoubleSpinBox* lo = nullptr;
        QDoubleSpinBox* hi = nullptr;
        QSpinBox* points = nullptr;
        QComboBox* spacing = nullptr;
    };
    struct RandomRow {
        QCheckBox* on = nullptr;
        QComboBox* name = nullptr;
        QComboBox* kind = nullptr;
        QDoubleSpinBox* a = nullptr;
        QDoubleSpinBox* b = nullptr;
    };
    QWidget* buildGrid();
    QWidget* buildMonteCarlo();
    void fillNames(QComboBox* box);
    void defaultRange(const AxisRow& row);
    void defaultDistribution(const RandomRow& row);
    void selectName(QComboBox* box, const std::string& name);

    std::string plant_;
    std::vector<core::StudyVariableInfo> variables_;
    QComboBox* form_ = nullptr;
    QStackedWidget* pages_ = nullptr;
    std::array<AxisRow, 2> axes_{};
    QSpinBox* runs_ = nullptr;
    std::array<RandomRow, kRandomRows> random_{};
    QLineEdit* seed_ = nullptr;
    QCheckBox* perCellSeed_ = nullptr;
    QDoubleSpinBox* settle_ = nullptr;
    QComboBox* metric_ = nullptr;
};

}  // namespace hsmc::ui
