// SPDX-License-Identifier: MIT
#pragma once
// PlotExport: one Qwt plot, or a grid of them (the dashboard), to PNG, SVG or PDF through
// QwtPlotRenderer, written through io::SafeFile (a failed export leaves an old file untouched;
// a device or FIFO is written in place).
// ImageExportDialog asks for the size (mm or px) and the resolution.
//
// GUI thread only (the plots are widgets).
#include <QDialog>
#include <QList>
#include <QSizeF>
#include <QString>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QwtPlot;

namespace hsmc::ui {

struct ImageExportOptions {
    enum class Unit { Millimetres, Pixels };
    QSizeF size{180.0, 120.0};  ///< in `unit`
    Unit unit = Unit::Millimetres;
    int dpi = 150;  ///< dots per inch: sizes fonts and lines, and px ↔ mm

    /// The size in pixels (PNG, SVG viewport) and in millimetres (PDF page).
    [[nodiscard]] QSize pixels() const;
    [[nodiscard]] QSizeF millimetres() const;
};

/// A plot of the dashboard at (row, column) of its grid.
struct DashboardCell {
    QwtPlot* plot = nullptr;
    int row = 0;
    int column = 0;
};

/// The format from the file name's suffix: "png", "svg" or "pdf"; empty for anything else.
[[nodiscard]] QString imageFormat(const QString& path);

/// Renders one plot to path (format from the suffix). False with *error naming the path and the
/// reason on failure (an old file is left as it was).
bool exportPlot(QwtPlot* plot, const QString& path, const ImageExportOptions& options, QString* error = nullptr);

/// Renders every cell into one image/page: a title band, column titles over the grid, and each
/// plot in its cell.
bool exportDashboard(const QList<DashboardCell>& cells, const QString& title, const QStringList& columnTitles,
                     const QString& path, const ImageExportOptions& options, QString* error = nullptr);

/// The small dialog for the size and the resolution.
class ImageExportDialog : public QDialog {
    Q_OBJECT
public:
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
