// SPDX-License-Identifier: MIT
#include "RobustnessWindow.h"

#include "QtText.h"

#include "DistributionsView.h"
#include "RobustnessMaps.h"
#include "StudyForm.h"
#include "StudyJob.h"
#include "StudySummaryPanel.h"
#include "StudyTableCsv.h"
#include "StudyText.h"

#include <QStringList>  // before io/StudyFile.h, which uses it without including it

#include "io/SafeFile.h"
#include "io/StudyFile.h"
#include "plants/Plant.h"
#include "study/StudyFigures.h"
#include "study/StudyMapPlot.h"

#include <qwt_abstract_legend.h>
#include <qwt_plot.h>
#include <qwt_scale_widget.h>
#include <qwt_text_label.h>

#include <QCloseEvent>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QStackedWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

namespace hsmc::ui {

namespace {
QString duration(double s)
{
    if (!std::isfinite(s)) return QStringLiteral("…");
    if (s < 60) return QObject::tr("%1 s").arg(static_cast<int>(std::ceil(s)));
    return QObject::tr("%1 min %2 s").arg(static_cast<int>(s) / 60).arg(static_cast<int>(s) % 60);
}
}  // namespace

RobustnessWindow::RobustnessWindow(Host host, QWidget* parent) : QWidget(parent), host_(std::move(host))
{
    setObjectName(QStringLiteral("robustnessWindow"));
    setWindowTitle(tr("Robustness study — HSMC Lab"));
    job_ = new StudyJob(this);
    connect(job_, &StudyJob::results, this, &RobustnessWindow::onResults);
    connect(job_, &StudyJob::progress, this, &RobustnessWindow::onProgress);
    connect(job_, &StudyJob::finished, this, &RobustnessWindow::onFinished);

    auto* top = new QVBoxLayout(this);
    top->addWidget(buildToolBar());
    baseLabel_ = new QLabel;
    baseLabel_->setObjectName(QStringLiteral("studyBase"));
    baseLabel_->setWordWrap(true);
    top->addWidget(baseLabel_);

    auto* split = new QSplitter(Qt::Horizontal);
    auto* left = new QWidget;
    auto* lv = new QVBoxLayout(left);
    lv->setContentsMargins(0, 0, 0, 0);
    form_ = new StudyForm;
    auto* scroll = new QScrollArea;
    scroll->setWidget(form_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    // Wide enough for the pickers at 1366 px (the maps take the rest); a narrower splitter scrolls
    // the form rather than cutting it.
    scroll->setMinimumWidth(std::min(380, form_->sizeHint().width() + scroll->verticalScrollBar()->sizeHint().width()));
    lv->addWidget(scroll, 1);
    auto* buttons = new QHBoxLayout;
    run_ = new QPushButton(tr("&Run study"));
    run_->setObjectName(QStringLiteral("studyRun"));
    run_->setDefault(true);
    run_->setToolTip(tr("Run every cell of the study on the other cores, while the lab keeps running"));
    cancel_ = new QPushButton(tr("&Cancel"));
    cancel_->setObjectName(QStringLiteral("studyCancel"));
    cancel_->setEnabled(false);
    cancel_->setToolTip(tr("Stop the study; the cells already run stay on the maps"));
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    lv->addLayout(buttons);
    split->addWidget(left);

    auto* right = new QWidget;
    auto* rv = new QVBoxLayout(right);
    rv->setContentsMargins(0, 0, 0, 0);
    views_ = new QStackedWidget;
    maps_ = new RobustnessMaps;
    distributions_ = new DistributionsView;
    views_->addWidget(maps_);
    views_->addWidget(distributions_);
    rv->addWidget(views_, 1);
    summary_ = new StudySummaryPanel;
    rv->addWidget(summary_);
    split->addWidget(right);
    split->setStretchFactor(0, 0);
    split->setStretchFactor(1, 1);
    split->setSizes({380, 1000});
    top->addWidget(split, 1);

    auto* bottom = new QHBoxLayout;
    progress_ = new QProgressBar;
    progress_->setObjectName(QStringLiteral("studyProgress"));
    progress_->setTextVisible(true);
    progress_->setFormat(tr("No study run yet"));
    progress_->setValue(0);
    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("studyMessage"));
    message_->setWordWrap(true);
    bottom->addWidget(progress_, 1);
    bottom->addWidget(message_, 2);
    top->addLayout(bottom);

    connect(run_, &QPushButton::clicked, this, [this] { runStudy(); });
    connect(cancel_, &QPushButton::clicked, this, &RobustnessWindow::cancel);
    connect(form_, &StudyForm::metricChanged, this, [this](core::StudyMetric m) {
        maps_->setMetric(m);
        summary_->setMetric(m);
    });
    connect(maps_, &RobustnessMaps::cellClicked, this, &RobustnessWindow::loadCell);

    useLabScenario();
    followFont();
    resize(1280, 720);
}

RobustnessWindow::~RobustnessWindow() = default;

QWidget* RobustnessWindow::buildToolBar()
{
    auto* bar = new QWidget;
    auto* h = new QHBoxLayout(bar);
    h->setContentsMargins(0, 0, 0, 0);
    auto button = [&](const QString& name, const QString& text, const QString& tip, auto slot) {
        auto* b = new QToolButton;
        b->setObjectName(name);
        b->setText(text);
        b->setToolTip(tip);
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        connect(b, &QToolButton::clicked, this, slot);
        h->addWidget(b);
        return b;
    };
    button(QStringLiteral("studyFromLab"), tr("From the &lab"), tr("The lab's scenario as it is now becomes the base"),
           [this] { useLabScenario(); });
    open_ = button(QStringLiteral("studyOpen"), tr("&Open…"), tr("Open a study file"), [this] { openDialog(); });
    auto* builtIn = new QMenu(open_);
    for (const QString& path : io::builtInStudies())
        builtIn->addAction(QFileInfo(path).completeBaseName(), this, [this, path] { openStudy(path); });
    open_->setMenu(builtIn);
    open_->setPopupMode(QToolButton::MenuButtonPopup);
    button(QStringLiteral("studySave"), tr("&Save study…"), tr("Save the study (its base, what it varies, success)"),
           [this] {
               const QString path = host_.file(tr("Save study"), tr("HSMC Lab studies (*.json)"), true,
                                               QString::fromStdString(name_.empty() ? "study" : name_) + ".json");
               if (!path.isEmpty()) saveStudy(path);
           });
    button(QStringLiteral("studyExportMaps"), tr("Export &maps…"), tr("The maps (or the distributions) as PNG or SVG"),
           [this] {
               const QString path = host_.file(tr("Export maps"), tr("Images (*.png *.svg)"), true,
                                               QString::fromStdString(name_.empty() ? "study" : name_) + "-maps.png");
               if (!path.isEmpty()) exportMaps(path);
           });
    button(QStringLiteral("studyExportTable"), tr("Export &table…"), tr("Every cell's values and measures as CSV"),
           [this] {
               const QString path = host_.file(tr("Export table"), tr("CSV (*.csv)"), true,
                                               QString::fromStdString(name_.empty() ? "study" : name_) + "-runs.csv");
               if (!path.isEmpty()) exportTable(path);
           });
    h->addStretch(1);
    button(QStringLiteral("studyHelp"), tr("&Help"), tr("What a study measures and how to read it"), [this] {
        if (host_.help) host_.help(QStringLiteral("robustness"));
    });
    return bar;
}

bool RobustnessWindow::isRunning() const
{
    return job_->running();
}

void RobustnessWindow::useLabScenario()
{
    if (!host_.scenario) return;
    base_ = host_.scenario();
    baseName_ = tr("the lab's scenario");
    name_.clear();
    description_.clear();
    form_->setPlant(base_.plant);
    showBase();
}

void RobustnessWindow::showBase()
{
    QString plant = QString::fromStdString(base_.plant);
    try {
        plant = io::qs(core::makePlant(base_.plant)->displayName());
    } catch (const std::exception&) {
        // an unknown plant: validate() names it when the study runs
    }
    baseLabel_->setText(tr("<b>Base:</b> %1 — %2, %3 s").arg(baseName_.toHtmlEscaped(), plant).arg(base_.duration));
}

void RobustnessWindow::setStudy(const core::StudySpec& spec, core::StudyMetric metric)
{
    base_ = spec.base;
    name_ = spec.name;
    description_ = spec.description;
    baseName_ = spec.name.empty() ? tr("a study file") : QString::fromStdString(spec.name);
    form_->setSpec(spec, metric);
    showBase();
    if (!spec.description.empty()) showMessage(QString::fromStdString(spec.description));
}

bool RobustnessWindow::openStudy(const QString& path)
{
    const io::StudyResult r = io::loadStudy(path);
    if (!r.study) {
        if (host_.warn)
            host_.warn(tr("Open study"), tr("Could not open %1: %2").arg(QDir::toNativeSeparators(path), r.error));
        showMessage(r.error, true);
        return false;
    }
    const auto metric = core::metricFromId(r.study->colourBy.toStdString());
    setStudy(r.study->spec, metric.value_or(core::StudyMetric::SettlingTime));
    return true;
}

void RobustnessWindow::openDialog()
{
    const QString path = host_.file(tr("Open study"), tr("HSMC Lab studies (*.json);;All files (*)"), false, {});
    if (!path.isEmpty()) openStudy(path);
}

bool RobustnessWindow::runStudy()
{
    core::StudySpec spec = form_->spec(base_);
    spec.name = name_;
    spec.description = description_;
    if (const auto why = form_->problem()) {
        showMessage(tr("Not run: %1").arg(*why), true);
        return false;
    }
    if (const auto why = core::validate(spec)) {
        showMessage(tr("Not run: %1").arg(QString::fromStdString(*why)), true);
        return false;
    }
    running_ = spec;
    results_.clear();
    const bool grid = spec.form == core::StudyForm::Grid;
    views_->setCurrentIndex(grid ? 0 : 1);
    if (grid)
        maps_->setStudy(spec, form_->metric());
    else
        distributions_->setStudy(spec);
    followFont();  // the maps are made at the first study
    summary_->setStudy(spec);
    summary_->setMetric(form_->metric());
    const std::size_t total = core::cellCount(spec);
    progress_->setRange(0, static_cast<int>(total));
    progress_->setValue(0);
    progress_->setFormat(tr("0 / %1 cells").arg(total));
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    showMessage(tr("Running %1 cells…").arg(total));
    job_->start(spec, core::coarseToFine(spec));
    return true;
}

void RobustnessWindow::cancel()
{
    job_->cancel();
    showMessage(tr("Cancelling…"));
}

void RobustnessWindow::onResults(const std::vector<core::CellResult>& batch)
{
    results_.insert(results_.end(), batch.begin(), batch.end());
    if (running_.form == core::StudyForm::Grid)
        maps_->addResults(batch);
    else
        distributions_->setResults(results_);
    summary_->setResults(results_);
}

void RobustnessWindow::onProgress(std::size_t done, std::size_t total, double eta)
{
    progress_->setValue(static_cast<int>(done));
    progress_->setFormat(tr("%1 / %2 cells — about %3 left").arg(done).arg(total).arg(duration(eta)));
}

void RobustnessWindow::onFinished(bool cancelled)
{
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    const std::size_t total = core::cellCount(running_);
    progress_->setFormat(tr("%1 / %2 cells").arg(results_.size()).arg(total));
    if (cancelled)
        showMessage(tr("Cancelled after %1 of %2 cells.").arg(results_.size()).arg(total));
    else
        showMessage(running_.form == core::StudyForm::Grid
                        ? tr("Done: %1 cells. Click a cell to run it in the lab; hover for its numbers.").arg(total)
                        : tr("Done: %1 runs.").arg(total));
    emit studyFinished(cancelled);
}

void RobustnessWindow::loadCell(std::size_t index)
{
    const core::CellScenario cell = core::cellScenario(running_, index);
    if (cell.refused) {
        showMessage(tr("Cell %1 cannot run: %2").arg(index).arg(QString::fromStdString(*cell.refused)), true);
        return;
    }
    const QString what =
        tr("%1, cell %2")
            .arg(running_.name.empty() ? tr("Robustness study") : QString::fromStdString(running_.name))
            .arg(index);
    QString error;
    if (!host_.loadAndRun || !host_.loadAndRun(cell.scenario, what, &error)) {
        showMessage(tr("Cell %1 was not loaded: %2").arg(index).arg(error), true);
        return;
    }
    showMessage(tr("Cell %1 runs in the lab (Undo brings back the scenario before).").arg(index));
}

bool RobustnessWindow::saveStudy(const QString& path)
{
    io::StudyDocument doc;
    doc.spec = form_->spec(base_);
    doc.spec.name = name_.empty() ? QFileInfo(path).completeBaseName().toStdString() : name_;
    doc.spec.description = description_;
    doc.colourBy = io::qs(core::metricId(form_->metric()));
    if (const auto why = form_->problem()) {
        showMessage(tr("Not saved: %1").arg(*why), true);
        return false;
    }
    if (const auto why = core::validate(doc.spec)) {
        showMessage(tr("Not saved: %1").arg(QString::fromStdString(*why)), true);
        return false;
    }
    QString error;
    if (!io::saveStudy(path, doc, &error)) {
        if (host_.warn) host_.warn(tr("Save study"), error);
        showMessage(error, true);
        return false;
    }
    showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)));
    return true;
}

