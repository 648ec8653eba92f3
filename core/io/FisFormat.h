// SPDX-License-Identifier: MIT
#pragma once
// FisFormat: MATLAB's .fis text (Fuzzy Logic Toolbox, the format readfis/writefis use and
// fuzzylite imports) to and from a FuzzySystemModel.
//
//   [System]  Name, Type, Version, NumInputs, NumOutputs, NumRules, AndMethod, OrMethod,
//             ImpMethod, AggMethod, DefuzzMethod
//   [Input1]  Name, Range=[lo hi], NumMFs, MF1='A':'trimf',[a b c] …   (likewise [Output1])
//   [Rules]   "1, 1 (1) : 1" — the input MF index, the output MF index, (weight) : connection
//
// Reading accepts only what evaluates as a centre-average: Type='sugeno' with
// DefuzzMethod='wtaver'. A Mamdani system, another defuzzifier, an unknown section or key,
// counts that disagree with the file (NumMFs, NumRules, …) and malformed lines are refused with
// the line. And/Or/Imp/Agg methods are read and not checked: with one input, one rule per
// output constant and a weighted average they change nothing.
#include "io/FuzzySystemModel.h"

#include <string>
#include <string_view>
#include <variant>

namespace hsmc::core {

class FisFormat {
public:
    /// The model's variables, terms and rules in a Sugeno system with DefuzzMethod='wtaver'
    /// (the only kind the lab writes).
    [[nodiscard]] static std::string write(const FuzzySystemModel& model);
    /// The model, or the problem (with its line).
    [[nodiscard]] static std::variant<FuzzySystemModel, FuzzyFileProblem> read(std::string_view text);
};

}  // namespace hsmc::core
