// SPDX-License-Identifier: MIT
#pragma once
// FllFormat: fuzzylite's language (.fll, as fuzzylite 6 reads and writes it) to and from a
// FuzzySystemModel.
//
//   Engine: NAME
//   InputVariable: Sn          enabled, range LO HI, lock-range, term: NAME TYPE PARAMS… [HEIGHT]
//   OutputVariable: eta        … and aggregation, defuzzifier, default, lock-previous
//   RuleBlock: NAME            enabled, conjunction, disjunction, implication, activation,
//                              rule: if Sn is A then eta is A [with W]
//
// Reading accepts only what evaluates as a centre-average: the defuzzifier WeightedAverage
// (Automatic or TakagiSugeno), activation General, one enabled rule block, enabled variables
// without lock-range (which would clamp S_n or eta to the range). Anything else — another
// defuzzifier, an unknown key, a malformed line — is refused with the line. Conjunction,
// disjunction, implication and aggregation are read and not checked: with one input, one rule
// per output constant and a weighted average they change nothing. '#' starts a comment.
#include "io/FuzzySystemModel.h"

#include <string>
#include <string_view>
#include <variant>

namespace hsmc::core {

class FllFormat {
public:
    /// The model's variables, terms and rules with WeightedAverage TakagiSugeno, activation
    /// General and lock-range false (the only kind the lab writes).
    [[nodiscard]] static std::string write(const FuzzySystemModel& model);
    /// The model, or the problem (with its line).
    [[nodiscard]] static std::variant<FuzzySystemModel, FuzzyFileProblem> read(std::string_view text);
};

}  // namespace hsmc::core
