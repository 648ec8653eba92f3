// SPDX-License-Identifier: MIT
#pragma once
// ImageExportDialog: asks for the size of an exported image (mm or px) and its resolution;
// switching the unit converts the numbers, and a note says what the choice gives in both.
// GUI thread only.
#include "ImageExportOptions.h"

#include <QDialog>
#include <QString>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace hsmc::ui {

class ImageExportDialog : public QDialog {
    Q_OBJECT
public:
    /// what: the thing exported, for the title ("the dashboard", "x₁ (rad) (HRSMC)").
    ImageExportDialog(const ImageExportOptions& initial, const QString& what, QWidget* parent = nullptr);
    [[nodiscard]] ImageExportOptions options() const;

private:
    void updateNote();
    QDoubleSpinBox* width_;
    QDoubleSpinBox* height_;
    QComboBox* unit_;
    QSpinBox* dpi_;
    QLabel* note_;
};

}  // namespace hsmc::ui
