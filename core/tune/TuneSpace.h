// SPDX-License-Identifier: MIT
#pragma once
// What the tuner may move: the free controller parameters of one lane with bounds that respect
// the theory, encoded so that every point of the search box is a valid controller.
//   - c_i: 0 < lo, hi < c_i0 (Plant::slopeBounds; the default range stops just below it);
//   - lambda_1: kept on the base value's side of the singular weight (singularLambda1), with a
//     margin of 2 % of that weight, so |Σ alpha_i b_i(0)| stays away from 0;
//   - k, eta, dbar_i ≥ 0; k1, s_scale > 0; centres y_j ≥ 0;
//   - a single fuzzy peak p_j stays between its neighbours; "peaks" frees all seven at once,
//     encoded as p1 and six positive gaps, so they are ordered whatever the optimiser proposes.
// The optimiser sees the unit box [0, 1]^d (every algorithm then meets the same scaling); decode
// maps it onto the bounds.
#include "control/ControllerParams.h"
#include "sim/Scenario.h"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace hsmc::core {

/// A requested free parameter: its name and, optionally, its range (NaN = the default range).
struct FreeRequest {
    std::string name;
    std::optional<double> lo;
    std::optional<double> hi;
};

/// One decision variable: a controller parameter, or a gap of the "peaks" encoding.
struct TuneVariable {
    std::string name;  ///< "c1", …, or "p1", "gap1" … "gap6" for "peaks"
    double lo = 0.0;
    double hi = 1.0;
};

class TuneSpace {
public:
    /// The space of the lane `lane` of base; an error in words when a request is unknown, not read
    /// by the lane's controller, twice, or its range breaks the theory (nothing is clamped silently).
    static std::variant<TuneSpace, std::string> make(const Scenario& base, std::size_t lane,
                                                     const std::vector<FreeRequest>& free);
    /// The space of several lanes tuned together with shared surfaces (HRSMC and HRFSMC): a free
    /// parameter every lane's controller reads (c_i, lambda_i, k, dbar_i) is one variable that all of
    /// them take; one only some read (eta; k1, s_scale, the fuzzy peaks and centres) is theirs
    /// alone. A request no lane reads is refused. The shared parameters start from the first
    /// lane's values, the others from the lane that reads them.
    static std::variant<TuneSpace, std::string> make(const Scenario& base, const std::vector<std::size_t>& lanes,
                                                     const std::vector<FreeRequest>& free);

    [[nodiscard]] std::size_t dimension() const { return variables_.size(); }
    [[nodiscard]] const std::vector<TuneVariable>& variables() const { return variables_; }
    /// The controller parameters the space sets, in decode order (p1..p7 for "peaks").
    [[nodiscard]] const std::vector<std::string>& parameterNames() const { return parameters_; }
    /// The parameter values of unit-box point u (each u_i in [0, 1]).
    [[nodiscard]] std::vector<std::pair<std::string, double>> decode(const std::vector<double>& u) const;
    /// The base lane's parameters with u applied (several lanes: their merged parameters).
    [[nodiscard]] ControllerParams apply(const std::vector<double>& u) const;
    /// Each tuned lane's parameters with u applied: the lane's own base with the values its
    /// controller reads (so the shared ones are equal in every lane).
    [[nodiscard]] std::vector<ControllerParams> applyLanes(const std::vector<double>& u) const;
    [[nodiscard]] std::size_t laneCount() const { return laneBases_.size(); }
    /// The unit-box point of the base lane's own parameters; nullopt when they lie outside the box.
    [[nodiscard]] std::optional<std::vector<double>> encodeBase() const;
    /// Bounds of each decoded parameter (for the test that every candidate respects them).
    [[nodiscard]] std::pair<double, double> parameterBounds(const std::string& name) const;
    [[nodiscard]] const ControllerParams& baseParams() const { return base_; }
    [[nodiscard]] const std::string& controller() const { return controller_; }

private:
    TuneSpace() = default;
    [[nodiscard]] bool reads(const std::string& name) const;

    ControllerParams base_;  ///< one lane's parameters, or the lanes' merged
    std::string controller_;
    std::vector<std::string> controllers_;     ///< per tuned lane
    std::vector<ControllerParams> laneBases_;  ///< per tuned lane
    std::vector<TuneVariable> variables_;
    std::vector<std::string> parameters_;
    std::vector<std::pair<double, double>> parameterBounds_;
    int peaksAt_ = -1;  ///< index of "p1" in variables_ when "peaks" is free
};

/// Relative margin kept between lambda_1 and its singular value.
inline constexpr double kSingularMargin = 0.02;
/// Smallest gap between two neighbouring fuzzy peaks the encoding allows.
inline constexpr double kMinPeakGap = 0.02;

}  // namespace hsmc::core
