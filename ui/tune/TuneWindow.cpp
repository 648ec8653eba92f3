// SPDX-License-Identifier: MIT
#include "TuneWindow.h"

#include "TuneConvergencePlot.h"
#include "TuneForm.h"
#include "TuneJob.h"
#include "TuneParetoPlot.h"
#include "TunePointPanel.h"

#include "control/ControllerParams.h"

#include <qwt_abstract_legend.h>
#include <qwt_scale_widget.h>
#include <qwt_text_label.h>

#include <QCloseEvent>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QVBoxLayout>

#include <cmath>
#include <utility>

namespace hsmc::ui {

namespace {
QString objectiveTitle(const core::CostTerm& t)
{
    const QString label = TuneForm::metricLabel(t.metric);
    return t.weight == 1.0 ? label : QStringLiteral("%1 × %2").arg(QString::number(t.weight, 'g', 4), label);
}

// "HRSMC", or "HRSMC + HRFSMC" for both controllers tuned together.
QString tunedNames(const core::TuneSetup& s)
{
    QStringList names;
    for (const std::size_t l : core::tunedLanes(s))
        names << QString::fromStdString(s.base.lanes[l].controller).toUpper();
    return names.join(QStringLiteral(" + "));
}
}  // namespace

TuneWindow::TuneWindow(Host host, QWidget* parent) : QWidget(parent), host_(std::move(host))
{
    setObjectName(QStringLiteral("tuneWindow"));
    setWindowTitle(tr("Tune gains — HSMC Lab"));
    form_ = new TuneForm;
    job_ = new TuneJob(this);
    convergence_ = new TuneConvergencePlot;
    pareto_ = new TuneParetoPlot;
    point_ = new TunePointPanel;
    baseLabel_ = new QLabel;
    baseLabel_->setObjectName(QStringLiteral("tuneBase"));
    baseLabel_->setWordWrap(true);
    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("tuneMessage"));
    message_->setWordWrap(true);
    progress_ = new QProgressBar;
    progress_->setObjectName(QStringLiteral("tuneProgress"));
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progress_->setFormat(tr("not run yet"));
    auto button = [this](const QString& name, const QString& text, const QString& tip) {
        auto* b = new QPushButton(text);
        b->setObjectName(name);
        b->setToolTip(tip);
        return b;
    };
    run_ = button(QStringLiteral("tuneRun"), tr("&Run"), tr("Tune the gains on worker threads; the lab keeps running"));
    run_->setDefault(true);
    cancel_ = button(QStringLiteral("tuneCancel"), tr("&Cancel"),
                     tr("Stop the tuning; what was evaluated so far stays and can be applied"));
    cancel_->setEnabled(false);
    apply_ = button(QStringLiteral("tuneApply"), tr("&Apply to the lab"),
                    tr("Load the chosen gains into the lab's lane of this controller (one undoable edit)"));
    apply_->setEnabled(false);
    auto* fromLab = button(QStringLiteral("tuneFromLab"), tr("From the &lab"),
                           tr("The lab's scenario as it is now becomes the base"));
    auto* help = button(QStringLiteral("tuneHelp"), tr("&Help"), tr("How the tuning works"));

