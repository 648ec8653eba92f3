// SPDX-License-Identifier: MIT
#include "TruePlantOptions.h"

#include "QtText.h"

#include "OptionValues.h"

#include "io/ParseList.h"
#include "plants/Plant.h"
#include "sim/TruePlant.h"

#include <QStringList>

#include <set>
#include <string>
#include <string_view>

namespace hsmc::app {

namespace {
using io::qs;
}  // namespace

// --plant-error m1=+20%,l1=-5%: relative errors of the true plant's parameters, in percent.
bool applyPlantErrors(core::Scenario& s, const QString& text, QString& error)
{
    const auto plant = core::makePlant(s.plant, s.plantParams);
    std::set<std::string> seen;
    for (const QString& item : text.split(',')) {
        const auto eq = item.indexOf('=');
        if (eq <= 0 || !item.endsWith('%')) {
            error = "--plant-error: '" + item + "' is not NAME=±P% (e.g. m1=+20%)";
            return false;
        }
        const std::string name = item.left(eq).toStdString();
        QString value = item.mid(eq + 1);
        value.chop(1);  // the '%'
        double sign = 1.0;
        if (value.startsWith('+') || value.startsWith('-')) {
            sign = value.startsWith('-') ? -1.0 : 1.0;
            value = value.mid(1);
        }
        const auto magnitude = OptionValues::number(value);
        if (!magnitude || *magnitude < 0.0) {
            error = "--plant-error: the error of " + qs(name) + " '" + item.mid(eq + 1) +
                    "' is not a percentage (e.g. +20% or -5%)";
            return false;
        }
        if (!seen.insert(name).second) {
            error = "--plant-error: '" + qs(name) + "' is given twice; give each parameter once";
            return false;
        }
        s.truePlant.error[name] = sign * *magnitude / 100.0;
    }
    try {
        (void)core::makeTruePlant(plant, s.truePlant);  // validates, and checks the true plant is a plant
    } catch (const std::invalid_argument& e) {
        error = "--plant-error: " + QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

// --friction joint1_viscous=0.001,cart_coulomb=0.5,v_s=0.02
bool applyFriction(core::Scenario& s, const QString& text, QString& error)
{
    const auto plant = core::makePlant(s.plant, s.plantParams);
    std::string why;
    const auto assignments = core::parseAssignments(text.toStdString(), why);
    if (!assignments) {
        error = "--friction: " + qs(why);
        return false;
    }
    QStringList known;
    for (int i = 0; i < plant->subsystems(); ++i) {
        const QString key = qs(plant->jointKey(i));
        known << key + "_viscous" << key + "_coulomb";
    }
    known << "v_s";
    std::set<std::string> seen;
    for (const auto& [name, value] : *assignments) {
        if (!seen.insert(name).second) {
            error = "--friction: '" + qs(name) + "' is given twice; give each once";
            return false;
        }
        bool found = false;
        if (name == "v_s") {
            s.truePlant.friction.smoothing = value;
            found = true;
        }
        for (int i = 0; i < plant->subsystems() && !found; ++i) {
            const std::string key(plant->jointKey(i));
            if (name == key + "_viscous") {
                s.truePlant.friction.viscous[i] = value;
                found = true;
            } else if (name == key + "_coulomb") {
                s.truePlant.friction.coulomb[i] = value;
                found = true;
            }
        }
        if (!found) {
            error = "--friction: unknown name '" + qs(name) + "' for the " + qs(plant->displayName()) +
                    " (known: " + known.join(", ") + ")";
            return false;
        }
    }
    if (auto refused = core::validate(s.truePlant, *plant)) {
        error = "--friction: " + qs(*refused);
        return false;
    }
    return true;
}

}  // namespace hsmc::app