bool RobustnessWindow::exportMaps(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    QString error;
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg")) {
        error = tr("%1 was NOT saved: the name must end in .png or .svg").arg(QDir::toNativeSeparators(path));
    } else if (results_.empty()) {
        error = tr("%1 was NOT saved: no cell has run yet").arg(QDir::toNativeSeparators(path));
    } else {
        // The same figures as hsmc-cli study writes, drawn offscreen through QwtPlotRenderer.
        const bool svg = suffix == QLatin1String("svg");
        const bool grid = running_.form == core::StudyForm::Grid;
        const core::StudyMetric m = form_->metric();
        const QByteArray bytes =
            grid ? (svg ? StudyFigures::mapSvg(running_, results_, m) : StudyFigures::mapPng(running_, results_, m))
                 : (svg ? StudyFigures::distributionsSvg(running_, results_)
                        : StudyFigures::distributionsPng(running_, results_));
        if (bytes.isEmpty())
            error = tr("%1 was NOT saved: the figure could not be drawn").arg(QDir::toNativeSeparators(path));
        else
            io::writeFileAtomically(path, bytes, &error);
    }
    if (!error.isEmpty()) {
        if (host_.warn) host_.warn(tr("Export maps"), error);
        showMessage(error, true);
        return false;
    }
    showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)));
    return true;
}

