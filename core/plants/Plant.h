// SPDX-License-Identifier: MIT
#pragma once
// The interface every benchmark plant offers to the controllers, the simulator and the UI.
// A Plant is an immutable block of parameters: all that changes during a run lives in the
// simulator's state, so one Plant can be shared by many simulations and threads.
#include "model/Types.h"

#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hsmc::core {

/// A named physical parameter of a plant.
struct PlantParameter {
    std::string name;         ///< key used in presets and on the command line, e.g. "theta1", "m1"
    std::string symbol;       ///< the paper's symbol, e.g. "θ1"
    std::string unit;         ///< SI unit, e.g. "kg·m²"
    std::string description;  ///< one sentence for a tooltip
    double value = 0.0;
};

/// Which bound of the simulation settings a limit of the envelope is held to.
enum class EnvelopeKind {
    Angle,  ///< a link's absolute angle from upright, rad (SimulationConfig::angleLimit)
    Track,  ///< the cart's position, m (SimulationConfig::trackLimit)
};

/// One quantity of a plant's envelope: a physical quantity linear in the controller's state,
/// q = Σ_j weights[j]·x_j. The controller's coordinates are relative (the Pendubot's x3 is link 2
/// relative to link 1), so the weights say how the physical angle is made of them.
struct EnvelopeLimit {
    std::string_view name;  ///< what leaves, for messages: "link 2", "upper rod", "cart"
    EnvelopeKind kind;
    State weights{};
};

/// What to draw: a chain of points from the pivot to the last tip, optionally on a cart.
struct PlantPose {
    bool onCart = false;            ///< the chain's first point is on a cart riding y = 0
    std::array<Point2, 4> chain{};  ///< pivot, joints, tip (m); a spatial plant: its side view (x, z)
    int chainSize = 0;
    /// The plant moves in 3-D (the rotary pendulum): chain3 holds the same chainSize points in
    /// space and a view draws a side view (`chain`: the plant picks the plane that shows it best —
    /// the rotary pendulum's is its pendulum's swing plane, y–z) and a top view (x–y of chain3).
    /// Planar plants leave it false: `chain` is their whole drawing.
    bool spatial = false;
    std::array<Point3, 4> chain3{};
};

class Plant {
public:
    virtual ~Plant() = default;

    /// Stable identifier: "pendubot" or "cart-double-pendulum".
    [[nodiscard]] virtual std::string_view id() const = 0;
    /// Name for people: "Pendubot", "Cart double inverted pendulum".
    [[nodiscard]] virtual std::string_view displayName() const = 0;
    /// Number of subsystems n; the state has 2n entries.
    [[nodiscard]] virtual int subsystems() const = 0;
    [[nodiscard]] int states() const { return 2 * subsystems(); }

    /// f(x) and b(x) of SPEC eq. 1 at state x (controller coordinates).
    [[nodiscard]] virtual Dynamics dynamics(const State& x) const = 0;

    /// Full derivative dx/dt for input u (N·m or N) and mismatch d (added to x'_{2i}).
    void derivative(const State& x, double u, const SubVec& d, State& dxdt) const
    {
        const Dynamics fb = dynamics(x);
        dxdt = State{};
        for (int i = 0; i < subsystems(); ++i) {
            dxdt[2 * i] = x[2 * i + 1];
            dxdt[2 * i + 1] = fb.f[i] + fb.b[i] * u + d[i];
        }
    }

    /// The mass matrix M(x) in the controller's position coordinates x1, x3, …, x_{2n−1} (the
    /// kinetic energy is ½ ẋᵀ M ẋ over the rates x2, x4, …): row-major n×n in the first n·n entries.
    [[nodiscard]] virtual std::array<double, kMaxSubsystems * kMaxSubsystems> massMatrix(const State& x) const = 0;

    /// The accelerations x'_{2i} that generalised forces Q_i along the position coordinates
    /// x_{2i−1} produce (a torque on a joint, N·m, or a force on the cart, N; Q_i·x_{2i} is their
    /// power): M(x)⁻¹ Q, solved with the mass matrix. The input u enters as Q = u·inputDirection().
    [[nodiscard]] SubVec forcedAcceleration(const State& x, const SubVec& Q) const;
    /// The generalised force one unit of the input u is: b(x) = M(x)⁻¹ inputDirection().
    [[nodiscard]] virtual SubVec inputDirection() const = 0;
    /// Key of the joint (or the cart) at position coordinate x_{2i−1}, for friction settings:
    /// "joint1", "joint2", "cart".
    [[nodiscard]] virtual std::string_view jointKey(int i) const = 0;

    /// A generalised force along x_{2i−1} (N·m or N) that, held for 50 ms, moves the plant
    /// visibly and recoverably: the lab's default kick there, and (at the driven coordinate) the
    /// scale of its effort drawing and its actuator-limit slider (ten times it). The default is
    /// M_ii(upright)·10/s² for an angle and M_ii·10·reach()/s² for a position (a 50 ms pulse adds
    /// 0.5 rad/s or 0.5·reach/s); a plant may declare its own checked values.
    [[nodiscard]] virtual double referenceKick(int i) const;
    /// The coordinate the input drives (the largest |inputDirection()| entry), 0-based.
    [[nodiscard]] int drivenCoordinate() const;

    /// Total mechanical energy, J (conserved when u = 0 and d = 0).
    [[nodiscard]] virtual double energy(const State& x) const = 0;

    /// The upper bounds c_i0 of the slopes (SPEC §4, eq. 4): 0 < c_i < c_i0.
    [[nodiscard]] virtual SubVec slopeBounds() const = 0;
    /// A caveat on how slopeBounds() is computed, one line for `hsmc-cli bounds` (empty: none).
    [[nodiscard]] virtual std::string_view slopeBoundsNote() const { return {}; }

    /// Physical parameters, in a fixed order, with their current values.
    [[nodiscard]] virtual std::vector<PlantParameter> parameters() const = 0;

    /// The positions to draw for state x.
    [[nodiscard]] virtual PlantPose pose(const State& x) const = 0;
    /// Total length of the chain (m), so a view can scale the drawing.
    [[nodiscard]] virtual double reach() const = 0;

    /// Name and unit of state entry j (0-based), e.g. {"x1 = q1 − π/2", "rad"}.
    [[nodiscard]] virtual std::string stateName(int j) const = 0;
    [[nodiscard]] virtual std::string stateUnit(int j) const = 0;
    /// Unit of the input u: "N·m" (a torque) or "N" (a force).
    [[nodiscard]] virtual std::string_view inputUnit() const = 0;

    /// Where the plant still stands: every link's absolute angle from upright and the cart's
    /// position, as data (the simulator holds each to its bound; leaving one is a fall).
    [[nodiscard]] virtual std::span<const EnvelopeLimit> envelope() const = 0;
    /// What the input u is, for people: "torque on joint 1", "force on the cart".
    [[nodiscard]] virtual std::string_view inputName() const = 0;
};

/// The identifiers of the plants the lab knows, in menu order.
[[nodiscard]] std::vector<std::string> plantIds();
/// "pendubot, cart-double-pendulum": the known ids, for help texts and messages.
[[nodiscard]] std::string plantIdList();

/// Makes a plant by id with its paper parameters, overridden by `overrides` (name -> value).
/// Throws std::invalid_argument naming the plant or parameter when an id, a name or a value
/// (non-finite, not positive) is wrong.
[[nodiscard]] std::shared_ptr<const Plant> makePlant(std::string_view id,
                                                     const std::map<std::string, double>& overrides = {});

}  // namespace hsmc::core
