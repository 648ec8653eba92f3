// SPDX-License-Identifier: MIT
#pragma once
// TuneForm: the Tune window's form — the same choices as `hsmc-cli tune`.
//
// The controller lane (HRSMC or HRFSMC, those the base has, or both with shared surfaces), the
// free parameters (a checkable list of every parameter the lane's controller reads — for both,
// marked shared or one lane's own — each with its from/to filled with the tuner's default range
// for the base), the cost terms with their weights, the robust draws and how they
// are aggregated (mean, worst, q90), the algorithm, the budget of evaluations, the seed and the
// run's duration. The form never corrects a value: setup() says what it cannot read, and
// core::validate / core::TuneSpace judge the rest. GUI thread only.
#include "tune/Tuner.h"

#include <QString>
#include <QStringList>
#include <QWidget>

#include <optional>
#include <string>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QTableWidget;

namespace hsmc::ui {

class TuneForm : public QWidget {
    Q_OBJECT
public:
    explicit TuneForm(QWidget* parent = nullptr);
    /// A cost term's metric for people, with its unit ("Settling time (s)").
    [[nodiscard]] static QString metricLabel(core::TuneMetric m);

    /// The scenario tuned: its lanes in the controller list, its parameters' default ranges in the
    /// free list (what is checked stays checked where the new base has it), its duration.
    void setBase(const core::Scenario& base);
    /// The tuning the form shows on the base; nullopt with *error when a field cannot be read.
    [[nodiscard]] std::optional<core::TuneSetup> setup(QString* error) const;

    /// Checks exactly these free parameters (their ranges as shown).
    void setFree(const QStringList& names);
    /// Checks exactly these cost terms with their weights.
    void setCost(const std::vector<core::CostTerm>& terms);
    void setAlgorithm(core::TuneAlgorithm a);

    // The controls, for the tests.
    [[nodiscard]] QComboBox* controllerBox() const { return controller_; }
    [[nodiscard]] QTableWidget* freeTable() const { return free_; }
    [[nodiscard]] QTableWidget* costTable() const { return cost_; }
    [[nodiscard]] QSpinBox* robustBox() const { return robust_; }
    [[nodiscard]] QComboBox* aggregateBox() const { return aggregate_; }
    [[nodiscard]] QComboBox* algorithmBox() const { return algorithm_; }
    [[nodiscard]] QSpinBox* budgetBox() const { return budget_; }
    [[nodiscard]] QSpinBox* seedBox() const { return seed_; }
    [[nodiscard]] QDoubleSpinBox* durationBox() const { return duration_; }

private:
    void fillFree();
    void onAlgorithm();

    core::Scenario base_;
    QComboBox* controller_ = nullptr;
    QTableWidget* free_ = nullptr;
    QTableWidget* cost_ = nullptr;
    QSpinBox* robust_ = nullptr;
    QComboBox* aggregate_ = nullptr;
    QComboBox* algorithm_ = nullptr;
    QSpinBox* budget_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QDoubleSpinBox* duration_ = nullptr;
    bool costTouched_ = false;  // the user chose the cost terms: an algorithm switch keeps them
};

}  // namespace hsmc::ui
