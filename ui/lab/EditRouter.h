// SPDX-License-Identifier: MIT
#pragma once
// EditRouter: where the lab's edits go. The parameter panel and the fuzzy editor say what the
// user changed; the router hands it to the SimulationBridge (which validates it and sends it to
// the simulation thread) and says how it went: accepted(), or refused() with the reason — the
// panel then shows the values the simulation holds again.
//
// Every accepted edit is also announced as changed(before, key, text) — the scenario before it,
// for the undo history (EditHistory) — and applyTunables() is the same route run backwards: it
// sends, through the edit slots, whatever differs between the bridge's scenario and another one,
// so an undo is an edit like any other (checked, applied from the current time on, marked).
//
// It holds no widget, so a test drives it with a bridge alone. GUI thread only.
#include "bridge/SimulationBridge.h"

#include <QObject>
#include <QString>

namespace hsmc::ui {

class EditRouter : public QObject {
    Q_OBJECT
public:
    explicit EditRouter(SimulationBridge* bridge, QObject* parent = nullptr);

    /// The lane whose controller the fuzzy block belongs to (HRFSMC's: lane 1).
    static constexpr int kFuzzyLane = 1;

public slots:
    /// A named controller parameter ("c1", "k", "k1", …) of one or both controllers.
    void editParameter(hsmc::ui::Target target, const QString& name, double value);
    void editMismatch(hsmc::ui::Target target, hsmc::core::MismatchTerm term);
    /// Ts, the disturbance and its seed (the other settings of config as they are).
    void editSimulation(const hsmc::core::SimulationConfig& config);
    /// The true plant both lanes meet; key names the setting edited (edits of one key merge, e.g.
    /// a slider drag), text says it for people ("m1 error = +10 %").
    void editTruePlant(const hsmc::core::TruePlant& truth, const QString& key, const QString& text);
    /// The fuzzy block of HRFSMC (HRSMC's constant eta does not read it).
    void editFuzzy(const hsmc::core::FuzzyParams& fuzzy);
    /// Sends what differs between the bridge's scenario and target: per lane every named
    /// parameter, the fuzzy block and the mismatch term, then the simulation settings and the true
    /// plant. The plant
    /// must be the same (same n). False when any part was refused (refused() said why).
    bool applyTunables(const hsmc::core::Scenario& target);

signals:
    /// The bridge took the edit; the simulation applies it at its next step boundary.
    void accepted();
    /// The bridge refused the edit (message names the field); nothing was sent.
    void refused(const QString& message);
    /// The sample period changed (s): the plots resize their rings.
    void samplePeriodChanged(double ts);
    /// An edit was accepted: before is the scenario as it was, key names what was edited (the
    /// parameter and the target, e.g. "k@0" for both lanes; edits of the same key may merge) and
    /// text says it for people ("k = 3.9", "HRSMC: k = 3.9").
    void changed(const hsmc::core::Scenario& before, const QString& key, const QString& text);

private:
    [[nodiscard]] QString describe(Target target, const QString& what) const;

    SimulationBridge* bridge_;
};

}  // namespace hsmc::ui
