// SPDX-License-Identifier: MIT
#pragma once
// FuzzySystemModel: a fuzzy system as a MATLAB .fis or a fuzzylite .fll file states it — its
// variables, their terms, the rules — kept as the file wrote it (names, the term types as
// spelled, the numbers, the line of each part), so that FuzzyGainExchange can tell the lab's
// structure from anything else and say where a file differs. FisFormat and FllFormat read and
// write it; neither knows the lab's parameters. Plain data.
//
// Numbers are long double: the lab's breakpoints are written as S_scale·p_j and its centres as
// k1·y_j, and reading p_j and y_j back exactly needs the quotient to more than double precision
// (FuzzyGainExchange says why).
#include <string>
#include <vector>

namespace hsmc::core {

enum class FuzzyFileFormat {
    Fis,  ///< MATLAB's Fuzzy Logic Toolbox text format ([System], [Input1], …)
    Fll,  ///< fuzzylite's language (Engine:, InputVariable:, …)
};

struct FuzzySystemModel {
    /// What a term is, as far as the lab's structure is concerned.
    enum class Shape {
        Triangle,   ///< params a, b, c (trimf, Triangle)
        Trapezoid,  ///< params a, b, c, d (trapmf, Trapezoid); ±inf for a shoulder
        Ramp,       ///< params start, end (fuzzylite's Ramp): 0 at start, 1 at end and beyond
        Constant,   ///< params c (a Sugeno output's constant)
        Other,      ///< anything else (gaussmf, Bell, linear, …): refused where a set is expected
    };
    struct Term {
        std::string name;
        std::string type;  ///< as the file spells it ("trimf", "Triangle"); set by the reader
        Shape shape = Shape::Other;
        std::vector<long double> params;  ///< as written, without a height
        long double height = 1.0L;        ///< fuzzylite's optional last parameter
        int line = 0;
    };
    struct Variable {
        std::string name;
        long double lo = 0.0L, hi = 1.0L;  ///< its range
        int line = 0;                      ///< where the variable starts
        int rangeLine = 0;
        std::vector<Term> terms;
    };
    /// One rule as "if <input> is <term> then <output> is <term> with <weight>". A rule that does
    /// not have this form (a hedge, NOT, two conditions, a name that is not there) keeps the
    /// reader's description of what it has instead in `problem`.
    struct Rule {
        int input = -1;   ///< the input term's index (0-based)
        int output = -1;  ///< the output term's index (0-based)
        long double weight = 1.0L;
        int line = 0;
        std::string problem;  ///< empty when the rule has the form above
    };

    FuzzyFileFormat format = FuzzyFileFormat::Fll;
    std::string name;
    std::string description;  ///< a sentence for people (.fll writes it; .fis has no place for it)
    std::vector<Variable> inputs;
    std::vector<Variable> outputs;
    std::vector<Rule> rules;
    int rulesLine = 0;  ///< where the rules start ([Rules], RuleBlock:)
};

/// Where and why a file was refused; line 0 speaks of the file as a whole.
struct FuzzyFileProblem {
    int line = 0;
    std::string message;
};

}  // namespace hsmc::core
