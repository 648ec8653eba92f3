// SPDX-License-Identifier: MIT
#include "io/FllFormat.h"

#include "io/FuzzyText.h"
#include "model/Format.h"

#include <algorithm>
#include <optional>

namespace hsmc::core {

namespace {

using Model = FuzzySystemModel;
using Shape = Model::Shape;

struct Refusal {
    int line;
    std::string message;
};
[[noreturn]] void refuse(int line, std::string message)
{
    throw Refusal{line, std::move(message)};
}

std::string q(std::string_view s)
{
    return "'" + std::string(s) + "'";
}

bool flag(std::string_view value, int line, const std::string& key)
{
    if (value == "true") return true;
    if (value == "false") return false;
    refuse(line, key + " should be true or false, not " + q(value));
}

long double number(std::string_view word, int line, const std::string& what)
{
    const auto v = FuzzyText::parse(word);
    if (!v) refuse(line, what + ": " + q(word) + " is not a number");
    return *v;
}

// term: NAME TYPE p… [height]
Model::Term term(std::string_view value, int line)
{
    const auto w = FuzzyText::words(value);
    if (w.size() < 2) refuse(line, "a term should read 'term: NAME TYPE PARAMETERS'");
    Model::Term t;
    t.name = std::string(w[0]);
    t.type = std::string(w[1]);
    t.line = line;
    struct Known {
        const char* type;
        Shape shape;
        std::size_t params;
        bool height;
    };
    static const Known known[] = {{"Triangle", Shape::Triangle, 3, true},
                                  {"Trapezoid", Shape::Trapezoid, 4, true},
                                  {"Ramp", Shape::Ramp, 2, true},
                                  {"Constant", Shape::Constant, 1, false}};
    const std::size_t given = w.size() - 2;
    for (const Known& k : known) {
        if (t.type != k.type) continue;
        if (given != k.params && !(k.height && given == k.params + 1))
            refuse(line, "term " + q(t.name) + ": " + t.type + " takes " + num(int(k.params)) + " numbers" +
                             (k.height ? " and an optional height" : "") + ", not " + num(int(given)));
        t.shape = k.shape;
        for (std::size_t i = 0; i < k.params; ++i) t.params.push_back(number(w[2 + i], line, "term " + q(t.name)));
        if (given > k.params) t.height = number(w.back(), line, "term " + q(t.name) + "'s height");
        return t;
    }
    // Another type (Gaussian, Bell, Function "x*2", …): kept for the message that refuses it.
    for (std::size_t i = 2; i < w.size(); ++i)
        if (auto v = FuzzyText::parse(w[i])) t.params.push_back(*v);
    return t;
}

int termIndex(const Model::Variable& v, std::string_view name)
{
    for (std::size_t k = 0; k < v.terms.size(); ++k)
        if (v.terms[k].name == name) return int(k);
    return -1;
}

// "if Sn is A then eta is A [with w]" against the variables. A rule that fuzzylite would read
// but the lab does not have (a hedge, two conditions, …) gets a problem; a rule fuzzylite could
// not read either is refused.
Model::Rule rule(std::string_view text, int line, const Model& m)
{
    Model::Rule r;
    r.line = line;
    const auto w = FuzzyText::words(text);
    std::size_t then = 0;
    while (then < w.size() && w[then] != "then") ++then;
    if (w.size() < 8 || w[0] != "if" || then >= w.size())
        refuse(line, "a rule should read like 'if Sn is A then eta is A'");
    std::vector<std::string_view> cond(w.begin() + 1, w.begin() + long(then));
    std::vector<std::string_view> cons(w.begin() + long(then) + 1, w.end());
    const auto with = std::find(cons.begin(), cons.end(), std::string_view("with"));
    if (with != cons.end()) {
        if (with + 2 != cons.end()) refuse(line, "'with' should be followed by the rule's weight and nothing else");
        r.weight = number(*(with + 1), line, "the rule's weight");
        cons.erase(with, cons.end());
    }
    for (auto word : cond)
        if (word == "and" || word == "or")
            r.problem = "the rule has more than one condition; the lab's rules are 'if S_n is X then eta is X'";
    for (auto word : cons)
        if (word == "and") r.problem = "the rule sets more than one output; the lab's rules set eta only";
    if (!r.problem.empty() || m.inputs.size() != 1 || m.outputs.size() != 1) return r;
    const auto part = [&](const std::vector<std::string_view>& p, const Model::Variable& v, const char* role) {
        if (p.size() < 3 || p[1] != "is") refuse(line, "a rule should read like 'if Sn is A then eta is A'");
        if (p.size() > 3)
            r.problem = "the rule's " + std::string(role) + " uses the hedge " + q(p[2]) +
                        "; the lab's rules are 'if S_n is X then eta is X'";
        else if (p[0] != v.name)
            r.problem = "the rule's " + std::string(role) + " names " + q(p[0]) + ", not " + q(v.name);
        else if (termIndex(v, p[2]) < 0)
            r.problem = "the rule names " + q(p[2]) + ", which is not a term of " + q(v.name);
        return termIndex(v, p.back());
    };
    r.input = part(cond, m.inputs.front(), "condition");
    if (r.problem.empty()) r.output = part(cons, m.outputs.front(), "conclusion");
    return r;
}

void writeVariable(std::string& s, const Model::Variable& v, const char* kind, bool output)
{
    s += std::string(kind) + ": " + v.name + "\n  enabled: true\n  range: " + FuzzyText::number(v.lo) + " " +
         FuzzyText::number(v.hi) + "\n  lock-range: false\n";
    if (output)
        s += "  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n  default: nan\n"
             "  lock-previous: false\n";
    for (const auto& t : v.terms) {
        s += "  term: " + t.name + " " + t.type;
        for (long double p : t.params) s += " " + FuzzyText::number(p);
        s += "\n";
    }
}

}  // namespace

std::string FllFormat::write(const FuzzySystemModel& m)
{
    std::string s = "Engine: " + m.name + "\n";
    if (!m.description.empty()) s += "description: " + m.description + "\n";
    for (const auto& v : m.inputs) writeVariable(s, v, "InputVariable", false);
    for (const auto& v : m.outputs) writeVariable(s, v, "OutputVariable", true);
    s += "RuleBlock: rules\n  enabled: true\n  conjunction: none\n  disjunction: none\n  implication: none\n"
         "  activation: General\n";
    for (const auto& r : m.rules) {
        s += "  rule: if " + m.inputs.front().name + " is " + m.inputs.front().terms[r.input].name + " then " +
             m.outputs.front().name + " is " + m.outputs.front().terms[r.output].name;
        if (r.weight != 1.0L) s += " with " + FuzzyText::number(r.weight);
        s += "\n";
    }
    return s;
}

std::variant<FuzzySystemModel, FuzzyFileProblem> FllFormat::read(std::string_view text)
{
    try {
        Model m;
        m.format = FuzzyFileFormat::Fll;
        enum class In { Nothing, Engine, Input, Output, Rules } in = In::Nothing;
        bool engine = false;
        std::vector<bool> defuzzifier;  // per output: one was given
        int blocks = 0;
        std::vector<std::pair<std::string_view, int>> rules;
        int line = 0;
        for (std::string_view raw : FuzzyText::lines(text)) {
            ++line;
            const std::string_view l = FuzzyText::trim(raw.substr(0, raw.find('#')));
            if (l.empty()) continue;
            const std::size_t colon = l.find(':');
            if (colon == std::string_view::npos) refuse(line, "expected 'key: value'");
            const std::string key(FuzzyText::trim(l.substr(0, colon)));
            const std::string_view value = FuzzyText::trim(l.substr(colon + 1));
            Model::Variable* var = in == In::Input ? &m.inputs.back() : in == In::Output ? &m.outputs.back() : nullptr;
            const std::string who = var ? (in == In::Input ? "input " : "output ") + q(var->name) : std::string();
            if (key == "Engine") {
                if (engine) refuse(line, "a second Engine: one system per file");
                engine = true;
                m.name = std::string(value);
                in = In::Engine;
            } else if (key == "InputVariable" || key == "OutputVariable") {
                auto& list = key == "InputVariable" ? m.inputs : m.outputs;
                list.emplace_back();
                list.back().name = std::string(value);
                list.back().line = line;
                in = key == "InputVariable" ? In::Input : In::Output;
                if (in == In::Output) defuzzifier.push_back(false);
            } else if (key == "RuleBlock") {
                if (++blocks > 1) refuse(line, "the file has a second rule block, the lab's fuzzy gain has one");
                m.rulesLine = line;
                in = In::Rules;
            } else if (key == "description") {
                if (in == In::Engine) m.description = std::string(value);
            } else if (key == "enabled" && in != In::Nothing && in != In::Engine) {
                if (!flag(value, line, key))
                    refuse(line, (var ? who : std::string("the rule block")) + " is disabled (enabled: false)");
            } else if (var && key == "range") {
                const auto w = FuzzyText::words(value);
                if (w.size() != 2) refuse(line, "range should have two numbers, LO HI");
                var->lo = number(w[0], line, "range");
                var->hi = number(w[1], line, "range");
                var->rangeLine = line;
            } else if (var && key == "lock-range") {
                if (flag(value, line, key))
                    refuse(line, who + " has lock-range: true, which clamps " +
                                     (in == In::Input ? "S_n" : std::string("eta")) +
                                     " to the range; the lab's fuzzy gain does not");
            } else if (var && key == "term") {
                var->terms.push_back(term(value, line));
            } else if (in == In::Output && key == "defuzzifier") {
                const auto w = FuzzyText::words(value);
                const bool weighted =
                    !w.empty() && w[0] == "WeightedAverage" &&
                    (w.size() == 1 || (w.size() == 2 && (w[1] == "Automatic" || w[1] == "TakagiSugeno")));
                if (!weighted)
                    refuse(line, "defuzzifier " + q(value) +
                                     " is not centre-average: the lab's fuzzy gain is a Takagi-Sugeno system, "
                                     "WeightedAverage over Constant terms");
                defuzzifier.back() = true;
            } else if (in == In::Output && (key == "aggregation" || key == "accumulation" || key == "default" ||
                                            key == "lock-previous" || key == "lock-valid")) {
                // No effect here: each output term is reached by one rule, and some rule always fires.
            } else if (in == In::Rules && (key == "conjunction" || key == "disjunction" || key == "implication")) {
                // No effect with one condition per rule and a weighted average of constants.
            } else if (in == In::Rules && key == "activation") {
                if (value != "General" && value != "none")
                    refuse(line, "activation " + q(value) + " is not the lab's: every rule fires (General)");
            } else if (in == In::Rules && key == "rule") {
                rules.emplace_back(value, line);
            } else {
                refuse(line, "unexpected key " + q(key) + " here");
            }
        }
        if (!engine) refuse(0, "the file has no 'Engine:' line: it is not a .fll file");
        for (std::size_t k = 0; k < m.outputs.size(); ++k) {
            const auto& v = m.outputs[k];
            if (v.rangeLine == 0) refuse(v.line, "output " + q(v.name) + " has no range");
            if (!defuzzifier[k])
                refuse(v.line, "output " + q(v.name) +
                                   " has no defuzzifier: the lab's fuzzy gain is WeightedAverage over Constant terms");
        }
        for (const auto& v : m.inputs)
            if (v.rangeLine == 0) refuse(v.line, "input " + q(v.name) + " has no range");
        for (const auto& [ruleText, l] : rules) m.rules.push_back(rule(ruleText, l, m));
        return m;
    } catch (const Refusal& r) {
        return FuzzyFileProblem{r.line, r.message};
    }
}

}  // namespace hsmc::core
