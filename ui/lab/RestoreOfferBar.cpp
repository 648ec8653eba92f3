// SPDX-License-Identifier: MIT
#include "RestoreOfferBar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace hsmc::ui {

RestoreOfferBar::RestoreOfferBar(QWidget* over)
    : PlotOverlayBar(over, QStringLiteral("restoreOfferBar"), {"#fff4d6", "#b07a00", "#4a3300"})
{
    auto* h = new QHBoxLayout(this);
    h->setContentsMargins(8, 4, 6, 4);
    label_ = new QLabel(this);
    label_->setObjectName(QStringLiteral("restoreOfferText"));
    label_->setWordWrap(true);
    label_->setTextFormat(Qt::PlainText);
    h->addWidget(label_, 1);
    restore_ = new QPushButton(tr("Restore"), this);
    restore_->setObjectName(QStringLiteral("restoreAutosave"));
    restore_->setToolTip(tr("Load the autosaved scenario in place of this one; its edits count as unsaved"));
    discard_ = new QPushButton(tr("Discard"), this);
    discard_->setObjectName(QStringLiteral("discardAutosave"));
    discard_->setToolTip(tr("Delete the autosave; the scenario shown now stays"));
    h->addWidget(restore_);
    h->addWidget(discard_);
    // Clicking must not take the keyboard from the lab's shortcuts (R, Space).
    restore_->setFocusPolicy(Qt::NoFocus);
    discard_->setFocusPolicy(Qt::NoFocus);
    connect(restore_, &QPushButton::clicked, this, [this] {
        hide();
        emit restoreRequested();
    });
    connect(discard_, &QPushButton::clicked, this, [this] {
        hide();
        emit discardRequested();
    });
}

void RestoreOfferBar::offer(const QString& when, const QString& what)
{
    label_->setText(tr("HSMC Lab did not exit cleanly last time. An autosave of unsaved edits (%1, written %2) "
                       "can be restored; the run goes on meanwhile.")
                        .arg(what, when));
    place();
    show();
    raise();
}

QString RestoreOfferBar::text() const
{
    return label_->text();
}

void RestoreOfferBar::place()
{
    placeIn(over_->rect(), Qt::AlignBottom, 240);  // the failure banner uses the top
}

}  // namespace hsmc::ui
