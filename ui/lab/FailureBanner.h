// SPDX-License-Identifier: MIT
#pragma once
// FailureBanner: the banner over the plots of a lane that stopped (diverged, fell, singular law):
// the simulation's own message (what left its bound), the likely causes the lab can see in the
// parameters (StopCauses), and "Restore the last settings that stayed upright". It floats over the
// plot panel (a child, outside its layout), across the top of that lane's column of plots (the
// whole width when the plots overlay both lanes), and follows the panel's resizes. GUI thread only.
#include "PlotOverlayBar.h"

#include <QPointer>
#include <QString>
#include <QStringList>

class QLabel;
class QPushButton;

namespace hsmc::ui {

class PlotPanel;

class FailureBanner : public PlotOverlayBar {
    Q_OBJECT
public:
    explicit FailureBanner(PlotPanel* plots);

    /// Shows the banner over lane's plots: message (the stop), causes (may be empty), and whether
    /// there are settings to restore.
    void showFailure(int lane, const QString& message, const QStringList& causes, bool canRestore);
    [[nodiscard]] int lane() const { return lane_; }
    [[nodiscard]] QString text() const;
    [[nodiscard]] QPushButton* restoreButton() const { return restore_; }

signals:
    void restoreRequested(int lane);

private:
    void place() override;

    PlotPanel* plots_;
    QLabel* label_ = nullptr;
    QPushButton* restore_ = nullptr;
    int lane_ = -1;
};

}  // namespace hsmc::ui