    // Left: the base and the form; middle: the two plots; right: the chosen point and Apply.
    auto* left = new QWidget;
    auto* lv = new QVBoxLayout(left);
    lv->setContentsMargins(0, 0, 0, 0);
    auto* top = new QHBoxLayout;
    top->addWidget(baseLabel_, 1);
    top->addWidget(fromLab);
    lv->addLayout(top);
    lv->addWidget(form_, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    buttons->addStretch(1);
    buttons->addWidget(help);
    lv->addLayout(buttons);
    left->setMinimumWidth(330);
    left->setMaximumWidth(420);

    auto* plots = new QSplitter(Qt::Vertical);
    plots->addWidget(convergence_);
    plots->addWidget(pareto_);
    plots->setChildrenCollapsible(false);

    auto* right = new QWidget;
    auto* rv = new QVBoxLayout(right);
    rv->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea;
    scroll->setWidget(point_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    rv->addWidget(scroll, 1);
    rv->addWidget(apply_);
    right->setMinimumWidth(230);
    right->setMaximumWidth(320);

    auto* body = new QHBoxLayout;
    body->addWidget(left);
    body->addWidget(plots, 1);
    body->addWidget(right);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(progress_, 1);
    bottom->addWidget(message_, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(body, 1);
    layout->addLayout(bottom);

    connect(run_, &QPushButton::clicked, this, [this] { runTuning(); });
    connect(cancel_, &QPushButton::clicked, this, &TuneWindow::cancel);
    connect(apply_, &QPushButton::clicked, this, [this] { apply(); });
    connect(fromLab, &QPushButton::clicked, this, &TuneWindow::useLabScenario);
    connect(help, &QPushButton::clicked, this, [this] {
        if (host_.help) host_.help(QStringLiteral("tuning"));
    });
    connect(job_, &TuneJob::evaluations, this, [this](const std::vector<core::TuneEvaluation>& batch) {
        live_.insert(live_.end(), batch.begin(), batch.end());
        convergence_->addEvaluations(batch);
        if (running_.algorithm == core::TuneAlgorithm::Nsga2) pareto_->addEvaluations(batch);
    });
    connect(job_, &TuneJob::progress, this, [this](std::size_t done, std::size_t budget, double best) {
        progress_->setRange(0, static_cast<int>(budget));
        progress_->setValue(static_cast<int>(std::min(done, budget)));
        progress_->setFormat(tr("%1 / %2 evaluations, best cost %3").arg(done).arg(budget).arg(best, 0, 'g', 4));
    });
    connect(job_, &TuneJob::finished, this, &TuneWindow::onFinished);
    connect(pareto_, &TuneParetoPlot::pointClicked, this, &TuneWindow::choose);
    pareto_->setEnabled(false);
    useLabScenario();
    followFont();
    resize(1280, 720);
}

TuneWindow::~TuneWindow() = default;

void TuneWindow::useLabScenario()
{
    if (!host_.scenario) return;
    const core::Scenario base = host_.scenario();
    form_->setBase(base);
    QString plant = QString::fromStdString(base.plant);
    if (!plant.isEmpty()) plant[0] = plant[0].toUpper();
    baseLabel_->setText(tr("Base: the lab's %1 scenario as it is now").arg(plant));
}

bool TuneWindow::isRunning() const
{
    return job_->running();
}

const std::optional<core::TuneResult>& TuneWindow::result() const
{
    return job_->result();
}

bool TuneWindow::runTuning()
{
    if (job_->running()) return false;
    QString error;
    auto setup = form_->setup(&error);
    if (setup)
        if (auto why = core::validate(*setup)) error = QString::fromStdString(*why);
    if (setup && error.isEmpty()) {
        // The search box now, so a bad range is refused before the thread starts.
        core::Scenario lone = setup->base;
        lone.lanes.clear();
        std::vector<std::size_t> lanes;
        for (const std::size_t l : core::tunedLanes(*setup)) {
            lanes.push_back(lone.lanes.size());
            lone.lanes.push_back(setup->base.lanes[l]);
        }
        auto space = core::TuneSpace::make(lone, lanes, setup->free);
        if (auto* why = std::get_if<std::string>(&space))
            error = QString::fromStdString(*why);
        else
            parameters_ = std::get<core::TuneSpace>(space).parameterNames();
    }
    if (!error.isEmpty()) {
        showMessage(tr("Cannot tune: %1").arg(error), true);
        return false;
    }
    running_ = *setup;
    live_.clear();
    chosen_.reset();
    point_->clear();
    convergence_->clear();
    const bool multi = running_.algorithm == core::TuneAlgorithm::Nsga2;
    pareto_->clear(objectiveTitle(running_.cost.terms[0]),
                   multi ? objectiveTitle(running_.cost.terms[1]) : tr("objective 2"));
    pareto_->setEnabled(multi);
    convergence_->setTitle(multi ? tr("Best sum of the objectives so far") : tr("Best cost so far"));
    progress_->setRange(0, static_cast<int>(running_.budget));
    progress_->setValue(0);
    progress_->setFormat(tr("0 / %1 evaluations").arg(running_.budget));
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    apply_->setEnabled(false);
    showMessage(tr("Tuning %1 with %2…").arg(tunedNames(running_), form_->algorithmBox()->currentText()));
    job_->start(running_);
    return true;
}

void TuneWindow::cancel()
{
    if (job_->running()) job_->cancel();
}

void TuneWindow::onFinished(bool cancelled, const QString& error)
{
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    const auto& r = job_->result();
    if (!r) {
        showMessage(error.isEmpty() ? tr("The tuning stopped before any evaluation finished.") : error, true);
        emit tuningFinished(true);
        return;
    }
    choose(r->best);
    showMessage(cancelled ? tr("Cancelled after %1 evaluations: the best so far is shown.").arg(r->evaluations.size())
                          : tr("Done: %1 evaluations (population %2, %3 generations).")
                                .arg(r->evaluations.size())
                                .arg(r->population)
                                .arg(r->generations));
    emit tuningFinished(cancelled);
}

const std::vector<core::TuneEvaluation>& TuneWindow::evaluations() const
{
    return job_->result() ? job_->result()->evaluations : live_;
}

void TuneWindow::choose(std::size_t index)
{
    const std::vector<core::TuneEvaluation>& all = evaluations();
    if (index >= all.size()) return;
    chosen_ = index;
    if (running_.algorithm == core::TuneAlgorithm::Nsga2) pareto_->setSelected(index);
    // While the tuning runs the front is the plot's (of what has been evaluated); at the end, the result's.
    const auto& r = job_->result();
    const std::vector<std::size_t>& front = r ? r->pareto : pareto_->front();
    QString what;
    if (r && index == r->best) what = tr("the best cost");
    const auto at = std::find(front.begin(), front.end(), index);
    if (at != front.end()) {
        what = tr("Pareto point %1 of %2").arg(at - front.begin() + 1).arg(front.size()) +
               (r && index == r->best ? tr(", lowest weighted sum") : QString());
        if (!r) what += tr(", so far");
    }
    if (what.isEmpty()) what = tr("chosen");
    point_->show(parameters_, all[index], running_, what);
    apply_->setEnabled(true);
}

bool TuneWindow::apply()
{
    const std::vector<core::TuneEvaluation>& all = evaluations();
    if (!chosen_ || *chosen_ >= all.size() || !host_.scenario || !host_.apply) return false;
    const core::TuneEvaluation& e = all[*chosen_];
    core::Scenario target = host_.scenario();
    // Every tuned lane in one edit: each takes the values its controller reads (both controllers:
    // the shared surfaces in both lanes, eta in HRSMC's, the fuzzy block in HRFSMC's).
    for (const std::size_t tuned : core::tunedLanes(running_)) {
        const std::string controller = running_.base.lanes[tuned].controller;
        const auto lane = core::findLane(target, controller);
        if (!lane) {
            showMessage(tr("The lab has no %1 lane any more.").arg(QString::fromStdString(controller).toUpper()), true);
            return false;
        }
        std::vector<std::pair<std::string, double>> values;
        for (std::size_t i = 0; i < parameters_.size() && i < e.values.size(); ++i)
            if (core::controllerReads(controller, parameters_[i])) values.emplace_back(parameters_[i], e.values[i]);
        if (auto why = core::setParameters(target.lanes[*lane].params, values)) {
            showMessage(tr("Cannot apply: %1").arg(QString::fromStdString(*why)), true);
            return false;
        }
    }
    const QString controller = tunedNames(running_);
    QString error;
    const QString text = tr("%1: tuned gains (evaluation %2)").arg(controller).arg(e.index + 1);
    if (!host_.apply(target, text, &error)) {
        showMessage(tr("The lab refused the gains: %1").arg(error), true);
        return false;
    }
    showMessage(tr("Applied evaluation %1 to the lab's %2 (Undo takes it back).")
                    .arg(e.index + 1)
                    .arg(running_.sharedLane ? tr("%1 lanes").arg(controller) : tr("%1 lane").arg(controller)));
    return true;
}

void TuneWindow::showMessage(const QString& text, bool error)
{
    message_->setText(text);
    message_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

void TuneWindow::followFont()
{
    // QwtPlot gives its scales and title fixed fonts, which an application font change (the lab's
    // presentation mode) would not reach: they follow the window's.
    const QFont base = font();
    QFont title = base;
    title.setBold(true);
    for (QwtPlot* p : findChildren<QwtPlot*>()) {
        for (int a = 0; a < QwtAxis::AxisPositions; ++a)
            if (QwtScaleWidget* w = p->axisWidget(a)) w->setFont(base);
        p->titleLabel()->setFont(title);
        if (QwtAbstractLegend* legend = p->legend()) legend->setFont(base);
    }
}

void TuneWindow::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::FontChange) followFont();
    QWidget::changeEvent(event);
}

void TuneWindow::closeEvent(QCloseEvent* event)
{
    // Closing stops the tuning: nobody would see its result.
    if (job_->running()) job_->cancel();
    event->accept();
}

}  // namespace hsmc::ui
