// SPDX-License-Identifier: MIT
// ParameterPanel, the baseline controllers' part: a group of sliders for each baseline a lane
// holds (LQR's weights, SMC's surface weights and gains, super-twisting's gains), and which
// lane's value a control shows when an edit goes to both lanes. The names are core's
// (core::parameterNames), so the edits travel like every other parameter's.
#include "ParameterPanel.h"

#include "ParameterSlider.h"

#include "io/TextFormat.h"

#include <QGridLayout>
#include <QGroupBox>
#include <QVBoxLayout>

namespace hsmc::ui {

namespace {
QGroupBox* baselineGroup(const QString& title, QWidget* parent)
{
    auto* box = new QGroupBox(title, parent);
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(6, 4, 6, 4);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(3);
    grid->setColumnStretch(1, 1);
    return box;
}
}  // namespace

const core::ControllerParams& ParameterPanel::shown() const
{
    return target() == Target::Hrfsmc ? applied_[1] : applied_[0];
}

const core::ControllerParams& ParameterPanel::shownFor(const QString& key) const
{
    // Both: a parameter only the second lane's controller reads (HRFSMC's fuzzy gains, a
    // baseline's gains) comes from that lane, the rest from the first.
    if (target() != Target::Both) return shown();
    const std::string name = key.toStdString();
    const bool second = core::controllerReads(controllers_[1], name) && !core::controllerReads(controllers_[0], name);
    return second ? applied_[1] : applied_[0];
}

void ParameterPanel::addBaselineGroups(QVBoxLayout* v)
{
    const int n = applied_[0].n;
    auto holds = [this](const char* id) { return controllers_[0] == id || controllers_[1] == id; };
    if (holds("lqr")) {
        auto* box = baselineGroup(tr("LQR weights"), body_);
        for (int j = 0; j < 2 * n; ++j) {
            const QString qj = QStringLiteral("q") + io::subscript(j + 1);
            addSlider(box, QStringLiteral("lqr_q%1").arg(j + 1), qj, QString(), 0.0, 1000.0, 3, false,
                      tr("LQR's weight on state x%1 in the cost ∫ xᵀQx + R u² dt (Q = diag(q₁ … q₂ₙ), ≥ 0). "
                         "Larger: that state settles faster, with more input. The gain is recomputed at once; "
                         "weights without a stabilising gain are refused.")
                          .arg(io::subscript(j + 1)));
        }
        addSlider(box, QStringLiteral("lqr_r"), QStringLiteral("R"), QString(), 1e-3, 1000.0, 3, true,
                  tr("LQR's weight on the input u (> 0). Larger: gentler input, slower settling."));
        v->addWidget(box);
    }
    if (holds("smc")) {
        auto* box = baselineGroup(tr("SMC surface and boundary layer"), body_);
        for (int i = 1; i < n; ++i)
            addSlider(box, QStringLiteral("smc_a%1").arg(i + 1), QStringLiteral("a") + io::subscript(i + 1), QString(),
                      0.01, 20.0, 3, true,
                      tr("Weight of s%1 in SMC's one surface s = Σ aᵢ sᵢ (a₁ = 1; non-zero). The default is "
                         "the hierarchy's αᵢ/α₁, the same surface as Sₙ, scaled.")
                          .arg(io::subscript(i + 1)));
        addSlider(box, QStringLiteral("smc_k"), QStringLiteral("K"), QString(), 0.0, 30.0, 3, false,
                  tr("SMC's switching gain (≥ 0): s′ = −K·sat(s/φ). Outside the layer a relay of size K."));
        addSlider(box, QStringLiteral("smc_phi"), QStringLiteral("φ"), QString(), 1e-4, 10.0, 4, true,
                  tr("SMC's boundary-layer width (> 0): inside |s| < φ the switching is linear, K·s/φ, which "
                     "removes the chattering at the price of a band of width about φ around s = 0."));
        v->addWidget(box);
    }
    if (holds("super-twisting")) {
        auto* box = baselineGroup(tr("Super-twisting gains"), body_);
        addSlider(box, QStringLiteral("st_k1"), QStringLiteral("k₁"), QString(), 0.0, 30.0, 3, false,
                  tr("Super-twisting's proportional gain (≥ 0) on |Sₙ|^½·sgn(Sₙ). Levant's choice for a "
                     "mismatch rate bound L: k₁ = 1.5·√L."));
        addSlider(box, QStringLiteral("st_k2"), QStringLiteral("k₂"), QString(), 0.0, 100.0, 3, false,
                  tr("Super-twisting's integral gain (≥ 0): v′ = k₂·sgn(Sₙ), and v enters u. Levant's "
                     "choice: k₂ = 1.1·L. The integral restarts at 0 at every reset."));
        v->addWidget(box);
    }
}

}  // namespace hsmc::ui
