// SPDX-License-Identifier: MIT
#pragma once
// The paper's cases in one table (help: conventions.md, "The paper's cases"): for each plant the paper treats,
// its gains, initial state and duration. Scenario::paper builds a run from a row. A plant the
// paper does not treat has no row here until the lab states its own default case.
#include "model/Types.h"

#include <array>
#include <span>
#include <string_view>

namespace hsmc::core {

struct PaperCase {
    std::string_view plant;                           ///< plant id, e.g. "pendubot"
    SubVec c{};                                       ///< subsystem slopes c_i, 1/s
    std::array<double, kMaxSubsystems - 1> lambda{};  ///< layer weights lambda_i
    double k = 0.0;                                   ///< reaching gain k, 1/s
    double eta = 0.0;                                 ///< switching gain eta
    SubVec dbar{};                                    ///< assumed mismatch bounds dbar_i
    State x0{};                                       ///< initial state in controller coordinates
    double duration = 0.0;                            ///< s
    std::string_view source;                          ///< where the numbers come from, for people
    /// The paper treats the plant and these are its numbers; false for the lab's own default case
    /// of a plant it does not treat (words for people say "default case", not "paper case").
    bool fromPaper = true;
};

/// Every row of the table, in menu order.
[[nodiscard]] std::span<const PaperCase> paperCases();
/// The row of a plant; throws std::invalid_argument naming the plant when it has none.
[[nodiscard]] const PaperCase& paperCase(std::string_view plantId);

}  // namespace hsmc::core