bool RobustnessWindow::exportTable(const QString& path)
{
    QString error;
    if (!writeStudyRunsCsv(path, running_, results_, &error)) {
        if (host_.warn) host_.warn(tr("Export table"), error);
        showMessage(error, true);
        return false;
    }
    showMessage(tr("Exported %1 rows to %2").arg(results_.size()).arg(QDir::toNativeSeparators(path)));
    return true;
}

void RobustnessWindow::showMessage(const QString& text, bool error)
{
    message_->setText(text);
    message_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

void RobustnessWindow::followFont()
{
    // QwtPlot gives its scales and title fixed fonts, which an application font change (the lab's
    // presentation mode makes every text 1.5 × larger) would not reach: they follow the window's.
    const QFont base = font();
    QFont title = base;
    title.setBold(true);
    title.setPointSizeF(base.pointSizeF() * 1.5);
    for (QwtPlot* p : findChildren<QwtPlot*>()) {
        for (int a = 0; a < QwtAxis::AxisPositions; ++a)
            if (QwtScaleWidget* w = p->axisWidget(a)) w->setFont(base);
        p->titleLabel()->setFont(title);
        p->footerLabel()->setFont(base);
        if (QwtAbstractLegend* legend = p->legend()) legend->setFont(base);
    }
}

void RobustnessWindow::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::FontChange) followFont();
    QWidget::changeEvent(event);
}

void RobustnessWindow::closeEvent(QCloseEvent* event)
{
    // Closing stops the study: nobody would see its results.
    if (job_->running()) job_->cancel();
    event->accept();
}

}  // namespace hsmc::ui
