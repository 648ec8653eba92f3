// SPDX-License-Identifier: MIT
#include "LanePicker.h"

#include "widgets/LaneLabels.h"
#include "widgets/Palette.h"

#include <QComboBox>
#include <QFormLayout>
#include <QPainter>
#include <QPixmap>
#include <QSignalBlocker>

#include <utility>
#include <vector>

namespace hsmc::ui {

namespace {
// A swatch of the controller's colour: the same colour as its curves and its animation.
QIcon swatch(const core::ControllerKind& kind)
{
    QPixmap pm(14, 14);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(palette::laneColour(kind));
    p.drawRoundedRect(QRectF(1, 1, 12, 12), 3, 3);
    return QIcon(pm);
}
}  // namespace

LanePicker::LanePicker(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("lanePicker"));
    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    for (int lane = 0; lane < 2; ++lane) {
        auto* box = new QComboBox(this);
        box->setObjectName(QStringLiteral("laneController%1").arg(lane + 1));
        for (const core::ControllerKind& k : core::controllerKinds()) {
            box->addItem(swatch(k), laneName(k), QString::fromUtf8(k.id.data(), qsizetype(k.id.size())));
            box->setItemData(box->count() - 1, laneToolTip(k), Qt::ToolTipRole);
        }
        box->setToolTip(
            tr("The controller lane %1 runs. Changing it is one undoable edit: the run starts again from x₀, the "
               "parameters both controllers read are kept and the rest take the plant's defaults.")
                .arg(lane + 1));
        form->addRow(tr("Lane %1").arg(lane + 1), box);
        boxes_[lane] = box;
        connect(box, &QComboBox::activated, this,
                [this, lane, box](int i) { emit picked(lane, box->itemData(i).toString()); });
    }
}

void LanePicker::setScenario(const core::Scenario& s)
{
    for (int lane = 0; lane < 2; ++lane) {
        const QSignalBlocker b(boxes_[lane]);
        const int i =
            static_cast<std::size_t>(lane) < s.lanes.size()
                ? boxes_[lane]->findData(QString::fromStdString(s.lanes[static_cast<std::size_t>(lane)].controller))
                : -1;
        boxes_[lane]->setCurrentIndex(i);
    }
}

core::Lane LanePicker::switched(const core::Lane& lane, const std::string& controller,
                                const core::ControllerParams& defaults)
{
    core::Lane out = lane;
    out.controller = controller;
    std::vector<std::pair<std::string, double>> fresh;
    for (const std::string& name : core::parameterNames(lane.params.n))
        if (core::controllerReads(controller, name) && !core::controllerReads(lane.controller, name))
            if (const auto v = core::getParameter(defaults, name)) fresh.emplace_back(name, *v);
    // All at once (the fuzzy peaks are validated together); the defaults are a valid set.
    if (!fresh.empty()) (void)core::setParameters(out.params, fresh);
    return out;
}

}  // namespace hsmc::ui
