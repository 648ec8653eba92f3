// SPDX-License-Identifier: MIT
#pragma once
// MetricsTable: the live performance measures of both controllers side by side (settling time,
// peak |u|, chattering index, RMS of u over the last second, IAE of each position). GUI thread
// only: fed with the samples the lab window drains (add()), redrawn by refresh() a few times a
// second. The better value of each row is shown in bold.
#include "control/ControllerKind.h"
#include "metrics/MetricsAccumulator.h"
#include "plants/Plant.h"

#include <QTableWidget>

#include <memory>
#include <optional>

namespace hsmc::ui {

class MetricsTable : public QTableWidget {
    Q_OBJECT
public:
    explicit MetricsTable(QWidget* parent = nullptr);

    /// Sets the rows for a plant and sample period ts (s); clears the measures.
    void setPlant(std::shared_ptr<const core::Plant> plant, double ts);
    /// The controllers of the two columns: their names and colours head the columns.
    void setLanes(const core::ControllerKind& left, const core::ControllerKind& right);
    void clear();
    void add(int lane, const core::Sample& s);
    void refresh();
    [[nodiscard]] core::Metrics metrics(int lane) const;
    [[nodiscard]] std::uint64_t count(int lane) const;

private:
    std::shared_ptr<const core::Plant> plant_;
    std::optional<core::MetricsAccumulator> acc_[2];
    bool dirty_ = true;
};

}  // namespace hsmc::ui
