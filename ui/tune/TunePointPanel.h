// SPDX-License-Identifier: MIT
#pragma once
// TunePointPanel: one evaluation of a tuning in words — its parameter values beside the base
// lane's, its cost, each term's metric and the draws that failed. What Apply would load.
// GUI thread only.
#include "tune/Tuner.h"

#include <QWidget>

class QLabel;

namespace hsmc::ui {

class TunePointPanel : public QWidget {
    Q_OBJECT
public:
    explicit TunePointPanel(QWidget* parent = nullptr);

    /// Nothing chosen yet.
    void clear();
    /// Shows evaluation e of result (what: "best", "Pareto point 3 of 12"); base: the lane's
    /// parameters the tuning started from.
    void show(const core::TuneResult& result, const core::TuneSetup& setup, std::size_t index, const QString& what);
    [[nodiscard]] QString text() const;

private:
    QLabel* label_ = nullptr;
};

}  // namespace hsmc::ui
