// SPDX-License-Identifier: MIT
#include "ImageExportDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

namespace hsmc::ui {

ImageExportDialog::ImageExportDialog(const ImageExportOptions& initial, const QString& what, QWidget* parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("imageExportDialog"));
    setWindowTitle(tr("Export %1").arg(what));
    auto* form = new QFormLayout(this);
    width_ = new QDoubleSpinBox(this);
    width_->setObjectName(QStringLiteral("exportWidth"));
    height_ = new QDoubleSpinBox(this);
    height_->setObjectName(QStringLiteral("exportHeight"));
    for (QDoubleSpinBox* b : {width_, height_}) {
        b->setRange(1.0, 20000.0);
        b->setDecimals(1);
        b->setKeyboardTracking(false);
    }
    unit_ = new QComboBox(this);
    unit_->setObjectName(QStringLiteral("exportUnit"));
    unit_->addItem(tr("mm"));
    unit_->addItem(tr("px"));
    dpi_ = new QSpinBox(this);
    dpi_->setObjectName(QStringLiteral("exportDpi"));
    dpi_->setRange(36, 1200);
    dpi_->setSuffix(tr(" dpi"));
    dpi_->setToolTip(tr("Resolution: sets the pixel count of a size in mm, and the size of fonts and lines"));
    note_ = new QLabel(this);
    note_->setObjectName(QStringLiteral("exportNote"));
    note_->setWordWrap(true);
    form->addRow(tr("Width"), width_);
    form->addRow(tr("Height"), height_);
    form->addRow(tr("Unit"), unit_);
    form->addRow(tr("Resolution"), dpi_);
    form->addRow(note_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    width_->setValue(initial.size.width());
    height_->setValue(initial.size.height());
    unit_->setCurrentIndex(initial.unit == ImageExportOptions::Unit::Pixels ? 1 : 0);
    dpi_->setValue(initial.dpi);
    // Switching the unit converts the numbers: the same picture, described the other way.
    connect(unit_, &QComboBox::currentIndexChanged, this, [this](int i) {
        ImageExportOptions o = options();
        o.unit = i == 1 ? ImageExportOptions::Unit::Millimetres : ImageExportOptions::Unit::Pixels;
        const QSizeF s = i == 1 ? QSizeF(o.pixels()) : o.millimetres();
        width_->setValue(s.width());
        height_->setValue(s.height());
        updateNote();
    });
    for (QDoubleSpinBox* b : {width_, height_})
        connect(b, &QDoubleSpinBox::valueChanged, this, &ImageExportDialog::updateNote);
    connect(dpi_, &QSpinBox::valueChanged, this, &ImageExportDialog::updateNote);
    updateNote();
}

ImageExportOptions ImageExportDialog::options() const
{
    ImageExportOptions o;
    o.size = QSizeF(width_->value(), height_->value());
    o.unit = unit_->currentIndex() == 1 ? ImageExportOptions::Unit::Pixels : ImageExportOptions::Unit::Millimetres;
    o.dpi = dpi_->value();
    return o;
}

void ImageExportDialog::updateNote()
{
    const ImageExportOptions o = options();
    const QSize px = o.pixels();
    const QSizeF mm = o.millimetres();
    note_->setText(tr("%1 × %2 px = %3 × %4 mm at %5 dpi (PNG and SVG use the pixels, PDF the millimetres).")
                       .arg(px.width())
                       .arg(px.height())
                       .arg(mm.width(), 0, 'f', 1)
                       .arg(mm.height(), 0, 'f', 1)
                       .arg(o.dpi));
}

}  // namespace hsmc::ui
