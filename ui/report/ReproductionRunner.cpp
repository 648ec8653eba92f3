// SPDX-License-Identifier: MIT
#include "ReproductionRunner.h"

#include "PaperFigures.h"
#include "Preset.h"
#include "ReproductionReport.h"
#include "SafeFile.h"
#include "TraceWriter.h"

#include <QDir>
#include <QFileInfo>
#include <QTimer>

namespace hsmc::report {

ReproductionRunner::ReproductionRunner(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<ReproductionResult>();
    // The worker's steps are collected on a timer, as the lab drains its sample ring: the hand-over
    // is a std::mutex and an atomic (which ThreadSanitizer sees), not a queued call per step.
    drainTimer_.setInterval(kDrainIntervalMs);
    connect(&drainTimer_, &QTimer::timeout, this, &ReproductionRunner::drainWorker);
}

ReproductionRunner::~ReproductionRunner()
{
    cancel_ = true;
    if (worker_.joinable()) worker_.join();
}

bool ReproductionRunner::start(const ReproduceOptions& options)
{
    if (running_) return false;
    running_ = true;
    cancel_ = false;
    options_ = options;
    result_ = {};
    result_.outDir = options.outDir;
    runs_.clear();
    workerFiles_.clear();
    workerError_.clear();
    steps_.clear();  // no worker runs now: the queue is ours
    done_ = total_ = 0;
    figureSetting_ = figureIndex_ = 0;
    // Even a refusal is reported from the event loop, never from inside start().
    QTimer::singleShot(0, this, &ReproductionRunner::prepare);
    return true;
}

void ReproductionRunner::cancel()
{
    if (running_) cancel_ = true;
}

void ReproductionRunner::prepare()
{
    if (cancel_) return finish(ReproductionResult::Status::Cancelled);
    if (auto why = checkOptions(options_)) return fail(ReproductionResult::Failure::BadOptions, *why);
    expanded_ = expandPlan(options_);
    plan_ = std::make_unique<ReproductionPlan>(expanded_.settings);

    // The output folders first: an unwritable one fails before minutes of work.
    const QDir out(options_.outDir);
    QStringList dirs{out.path()};
    for (const auto& s : plan_->settings())
        if (s.outputs) dirs << out.filePath(s.id);
    for (const QString& dir : dirs) {
        if (!QDir().mkpath(dir) || !QFileInfo(dir).isDir())
            return fail(ReproductionResult::Failure::Io,
                        QString("cannot create the output folder %1 (is a parent a file, or not writable?)")
                            .arg(QDir::toNativeSeparators(dir)));
        if (!QFileInfo(dir).isWritable())
            return fail(ReproductionResult::Failure::Io,
                        QString("the output folder %1 is not writable").arg(QDir::toNativeSeparators(dir)));
    }

    // The cases, from the built-in presets.
    runs_.resize(plan_->caseCount());
    int traces = 0;
    for (std::size_t i = 0; i < plan_->caseCount(); ++i) {
        const ReproductionCase c = plan_->caseAt(i);
        const QString path = plan_->presetPath(c);
        auto loaded = io::loadPreset(path);
        if (!loaded.ok())
            return fail(ReproductionResult::Failure::Io,
                        QString("the built-in preset %1 cannot be read: %2").arg(path, loaded.error));
        runs_[i].scenario = plan_->scenario(c, *loaded.scenario, options_.durationScale);
        runs_[i].keepTrace = plan_->settings()[c.setting].outputs;  // a metrics-only setting keeps no samples
        if (const auto why = core::validate(runs_[i].scenario))
            return fail(ReproductionResult::Failure::BadOptions,
                        QString("setting '%1': %2").arg(plan_->settings()[c.setting].id, QString::fromStdString(*why)));
        if (plan_->settings()[c.setting].outputs) ++traces;
    }
    int figures = 0;
    for (const auto& s : plan_->settings())
        if (s.outputs) figures += static_cast<int>(PaperFigures::all().size());
    total_ = static_cast<int>(runs_.size()) + traces + figures + 2;  // + claims.json, the report
    workerFinished_ = false;
    worker_ = std::thread([this] { work(); });
    drainTimer_.start();
}

void ReproductionRunner::work()
{
    // Worker thread: touches only runs_, workerFiles_, workerError_, the step queue (under its
    // mutex) and the atomics until drainWorker() has seen workerFinished_ and joined it.
    auto post = [this](int done, const QString& what) {
        const std::lock_guard lock(stepsMutex_);
        steps_.push_back({done, what});
    };
    CaseRunOptions o;
    o.threads = options_.threads;
    o.cancel = &cancel_;
    o.progress = [&](std::size_t done, std::size_t, std::size_t index) {
        post(static_cast<int>(done), "simulated " + plan_->caseTitle(plan_->caseAt(index)));
    };
    runCases(runs_, o);
    int done = static_cast<int>(runs_.size());
    const TraceWriter traces(options_.outDir);
    for (std::size_t i = 0; i < runs_.size() && !cancel_; ++i) {
        const ReproductionCase c = plan_->caseAt(i);
        if (!plan_->settings()[c.setting].outputs) continue;
        const QString rel = plan_->tracePath(c);
        if (!traces.write(runs_[i], rel, plan_->caseTitle(c), &workerError_)) break;
        workerFiles_ << rel;
        post(++done, "wrote " + rel);
    }
    workerFinished_.store(true, std::memory_order_release);
}

void ReproductionRunner::drainWorker()
{
    // Read the flag before taking the steps: every step posted before it was set is then taken.
    const bool finished = workerFinished_.load(std::memory_order_acquire);
    std::vector<Step> steps;
    {
        const std::lock_guard lock(stepsMutex_);
        steps.swap(steps_);
    }
    for (const Step& s : steps) emit progress(s.done, total_, s.what);
    if (!finished) return;
    drainTimer_.stop();
    worker_.join();
    simulationsDone();
}

void ReproductionRunner::simulationsDone()
{
    result_.files = workerFiles_;
    done_ = static_cast<int>(runs_.size()) + static_cast<int>(workerFiles_.size());
    if (!workerError_.isEmpty()) return fail(ReproductionResult::Failure::Io, workerError_);
    if (cancel_) return finish(ReproductionResult::Status::Cancelled);
    for (std::size_t i = 0; i < runs_.size(); ++i)
        if (!runs_[i].stopped.empty())
            result_.warnings << QString("%1: the run stopped early: %2")
                                    .arg(plan_->caseTitle(plan_->caseAt(i)), QString::fromStdString(runs_[i].stopped));
    QTimer::singleShot(0, this, &ReproductionRunner::nextFigure);  // each figure in a turn of its own
}

void ReproductionRunner::nextFigure()
{
    if (cancel_) return finish(ReproductionResult::Status::Cancelled);
    const auto figures = PaperFigures::all();
    while (figureSetting_ < plan_->settings().size() && !plan_->settings()[figureSetting_].outputs) ++figureSetting_;
    if (figureSetting_ >= plan_->settings().size()) return writeReport();

    const ReproductionSetting& setting = plan_->settings()[figureSetting_];
    const PaperFigure& f = figures[figureIndex_];
    const FigureSpec spec =
        PaperFigures::spec(f, setting, runs_[plan_->caseIndex(figureSetting_, f.plant, 0)],
                           runs_[plan_->caseIndex(figureSetting_, f.plant, 1)], options_.durationScale);
    const QString base = QString("%1/%2").arg(setting.id, PaperFigures::baseName(f));
    const QByteArray png = renderFigurePng(spec, options_.figureSize);
    if (png.isEmpty()) return fail(ReproductionResult::Failure::Io, "cannot render " + base + ".png");
    if (!writeFile(base + ".png", png)) return;
    if (options_.svg && !writeFile(base + ".svg", renderFigureSvg(spec, options_.figureSize))) return;
    step("drew " + base);

    if (++figureIndex_ == figures.size()) {
        figureIndex_ = 0;
        ++figureSetting_;
    }
    // The next figure on the next turn of the event loop: input and repaints are handled between.
    QTimer::singleShot(0, this, &ReproductionRunner::nextFigure);
}

void ReproductionRunner::writeReport()
{
    auto metricsOf = [&](std::size_t index, std::string_view controllerId) {
        const CaseRun& r = runs_[index];
        const auto lane = core::findLane(r.scenario, controllerId);
        return lane && *lane < r.metrics.size() ? r.metrics[*lane] : core::Metrics{};
    };
    auto settingMetrics = [&](std::size_t si) {
        auto caseOf = [&](std::size_t plant) {
            CaseMetrics c;
            c.hrsmc = metricsOf(plan_->caseIndex(si, plant, 0), "hrsmc");
            c.hrfsmcK1Small = metricsOf(plan_->caseIndex(si, plant, 0), "hrfsmc");
            c.hrfsmcK1Large = metricsOf(plan_->caseIndex(si, plant, 1), "hrfsmc");
            return c;
        };
        SettingMetrics m;
        m.pendubot = caseOf(0);
        m.cartDoublePendulum = caseOf(1);
        return m;
    };
    auto seedOf = [&](std::size_t si) { return runs_[plan_->caseIndex(si, 0, 0)].scenario.sim.seed; };
    for (std::size_t si = 0; si < options_.settings.size(); ++si) {
        SettingOutcome o;
        o.id = plan_->settings()[si].id;
        o.metrics = settingMetrics(si);
        o.verdicts = judgeClaims(o.metrics);
        result_.settings.push_back(std::move(o));
    }
    ClaimJudgementInput in;
    for (std::size_t si = 0; si < options_.settings.size(); ++si) {
        in.settings << plan_->settings()[si].id;
        std::vector<std::uint64_t> seeds;
        std::vector<SettingMetrics> ms;
        for (const std::size_t j : expanded_.judged[si]) {
            seeds.push_back(seedOf(j));
            ms.push_back(settingMetrics(j));
        }
        in.seeds.push_back(std::move(seeds));
        in.metrics.push_back(std::move(ms));
    }
    for (const auto& point : expanded_.grid) {
        std::vector<SettingMetrics> ms;
        in.gridSeeds.clear();
        for (const std::size_t j : point) {
            in.gridSeeds.push_back(seedOf(j));
            ms.push_back(settingMetrics(j));
        }
        in.grid.push_back(std::move(ms));
    }
    result_.claims = judgeAll(in);
    if (!writeFile(QStringLiteral("claims.json"), result_.claims.toJson())) return;
    step(QStringLiteral("wrote claims.json"));

    const ReproductionPlan shown(options_.settings);
    const ReportDocument doc =
        ReproductionReport::build(options_, shown, std::span<const CaseRun>(runs_).first(shown.caseCount()),
                                  result_.settings, result_.claims, in.gridSeeds, result_.files, result_.warnings);
    if (!writeFile(QStringLiteral("report.md"), doc.toMarkdown().toUtf8())) return;
    if (!writeFile(QStringLiteral("report.html"), doc.toHtml().toUtf8())) return;
    step(QStringLiteral("wrote the report"));
    const QDir out(options_.outDir);
    result_.claimsPath = out.filePath(QStringLiteral("claims.json"));
    result_.reportPath = out.filePath(QStringLiteral("report.md"));
    result_.htmlReportPath = out.filePath(QStringLiteral("report.html"));
    finish(ReproductionResult::Status::Succeeded);
}

bool ReproductionRunner::writeFile(const QString& relPath, const QByteArray& bytes)
{
    QString why;
    const QString path = QDir(options_.outDir).filePath(relPath);
    if (!io::writeFileAtomically(path, bytes, &why)) {
        fail(ReproductionResult::Failure::Io, why.isEmpty() ? "cannot write " + path : why);
        return false;
    }
    result_.files << relPath;
    return true;
}

void ReproductionRunner::step(const QString& what)
{
    emit progress(++done_, total_, what);
}

void ReproductionRunner::fail(ReproductionResult::Failure failure, const QString& message)
{
    result_.failure = failure;
    finish(ReproductionResult::Status::Failed, message);
}

void ReproductionRunner::finish(ReproductionResult::Status status, const QString& message)
{
    drainTimer_.stop();
    if (worker_.joinable()) worker_.join();  // a refusal before the worker started has none
    result_.status = status;
    result_.message = message;
    if (status == ReproductionResult::Status::Cancelled)
        result_.message =
            result_.files.isEmpty()
                ? QStringLiteral("The reproduction was cancelled before it wrote any file.")
                : QString("The reproduction was cancelled; %1 holds the %2 files written before that (no report).")
                      .arg(QDir::toNativeSeparators(options_.outDir))
                      .arg(result_.files.size());
    if (status != ReproductionResult::Status::Succeeded) {
        result_.settings.clear();
        result_.claims = {};
    }
    running_ = false;
    const ReproductionResult result = result_;  // a slot may start the next run
    emit finished(result);
}

}  // namespace hsmc::report
