// SPDX-License-Identifier: MIT
#pragma once
// The plant the controller meets, as opposed to the model it was designed on. A scenario's plant
// parameters are the nominal model: the controllers compute f, b from them. The true plant is
// what the integrator advances: the same plant with per-parameter relative errors, and the
// effects a real rig adds, each off by default and identical for every lane:
//   - friction per joint and at the cart, Q_i = −(b_i v_i + F_i tanh(v_i / v_s)) along x_{2i−1}
//     with v_i = x_{2i}, a generalised force entering through the mass matrix like the input;
//   - actuator saturation |u| ≤ u_max, a delay of N samples, and a first-order lag τ u_a' = u − u_a
//     (in that order: the command is limited, delayed, then lagged);
//   - on the measured state the controller sees: a delay of N samples, then either Gaussian noise
//     (σ per state entry, one draw per sample shared by every lane) or encoder quantisation of the
//     positions with rates from differencing the quantised positions.
// All-zero errors and every effect off (the default) is the ideal plant: the run is today's, bit
// for bit (the simulator then takes the same path as before the true plant existed).
#include "model/Types.h"
#include "plants/Plant.h"

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>

namespace hsmc::core {

/// Friction along each position coordinate x_{2i−1} (Plant::jointKey names them).
struct Friction {
    SubVec viscous{};  ///< b_i ≥ 0: N·m·s/rad on a joint, N·s/m at the cart
    SubVec coulomb{};  ///< F_i ≥ 0: N·m on a joint, N at the cart
    /// v_s > 0 of F tanh(v / v_s), rad/s or m/s: the Coulomb term is smooth, so the integrator
    /// never meets a discontinuity; it reaches 76 % of F at |v| = v_s and 99.9 % at 4 v_s.
    double smoothing = 1e-2;
    [[nodiscard]] bool on() const
    {
        for (int i = 0; i < kMaxSubsystems; ++i)
            if (viscous[i] != 0.0 || coulomb[i] != 0.0) return true;
        return false;
    }
    /// The generalised friction force along coordinate i at rate v.
    [[nodiscard]] double force(int i, double v) const
    {
        return -(viscous[i] * v + coulomb[i] * std::tanh(v / smoothing));
    }
    friend bool operator==(const Friction&, const Friction&) = default;
};

/// What the controller sees of the true state.
enum class Measurement {
    Exact,      ///< the true state (after the measurement delay)
    Noise,      ///< plus Gaussian noise of standard deviation noiseSigma[j] on entry j
    Quantised,  ///< positions rounded to encoder counts, rates from differencing them
};

/// Longest delay, in samples, on measurement or on actuation.
inline constexpr int kMaxDelaySamples = 1000;

struct TruePlant {
    /// Relative error of each named plant parameter (Plant::parameters' names): the true value is
    /// nominal·(1 + error); 0.1 is +10 %. Names not listed have no error.
    std::map<std::string, double> error;
    Friction friction;
    double uMax = 0.0;         ///< |applied u| ≤ uMax, N·m or N; 0: no limit
    double lag = 0.0;          ///< actuator time constant τ, s; 0: none
    int actuationDelay = 0;    ///< samples between the controller's u and the plant
    int measurementDelay = 0;  ///< samples between the true state and what the controller sees
    Measurement measurement = Measurement::Exact;
    State noiseSigma{};  ///< Measurement::Noise: σ of each state entry (rad, rad/s, m, m/s)
    /// Measurement::Quantised: encoder counts per revolution (angles) and per metre (the cart).
    double countsPerRev = 4096.0;
    double countsPerMetre = 1.0e5;

    /// No error and no effect: the plant is its model.
    [[nodiscard]] bool ideal() const;
    /// Every parameter error is zero (the true plant has the nominal parameters).
    [[nodiscard]] bool exactModel() const;
    friend bool operator==(const TruePlant&, const TruePlant&) = default;
};

/// t in a line for people: "m1 +10 %, l2 −10 %; friction at joint1, cart; |u| ≤ 20 N; actuation
/// delay 1 sample; lag τ = 2 ms; encoders 16384 counts/rev" ("the plant is its model" when ideal).
[[nodiscard]] std::string describe(const TruePlant& t, const Plant& nominal);
/// The first thing wrong with t for this nominal plant, naming the setting; nullopt when usable.
[[nodiscard]] std::optional<std::string> validate(const TruePlant& t, const Plant& nominal);

/// The plant the integrator advances: nominal with t.error applied (the nominal plant itself when
/// every error is zero). Throws std::invalid_argument when validate() would refuse t.
[[nodiscard]] std::shared_ptr<const Plant> makeTruePlant(const std::shared_ptr<const Plant>& nominal,
                                                         const TruePlant& t);

/// Adds friction's accelerations to dxdt (a plant derivative at x): the generalised forces
/// friction.force(i, x_{2i}) along each x_{2i−1}, through the plant's mass matrix.
void addFriction(const Plant& plant, const Friction& friction, const State& x, State& dxdt);

/// Seeded standard normal draws, the same with every compiler and library: Box–Muller on the top
/// 53 bits of std::mt19937_64 (whose output the standard fixes; std's distributions are not).
class GaussianSource {
public:
    GaussianSource() : gen_(1) {}
    explicit GaussianSource(std::uint64_t seed) : gen_(seed) {}
    void reseed(std::uint64_t seed)
    {
        gen_.seed(seed);
        spare_ = false;
    }
    double next();

private:
    std::mt19937_64 gen_;
    double spareValue_ = 0.0;
    bool spare_ = false;
};

/// The noise generator's seed for a run seed: its own stream, so switching the noise on does not
/// shift the disturbance sequence (nor the other way round).
[[nodiscard]] std::uint64_t noiseSeed(std::uint64_t runSeed);

}  // namespace hsmc::core
