// SPDX-License-Identifier: MIT
#pragma once
// ToolTips: keeps every tooltip of the application on the screen. Qt draws a plain-text tooltip
// on one line per line of its text, so a long sentence runs past the screen's edge (seen at
// 1366×768 with the parameter and metric definitions); rich text it wraps to a width that fits.
// An application-wide event filter turns a long plain-text tooltip — a widget's own, or an item
// view's item — into the same words as wrapped rich text, so no widget has to remember to.
#include <QObject>
#include <QString>

namespace hsmc::ui {

class ToolTips : public QObject {
    Q_OBJECT
public:
    /// Installs the filter on the application once (later calls do nothing).
    static void install();
    /// text as a tooltip that wraps: a long plain-text line becomes escaped rich text (line
    /// breaks kept); rich text and short text are returned as they are.
    [[nodiscard]] static QString wrapped(const QString& text);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    using QObject::QObject;
};

}  // namespace hsmc::ui
