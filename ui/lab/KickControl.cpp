// SPDX-License-Identifier: MIT
#include "KickControl.h"

#include "widgets/KickDrag.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QMenu>
#include <QToolButton>
#include <QWidgetAction>

namespace hsmc::ui {

namespace {
constexpr double kDefaultDurationMs = 50.0;

QString jointName(const core::Plant& plant, int j)
{
    const QString key = QString::fromUtf8(plant.jointKey(j).data(), static_cast<qsizetype>(plant.jointKey(j).size()));
    if (key.startsWith(QStringLiteral("joint"))) return QObject::tr("Joint %1 (torque)").arg(key.mid(5));
    return QObject::tr("The %1 (force)").arg(key);
}
}  // namespace

KickControl::KickControl(QAction* kick, QWidget* parent) : QObject(parent)
{
    auto* panel = new QWidget;
    panel->setObjectName(QStringLiteral("kickSettings"));
    auto* form = new QFormLayout(panel);
    joint_ = new QComboBox(panel);
    joint_->setObjectName(QStringLiteral("kickJoint"));
    joint_->setToolTip(tr("Where the push acts: a torque on a joint, or a force on the cart"));
    size_ = new QDoubleSpinBox(panel);
    size_->setObjectName(QStringLiteral("kickSize"));
    size_->setRange(-1000.0, 1000.0);
    size_->setDecimals(3);
    size_->setToolTip(tr("The torque (N·m) or force (N) of the push; the sign is its direction"));
    durationMs_ = new QDoubleSpinBox(panel);
    durationMs_->setObjectName(QStringLiteral("kickDuration"));
    durationMs_->setRange(1.0, 10000.0);
    durationMs_->setDecimals(0);
    durationMs_->setSuffix(tr(" ms"));
    durationMs_->setValue(kDefaultDurationMs);
    durationMs_->setToolTip(tr("How long the push lasts (whole samples of Ts)"));
    form->addRow(tr("Kick"), joint_);
    form->addRow(tr("Size"), size_);
    form->addRow(tr("Duration"), durationMs_);
    connect(joint_, &QComboBox::activated, this, [this] { jointChosen(); });

    auto* menu = new QMenu(parent);
    auto* holder = new QWidgetAction(menu);
    holder->setDefaultWidget(panel);
    menu->addAction(holder);
    button_ = new QToolButton(parent);
    button_->setObjectName(QStringLiteral("kickButton"));
    button_->setDefaultAction(kick);
    button_->setMenu(menu);
    button_->setPopupMode(QToolButton::MenuButtonPopup);
    button_->setToolButtonStyle(Qt::ToolButtonTextOnly);

    connect(kick, &QAction::triggered, this, [this] { emit kickRequested(joint(), size(), duration()); });
    drag_ = new KickDrag(this);
    connect(drag_, &KickDrag::kickDragged, this, [this](int j, double s) { emit kickRequested(j, s, duration()); });
}

void KickControl::watch(PlantView* view)
{
    drag_->watch(view);
}

void KickControl::setPlant(const std::shared_ptr<const core::Plant>& plant)
{
    plant_ = plant;
    joint_->clear();
    if (!plant_) return;
    for (int j = 0; j < plant_->subsystems(); ++j) joint_->addItem(jointName(*plant_, j), j);
    // The Pendubot: its free joint 2, where a push shows the coupling best; a cart: the cart.
    int preferred = plant_->subsystems() - 1;
    for (int j = 0; j < plant_->subsystems(); ++j)
        if (plant_->jointKey(j) == "cart") preferred = j;
    setJoint(preferred);
    setDuration(kDefaultDurationMs / 1000.0);
}

int KickControl::joint() const
{
    return joint_->currentData().toInt();
}

double KickControl::size() const
{
    return size_->value();
}

double KickControl::duration() const
{
    return durationMs_->value() / 1000.0;
}

void KickControl::setJoint(int joint)
{
    const int row = joint_->findData(joint);
    if (row < 0) return;
    joint_->setCurrentIndex(row);
    jointChosen();
}

void KickControl::setSize(double size)
{
    size_->setValue(size);
}

void KickControl::setDuration(double seconds)
{
    durationMs_->setValue(seconds * 1000.0);
}

void KickControl::jointChosen()
{
    if (!plant_) return;
    const int j = joint();
    size_->setSuffix(plant_->stateUnit(2 * j) == "m" ? tr(" N") : tr(" N·m"));
    size_->setValue(referenceKick(*plant_, j));
}

}  // namespace hsmc::ui
