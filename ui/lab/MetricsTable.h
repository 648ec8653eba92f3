// SPDX-License-Identifier: MIT
#pragma once
// MetricsTable: the live performance measures of both controllers side by side (settling time,
// peak |u|, chattering index, RMS of u, IAE of each position), each measured since the last edit
// that changed its lane (EditLanes.h) or the last reset — the span, which each column's header
// names ("since t = 12.3 s (last edit: k)", "since reset"). A whole-run measure would let a long
// run show a settling time of 1000 s and a peak |u| of the start's transient after any edit; the
// command line and the report keep their whole-run measures (core::MetricsAccumulator as is).
//
// GUI thread only: fed with the samples the lab window drains (add()), told of every applied edit
// (edited()), redrawn by refresh() a few times a second (no work that grows with the run). An edit
// is reported a little after the samples that follow it may have been drained: the table keeps
// the last 16 384 samples of each lane and measures the span again from the edit's own sample.
// The better value of each row is shown in bold.
//
// A reference run (keepReference(), with the plots' ghost; MetricsReference.cpp) shows, in grey
// under each live value, that run's whole-run measure ("ref 0.595"; the item's kReferenceRole),
// from its first sample to its last — the table keeps a whole-run accumulator per lane beside the
// span's; the column header says "ref: whole run".
#include "control/ControllerKind.h"
#include "metrics/MetricsAccumulator.h"
#include "plants/Plant.h"
#include "sim/EventLog.h"
#include "sim/Scenario.h"

#include <QString>
#include <QTableWidget>

#include <memory>
#include <optional>
#include <vector>

namespace hsmc::ui {

class MetricsTable : public QTableWidget {
    Q_OBJECT
public:
    explicit MetricsTable(QWidget* parent = nullptr);
    /// The item data role holding the reference run's value under a live one ("ref 0.595").
    static constexpr int kReferenceRole = Qt::UserRole + 1;

    /// Sets the rows for a plant and sample period ts (s); clears the measures.
    void setPlant(std::shared_ptr<const core::Plant> plant, double ts);
    /// The controllers of the two columns: their names and colours head the columns.
    void setLanes(const core::ControllerKind& left, const core::ControllerKind& right);
    /// The lanes' controllers (which parameters each one reads): call on every load and reset.
    void setScenario(const core::Scenario& s);
    /// Back to an empty span "since reset".
    void clear();
    void add(int lane, const core::Sample& s);
    /// An edit the simulation applied at t (s): the lanes it changed measure from t on.
    void edited(double t, const hsmc::core::Event& e);
    void refresh();
    /// The measures of a lane over its span.
    [[nodiscard]] core::Metrics metrics(int lane) const;
    [[nodiscard]] std::uint64_t count(int lane) const;
    /// The run so far becomes the reference: its whole-run measures are shown beside the live
    /// ones until clearReference(). False (the old reference kept) when nothing has run.
    bool keepReference();
    void clearReference();
    [[nodiscard]] bool hasReference() const { return reference_[0].has_value() || reference_[1].has_value(); }
    /// The reference's whole-run measures of a lane (nullopt: none, or that lane had no sample).
    [[nodiscard]] const std::optional<core::Metrics>& reference(int lane) const { return reference_[lane]; }
    /// The whole run's measures of a lane since the last reset or load (what keepReference keeps).
    [[nodiscard]] core::Metrics wholeRun(int lane) const;
    /// Where the lane's span starts (s), and the span in words as its column's header says it.
    [[nodiscard]] double spanStart(int lane) const { return spanStart_[lane]; }
    [[nodiscard]] QString spanText(int lane) const;

private:
    struct Kept {
        double t;
        core::State x;
        double u;
    };
    void restart(int lane, double t, const QString& what);
    void updateHeaders();
    void showReference();
    static QAbstractItemDelegate* referenceDelegate(QObject* parent);

    std::shared_ptr<const core::Plant> plant_;
    std::optional<core::MetricsAccumulator> acc_[2];
    std::optional<core::MetricsAccumulator> whole_[2];  // since the last reset, never restarted
    std::optional<core::Metrics> reference_[2];
    double referenceEnd_[2] = {0.0, 0.0};  // the reference run's last sample, s
    double lastT_[2] = {0.0, 0.0};         // the newest sample's time, s
    std::vector<Kept> kept_[2];            // a ring of the last samples of each lane
    std::size_t keptHead_[2] = {0, 0};
    core::Scenario scenario_;
    const core::ControllerKind* kinds_[2] = {nullptr, nullptr};
    double spanStart_[2] = {0.0, 0.0};
    QString spanWhat_[2];  // the edit the span starts at; empty: the reset
    bool dirty_ = true;
};

}  // namespace hsmc::ui
