// SPDX-License-Identifier: MIT
#pragma once
// FuzzyGainExchange: HRFSMC's fuzzy switching gain (help: method.md, section 6) as a fuzzy
// system another tool evaluates the same way, and back. How the lab's gain is written:
//
// - A Sugeno (Takagi–Sugeno) system: one input "Sn" in the units of S_n, one output "eta", the
//   seven rules "if Sn is X then eta is X", weight 1. Its defuzzifier, the weighted average of
//   constant outputs (.fis DefuzzMethod='wtaver', .fll WeightedAverage), is exactly the lab's
//   centre-average: eta = Σ β_j c_j / Σ β_j.
// - The input sets A…G carry S_scale: set j peaks at S_scale·p_j. B…F are triangles from the
//   left neighbour's peak over their own to the right neighbour's. The shoulders A and G are
//   trapezoids reaching infinity, trapmf [-inf -inf S_scale·p1 S_scale·p2] and
//   [S_scale·p6 S_scale·p7 inf inf] (Trapezoid in .fll): membership 1 for every S_n beyond the
//   end peaks, as in the lab. (A finite outer vertex would drop the membership to 0 past it;
//   MATLAB's trimf with an infinite vertex evaluates to NaN, trapmf does not.)
// - The outputs carry k1: constant j is k1·y_j, so the file's output is eta itself.
// - The input's range is [-S_scale, S_scale] and the output's [0, k1]: that is where S_scale
//   and k1 are read back from. Outside evaluation, neither tool uses a range (fuzzylite's
//   lock-range is off).
//
// Reading back divides: p_j = (S_scale·p_j) / S_scale, y_j = (k1·y_j) / k1. A product rounded
// to a double cannot always be divided back to the same double (about one value in five is off
// by an ulp), so the writer checks each number: when the product's shortest text does not read
// back to p_j exactly, it writes the product to 21 significant digits of a long double instead,
// and the quotient, taken in long double, then rounds to p_j exactly. Export → import is bit
// for bit. A hand-written file is read the same way.
//
// Reading accepts the lab's structure only — one input and one output, seven ordered sets with
// shoulders at both ends, each set reaching its neighbours' peaks, seven constants, the identity
// rule base, ranges [-S_scale, S_scale] and [0, k1] — and a fuzzylite Ramp as a shoulder. It
// refuses anything else naming what differs and the line.
#include "control/ControllerParams.h"
#include "io/FuzzySystemModel.h"

#include <optional>
#include <string>

namespace hsmc::core {

/// The lab's fuzzy gain read from a file, or why not.
struct FuzzyGainImport {
    FuzzyParams fuzzy{};
    double sScale = 1.0;
    FuzzyFileProblem problem;  ///< empty message when the file was accepted

    [[nodiscard]] bool ok() const { return problem.message.empty(); }
    /// "line 14: input 'Sn' has 5 membership functions, the lab's fuzzy gain has 7"
    [[nodiscard]] std::string message() const;
};

class FuzzyGainExchange {
public:
    /// The system that evaluates like FuzzyGain::eta(fuzzy, sScale, ·); nullopt with *error when
    /// the parameters are refused by validate() (or S_scale·p_j, k1·y_j overflow).
    [[nodiscard]] static std::optional<FuzzySystemModel> toModel(const FuzzyParams& fuzzy, double sScale,
                                                                 FuzzyFileFormat format, std::string* error = nullptr);
    /// The lab's parameters when the model has the lab's structure; otherwise the problem.
    [[nodiscard]] static FuzzyGainImport fromModel(const FuzzySystemModel& model);
};

}  // namespace hsmc::core
