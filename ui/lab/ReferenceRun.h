// SPDX-License-Identifier: MIT
#pragma once
// ReferenceRun: when the run on the plots becomes the reference (the "ghost" drawn pale under
// the live curves, with its whole-run measures beside the live ones in the metrics table), and
// when that reference goes. The plots (PlotPanel::keepReference) and the table
// (MetricsTable::keepReference) hold the data; this class keeps them in step:
// - keep(): the explicit "Keep as reference" (G) — the run so far, while it goes on;
// - runEnding(): a reset or a load is about to clear the run — it is kept first, unless the
//   automatic keep is off or nothing has run (then the old reference stays: two resets in a row
//   do not lose it);
// - plantLoaded(): after a load, a reference of another plant is dropped (its signals are not
//   this plant's); one of the same plant stays, so a preset's run compares with the last one;
// - clear(): "Clear reference" (Shift+G).
// GUI thread only.
#include <QObject>
#include <QString>

#include <string>

namespace hsmc::ui {

class LabActions;
class MetricsTable;
class PlotPanel;

class ReferenceRun : public QObject {
    Q_OBJECT
public:
    ReferenceRun(PlotPanel* plots, MetricsTable* metrics, QObject* parent = nullptr);

    /// Wires the actions' keepReference, clearReference and autoReference to this.
    void wire(const LabActions& actions);
    /// The run drawn now becomes the reference; false (the old one kept) when nothing has run.
    bool keep();
    void clear();
    /// A reset or a load is about to clear the run (call before the plots and the table clear).
    void runEnding();
    /// A scenario of this plant was loaded (call after the plots have its rows).
    void plantLoaded(const std::string& plantId);
    /// Whether a reset or a load keeps the run as the reference (default: yes).
    void setAutomatic(bool on) { automatic_ = on; }
    [[nodiscard]] bool automatic() const { return automatic_; }
    [[nodiscard]] bool active() const;
    /// The plant of the reference ("" when none).
    [[nodiscard]] const std::string& plantId() const { return plantId_; }

signals:
    /// A reference was kept or dropped; message: one line for the status bar.
    void changed(bool active, const QString& message);

private:
    PlotPanel* plots_;
    MetricsTable* metrics_;
    std::string plantId_;
    bool automatic_ = true;
};

}  // namespace hsmc::ui
