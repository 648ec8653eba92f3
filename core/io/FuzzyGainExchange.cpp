// SPDX-License-Identifier: MIT
#include "io/FuzzyGainExchange.h"

#include "io/FuzzyText.h"
#include "model/Format.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace hsmc::core {

namespace {

using Model = FuzzySystemModel;
using Shape = Model::Shape;
constexpr long double kInf = std::numeric_limits<long double>::infinity();
constexpr int kLast = kFuzzySets - 1;

// What reading does with a number of the file: the double nearest written / factor. The
// quotient is taken in long double; of the double it rounds to and that double's neighbours,
// the one whose product with factor comes nearest `written` wins, so rounding twice (to long
// double, then to double) cannot pick the wrong neighbour.
double recover(long double written, double factor)
{
    const long double f = factor;
    const double q = static_cast<double>(written / f);
    if (!std::isfinite(q)) return q;
    double best = q;
    for (double c : {std::nextafter(q, -INFINITY), std::nextafter(q, INFINITY)})
        if (std::abs(static_cast<long double>(c) * f - written) <
            std::abs(static_cast<long double>(best) * f - written))
            best = c;
    return best;
}

bool sameBits(double a, double b)
{
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// The number to write for v·factor, chosen so that reading its text and dividing by factor gives
// v bit for bit (the header says why two candidates). nullopt when the product overflows.
std::optional<long double> product(double v, double factor)
{
    const double d = v * factor;
    if (!std::isfinite(d)) return std::nullopt;
    long double wide = static_cast<long double>(v) * static_cast<long double>(factor);
    // A long double that happens to be a double would be written by its shortest text again, the
    // candidate that may just have failed; one long double ulp off, it is written with 21 digits.
    if (static_cast<long double>(static_cast<double>(wide)) == wide) wide = std::nextafter(wide, 2.0L * wide);
    for (long double candidate : {static_cast<long double>(d), wide}) {
        const auto read = FuzzyText::parse(FuzzyText::number(candidate));
        if (read && sameBits(recover(*read, factor), v)) return candidate;
    }
    return wide;  // only where long double is no wider than double: then off by an ulp at most
}

std::string typeName(Shape shape, FuzzyFileFormat format)
{
    const bool fis = format == FuzzyFileFormat::Fis;
    switch (shape) {
        case Shape::Triangle:
            return fis ? "trimf" : "Triangle";
        case Shape::Trapezoid:
            return fis ? "trapmf" : "Trapezoid";
        case Shape::Ramp:
            return "Ramp";
        case Shape::Constant:
            return fis ? "constant" : "Constant";
        case Shape::Other:
            break;
    }
    return "?";
}

Model::Term term(std::string name, Shape shape, FuzzyFileFormat format, std::vector<long double> params)
{
    Model::Term t;
    t.name = std::move(name);
    t.shape = shape;
    t.type = typeName(shape, format);
    t.params = std::move(params);
    return t;
}

std::string n(long double v)
{
    return num(static_cast<double>(v));
}

// "trapmf [-2 -1.5 -1 -0.667]" or "Trapezoid -2 -1.5 -1 -0.667": the term as the file has it.
std::string written(const Model::Term& t, FuzzyFileFormat format)
{
    std::string s = t.type + (format == FuzzyFileFormat::Fis ? " [" : " ");
    for (std::size_t i = 0; i < t.params.size(); ++i) s += (i ? " " : "") + n(t.params[i]);
    return format == FuzzyFileFormat::Fis ? s + "]" : s;
}

std::string setLabel(const Model::Term& t, int j)
{
    return "set " + num(j + 1) + " '" + t.name + "'";
}

bool allFinite(const std::vector<long double>& v)
{
    for (long double x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

// A shoulder's peak (end of the plateau) and foot (where it reaches 0), or why it is none.
struct Shoulder {
    long double peak = 0.0L, foot = 0.0L;
};

std::optional<Shoulder> shoulder(const Model::Term& t, bool left, FuzzyFileFormat format, std::string& why)
{
    const auto& p = t.params;
    const std::string how =
        format == FuzzyFileFormat::Fis
            ? (left ? "trapmf [-inf -inf p1 p2]" : "trapmf [p6 p7 inf inf]")
            : (left ? "Trapezoid -inf -inf p1 p2, or Ramp p2 p1" : "Trapezoid p6 p7 inf inf, or Ramp p6 p7");
    const std::string what = left ? "the lab's first set is a shoulder, membership 1 for every S_n at or below its peak"
                                  : "the lab's last set is a shoulder, membership 1 for every S_n at or above its peak";
    if (t.shape == Shape::Trapezoid && p.size() == 4) {
        const bool open = left ? (p[0] == -kInf && p[1] == -kInf) : (p[2] == kInf && p[3] == kInf);
        const long double a = left ? p[2] : p[0], b = left ? p[3] : p[1];  // the finite pair
        if (open && std::isfinite(a) && std::isfinite(b) && a < b) return left ? Shoulder{a, b} : Shoulder{b, a};
        if (!open && std::isfinite(left ? p[0] : p[3])) {
            why = "(" + written(t, format) + ") falls to 0 " + (left ? "below " + n(p[0]) : "above " + n(p[3])) + ": " +
                  what + "; write it as " + how;
            return std::nullopt;
        }
    }
    if (t.shape == Shape::Ramp && p.size() == 2 && allFinite(p) && (left ? p[0] > p[1] : p[0] < p[1]))
        return Shoulder{p[1], p[0]};
    why = "(" + written(t, format) + ") is not a shoulder: " + what + "; write it as " + how;
    return std::nullopt;
}

// validate() on the fuzzy gain's part of the parameters (the rest set to something valid).
std::optional<std::string> validateGain(const FuzzyParams& fuzzy, double sScale)
{
    ControllerParams p;
    p.n = 1;
    p.c[0] = 1.0;
    p.fuzzy = fuzzy;
    p.sScale = sScale;
    return validate(p);
}

FuzzyGainImport refuse(int line, std::string message)
{
    FuzzyGainImport r;
    r.problem = {line, std::move(message)};
    return r;
}

}  // namespace

std::string FuzzyGainImport::message() const
{
    if (ok()) return {};
    return problem.line > 0 ? "line " + num(problem.line) + ": " + problem.message : problem.message;
}

std::optional<FuzzySystemModel> FuzzyGainExchange::toModel(const FuzzyParams& fuzzy, double sScale,
                                                           FuzzyFileFormat format, std::string* error)
{
    std::optional<std::string> why = validateGain(fuzzy, sScale);
    std::array<long double, kFuzzySets> v{}, c{};
    for (int j = 0; j < kFuzzySets && !why; ++j) {
        const auto pv = product(fuzzy.peaks[j], sScale), cv = product(fuzzy.centres[j], fuzzy.k1);
        if (!pv) why = "S_scale·p" + num(j + 1) + " overflows";
        if (!cv) why = "k1·y" + num(j + 1) + " overflows";
        if (pv && cv) v[j] = *pv, c[j] = *cv;
    }
    if (why) {
        if (error) *error = *why;
        return std::nullopt;
    }

    Model m;
    m.format = format;
    m.name = "hrfsmc_eta";
    Model::Variable in;
    in.name = "Sn";
    in.lo = -static_cast<long double>(sScale);
    in.hi = sScale;
    Model::Variable out;
    out.name = "eta";
    out.lo = 0.0L;
    out.hi = fuzzy.k1;
    for (int j = 0; j < kFuzzySets; ++j) {
        const std::string name(1, static_cast<char>('A' + j));
        if (j == 0)
            in.terms.push_back(term(name, Shape::Trapezoid, format, {-kInf, -kInf, v[0], v[1]}));
        else if (j == kLast)
            in.terms.push_back(term(name, Shape::Trapezoid, format, {v[j - 1], v[j], kInf, kInf}));
        else
            in.terms.push_back(term(name, Shape::Triangle, format, {v[j - 1], v[j], v[j + 1]}));
        out.terms.push_back(term(name, Shape::Constant, format, {c[j]}));
        m.rules.push_back(Model::Rule{j, j, 1.0L, 0, {}});
    }
    m.inputs.push_back(std::move(in));
    m.outputs.push_back(std::move(out));
    return m;
}

FuzzyGainImport FuzzyGainExchange::fromModel(const FuzzySystemModel& m)
{
    const auto f = m.format;
    if (m.inputs.size() != 1)
        return refuse(m.inputs.size() > 1 ? m.inputs[1].line : 0,
                      "the file has " + num(int(m.inputs.size())) + " inputs, the lab's fuzzy gain has one (S_n)");
    if (m.outputs.size() != 1)
        return refuse(m.outputs.size() > 1 ? m.outputs[1].line : 0,
                      "the file has " + num(int(m.outputs.size())) + " outputs, the lab's fuzzy gain has one (eta)");
    const auto& in = m.inputs.front();
    const auto& out = m.outputs.front();
    const std::string inName = "input '" + in.name + "'", outName = "output '" + out.name + "'";
    if (in.terms.size() != kFuzzySets)
        return refuse(in.line, inName + " has " + num(int(in.terms.size())) +
                                   " membership functions, the lab's fuzzy gain has " + num(kFuzzySets));

    // The peaks and where each set's sides end, read from the shapes.
    std::array<long double, kFuzzySets> peak{};
    std::array<long double, kFuzzySets> leftFoot{}, rightFoot{};
    for (int j = 0; j < kFuzzySets; ++j) {
        const auto& t = in.terms[j];
        if (t.height != 1.0L)
            return refuse(t.line, setLabel(t, j) + " has height " + n(t.height) + ", the lab's sets reach 1");
        std::string why;
        if (j == 0 || j == kLast) {
            const auto s = shoulder(t, j == 0, f, why);
            if (!s) return refuse(t.line, setLabel(t, j) + " " + why);
            peak[j] = s->peak;
            (j == 0 ? rightFoot : leftFoot)[j] = s->foot;
            continue;
        }
        if (t.shape != Shape::Triangle || t.params.size() != 3)
            return refuse(t.line, setLabel(t, j) + " is " + written(t, f) + ", the lab's inner sets are triangles (" +
                                      typeName(Shape::Triangle, f) + ")");
        if (!allFinite(t.params)) return refuse(t.line, setLabel(t, j) + " has an infinite vertex");
        leftFoot[j] = t.params[0];
        peak[j] = t.params[1];
        rightFoot[j] = t.params[2];
    }
    for (int j = 1; j < kFuzzySets; ++j)
        if (!(peak[j] > peak[j - 1]))
            return refuse(in.terms[j].line, setLabel(in.terms[j], j) + " peaks at " + n(peak[j]) + ", not above " +
                                                setLabel(in.terms[j - 1], j - 1) + " at " + n(peak[j - 1]) +
                                                ": the lab's sets are in the order of their peaks");
    const std::string meet =
        ": each of the lab's sets rises from its left neighbour's peak and falls to its right neighbour's";
    for (int j = 0; j < kFuzzySets; ++j) {
        const auto& t = in.terms[j];
        if (j > 0 && leftFoot[j] != peak[j - 1])
            return refuse(t.line, setLabel(t, j) + " (" + written(t, f) + ") starts at " + n(leftFoot[j]) +
                                      ", not at the peak of " + setLabel(in.terms[j - 1], j - 1) + " (" +
                                      n(peak[j - 1]) + ")" + meet);
        if (j < kLast && rightFoot[j] != peak[j + 1])
            return refuse(t.line, setLabel(t, j) + " (" + written(t, f) + ") ends at " + n(rightFoot[j]) +
                                      ", not at the peak of " + setLabel(in.terms[j + 1], j + 1) + " (" +
                                      n(peak[j + 1]) + ")" + meet);
    }
    if (!(std::isfinite(in.hi) && in.hi > 0.0L && in.lo == -in.hi))
        return refuse(in.rangeLine, inName + " has the range [" + n(in.lo) + ", " + n(in.hi) +
                                        "], not [-S_scale, S_scale]: the lab reads S_scale from it");

    if (out.terms.size() != kFuzzySets)
        return refuse(out.line, outName + " has " + num(int(out.terms.size())) + " terms, the lab's fuzzy gain has " +
                                    num(kFuzzySets) + " (one centre per set)");
    for (int j = 0; j < kFuzzySets; ++j) {
        const auto& t = out.terms[j];
        if (t.shape != Shape::Constant || t.params.size() != 1)
            return refuse(t.line, "term " + num(j + 1) + " '" + t.name + "' of " + outName + " is " + written(t, f) +
                                      ", the lab's centres are constants (" + typeName(Shape::Constant, f) + ")");
        if (!std::isfinite(t.params[0]))
            return refuse(t.line, "term " + num(j + 1) + " '" + t.name + "' of " + outName + " is not finite");
    }
    if (!(std::isfinite(out.hi) && out.hi > 0.0L && out.lo == 0.0L))
        return refuse(out.rangeLine, outName + " has the range [" + n(out.lo) + ", " + n(out.hi) +
                                         "], not [0, k1]: the lab reads k1 from it");

    if (m.rules.size() != kFuzzySets)
        return refuse(m.rulesLine, "the file has " + num(int(m.rules.size())) + " rules, the lab's fuzzy gain has " +
                                       num(kFuzzySets) + " (if S_n is X then eta is X)");
    std::array<int, kFuzzySets> ruleLine{};
    std::array<bool, kFuzzySets> seen{};
    for (const auto& r : m.rules) {
        if (!r.problem.empty()) return refuse(r.line, r.problem);
        if (r.weight != 1.0L) return refuse(r.line, "the rule has weight " + n(r.weight) + ", the lab's rules weigh 1");
        if (r.input < 0 || r.input >= kFuzzySets || r.output < 0 || r.output >= kFuzzySets)
            return refuse(r.line, "the rule names a set the file does not have");
        const std::string x = "'" + in.terms[r.input].name + "'";
        if (r.output != r.input)
            return refuse(r.line, "the rule maps input set " + x + " to output term '" + out.terms[r.output].name +
                                      "': the lab's rules are 'if S_n is X then eta is X' (set j to centre j)");
        if (seen[r.input])
            return refuse(
                r.line, "input set " + x + " has a second rule (the first is on line " + num(ruleLine[r.input]) + ")");
        seen[r.input] = true;
        ruleLine[r.input] = r.line;
    }

    FuzzyGainImport result;
    result.sScale = static_cast<double>(in.hi);
    result.fuzzy.k1 = static_cast<double>(out.hi);
    for (int j = 0; j < kFuzzySets; ++j) {
        result.fuzzy.peaks[j] = recover(peak[j], result.sScale);
        result.fuzzy.centres[j] = recover(out.terms[j].params[0], result.fuzzy.k1);
    }
    if (auto why = validateGain(result.fuzzy, result.sScale)) return refuse(in.line, *why);
    return result;
}

}  // namespace hsmc::core
