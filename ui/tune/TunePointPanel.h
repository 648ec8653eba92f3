// SPDX-License-Identifier: MIT
#pragma once
// TunePointPanel: one evaluation of a tuning in words — its parameter values beside the base
// lane's, its cost, each term's metric and the draws that failed. What Apply would load.
// GUI thread only.
#include "tune/Tuner.h"

#include <QWidget>

#include <string>
#include <vector>

class QLabel;

namespace hsmc::ui {

class TunePointPanel : public QWidget {
    Q_OBJECT
public:
    explicit TunePointPanel(QWidget* parent = nullptr);

    /// Nothing chosen yet.
    void clear();
    /// Shows evaluation e of the tuning setup (parameters: its TuneSpace::parameterNames; what:
    /// "the best cost", "Pareto point 3 of 12") beside the lane's parameters it started from.
    void show(const std::vector<std::string>& parameters, const core::TuneEvaluation& e, const core::TuneSetup& setup,
              const QString& what);
    [[nodiscard]] QString text() const;

private:
    QLabel* label_ = nullptr;
};

}  // namespace hsmc::ui
