// SPDX-License-Identifier: MIT
#pragma once
// PlotOverlayBar: what the bars that float over the plot panel share (the failure banner, the
// autosave offer): a coloured frame that is a child of the panel but outside its layout, placed
// across the top or the bottom of an area of it, its height following its width, and placed
// again whenever the panel resizes or relays out. GUI thread only.
#include <QFrame>

namespace hsmc::ui {

class PlotOverlayBar : public QFrame {
    Q_OBJECT
public:
    struct Colours {
        const char* background;  ///< "#fde7ea"
        const char* border;      ///< "#b00020"
        const char* text;        ///< "#5f0010"
    };

protected:
    /// objectName names the frame in its style sheet (and for the tests).
    PlotOverlayBar(QWidget* over, const QString& objectName, Colours colours);

    /// Where the bar goes: called when it is shown and on every resize of the panel.
    virtual void place() = 0;
    /// Puts the bar across area (the panel's coordinates), 8 px in from the given edge
    /// (Qt::AlignTop or Qt::AlignBottom), at least minWidth wide.
    void placeIn(const QRect& area, Qt::Alignment edge, int minWidth = 220);

    bool eventFilter(QObject* watched, QEvent* event) override;

    QWidget* over_;
};

}  // namespace hsmc::ui
