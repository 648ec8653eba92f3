// SPDX-License-Identifier: MIT
#pragma once
// RestoreOfferBar: the offer of an autosave left by a session that did not end cleanly, as a bar
// across the bottom of the plots instead of a question that blocks the window. The lab shows it
// when it starts with a run or a preset of its own (`hsmc-lab --run`, `--preset`: a kiosk or a
// class), so the run goes on while the offer waits; "Restore" loads the autosaved scenario (its
// edits count as unsaved), "Discard" deletes it. Ignored, the offer comes back at the next start.
// It floats across the bottom of the plot panel (PlotOverlayBar). GUI thread only.
#include "PlotOverlayBar.h"

class QLabel;
class QPushButton;

namespace hsmc::ui {

class RestoreOfferBar : public PlotOverlayBar {
    Q_OBJECT
public:
    explicit RestoreOfferBar(QWidget* over);

    /// Shows the offer: when the autosave was written and what it holds (a preset's name).
    void offer(const QString& when, const QString& what);
    [[nodiscard]] QString text() const;
    [[nodiscard]] QPushButton* restoreButton() const { return restore_; }
    [[nodiscard]] QPushButton* discardButton() const { return discard_; }

signals:
    void restoreRequested();
    void discardRequested();

private:
    void place() override;

    QLabel* label_ = nullptr;
    QPushButton* restore_ = nullptr;
    QPushButton* discard_ = nullptr;
};

}  // namespace hsmc::ui
