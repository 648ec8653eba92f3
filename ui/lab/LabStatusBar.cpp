// SPDX-License-Identifier: MIT
#include "LabStatusBar.h"

#include "RunRecorder.h"

#include <QLabel>
#include <QToolButton>

namespace hsmc::ui {

LabStatusBar::LabStatusBar(QWidget* parent) : QStatusBar(parent)
{
    auto mk = [this](const QString& name, const QString& tip) {
        auto* l = new QLabel(this);
        l->setObjectName(name);
        l->setToolTip(tip);
        l->setMinimumWidth(90);
        l->setAlignment(Qt::AlignCenter);
        addPermanentWidget(l);
        return l;
    };
    follow_ = new QToolButton(this);
    follow_->setObjectName(QStringLiteral("followButton"));
    follow_->setText(tr("⏸ View held — follow the run (Z)"));
    follow_->setToolTip(
        tr("A zoom or pan holds the plots' time axis; click (or press Z) to follow the newest "
           "samples again"));
    follow_->setAutoRaise(true);
    follow_->setFocusPolicy(Qt::NoFocus);
    follow_->setStyleSheet(QStringLiteral("QToolButton { color: #8a5a00; font-weight: bold; }"));
    follow_->hide();
    addPermanentWidget(follow_);
    connect(follow_, &QToolButton::clicked, this, &LabStatusBar::followRequested);
    time_ = mk(QStringLiteral("simTimeLabel"), tr("Simulated time"));
    rtf_ = mk(QStringLiteral("rtfLabel"), tr("Measured real-time factor (simulated s per wall s) / requested rate"));
    dropped_ = mk(QStringLiteral("droppedLabel"), tr("Samples dropped because the GUI fell behind"));
    frame_ = mk(QStringLiteral("frameLabel"), tr("Mean time to drain and replot one frame"));
    record_ = mk(QStringLiteral("recordLabel"), RunRecorder::budgetText());
}

QString LabStatusBar::rateText(double r)
{
    if (r <= 0.0) return tr("As fast as possible");
    return QStringLiteral("%1×").arg(r, 0, 'g', 3);
}

void LabStatusBar::showStatus(const BridgeStatus& s, double frameMs)
{
    rtf_->setText(s.running ? tr("RTF %1× / %2").arg(s.realTimeFactor, 0, 'f', 2).arg(rateText(s.rate))
                            : tr("paused · %1").arg(rateText(s.rate)));
    dropped_->setText(tr("dropped %1").arg(s.dropped));
    dropped_->setStyleSheet(s.dropped > 0 ? QStringLiteral("color: #b00020;") : QString());
    frame_->setText(tr("frame %1 ms").arg(frameMs, 0, 'f', 1));
}

void LabStatusBar::showFollowing(bool following)
{
    if (follow_->isHidden() == following) return;
    follow_->setVisible(!following);
}

void LabStatusBar::showTime(double t)
{
    const QString text = tr("t = %1 s").arg(t, 0, 'f', 3);
    if (text != time_->text()) time_->setText(text);
}

void LabStatusBar::showRecording(const RunRecorder& recorder)
{
    if (!recorder.error().isEmpty()) {
        record_->setText(tr("recording stopped"));
        record_->setToolTip(recorder.error());
        record_->setStyleSheet(QStringLiteral("color: #b00020;"));
    } else if (recorder.rolled()) {
        record_->setText(tr("CSV: last %1 s").arg(recorder.lastTime() - recorder.firstTime(), 0, 'f', 0));
        record_->setStyleSheet(QStringLiteral("color: #b06000; font-weight: bold;"));
    } else {
        record_->setText(tr("rec %1 s").arg(recorder.lastTime(), 0, 'f', 1));
        record_->setStyleSheet(QString());
    }
}

}  // namespace hsmc::ui
