// SPDX-License-Identifier: MIT
#include "io/FisFormat.h"

#include "io/FuzzyText.h"
#include "model/Format.h"

#include <cmath>
#include <map>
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

struct Entry {
    std::string key;
    std::string_view value;
    int line = 0;
};
struct Section {
    std::string name;  // "System", "Input1", "Rules", …
    int line = 0;
    std::vector<Entry> entries;                         // KEY=VALUE lines
    std::vector<std::pair<std::string_view, int>> raw;  // [Rules] lines
};

std::string q(std::string_view s)
{
    return "'" + std::string(s) + "'";
}

// 'text' → text; refused when not quoted.
std::string unquote(const Entry& e)
{
    const auto v = FuzzyText::trim(e.value);
    if (v.size() < 2 || v.front() != '\'' || v.back() != '\'')
        refuse(e.line, e.key + " should be a quoted text, like " + e.key + "='name'");
    return std::string(v.substr(1, v.size() - 2));
}

long double number(std::string_view word, int line, const std::string& what)
{
    const auto v = FuzzyText::parse(word);
    if (!v) refuse(line, what + ": '" + std::string(word) + "' is not a number");
    return *v;
}

int whole(const Entry& e)
{
    const long double v = number(FuzzyText::trim(e.value), e.line, e.key);
    if (!(v >= 0 && v <= 1e6 && v == std::floor(v))) refuse(e.line, e.key + " should be a whole number ≥ 0");
    return static_cast<int>(v);
}

// "[a b c]" (blanks or commas between) → {a, b, c}.
std::vector<long double> vector(std::string_view text, int line, const std::string& what)
{
    text = FuzzyText::trim(text);
    if (text.size() < 2 || text.front() != '[' || text.back() != ']')
        refuse(line, what + " should be a list in brackets, like [0 1]");
    std::vector<long double> out;
    for (auto w : FuzzyText::words(text.substr(1, text.size() - 2), true)) out.push_back(number(w, line, what));
    return out;
}

Shape shapeOf(std::string_view type)
{
    if (type == "trimf") return Shape::Triangle;
    if (type == "trapmf") return Shape::Trapezoid;
    if (type == "constant") return Shape::Constant;
    return Shape::Other;
}

// MF3='C':'trimf',[a b c]
Model::Term membership(const Entry& e)
{
    const std::string_view v = FuzzyText::trim(e.value);
    const std::string form = e.key + " should read " + e.key + "='name':'type',[parameters]";
    if (v.empty() || v.front() != '\'') refuse(e.line, form);
    const std::size_t nameEnd = v.find('\'', 1);
    if (nameEnd == std::string_view::npos || nameEnd + 2 >= v.size() || v[nameEnd + 1] != ':' || v[nameEnd + 2] != '\'')
        refuse(e.line, form);
    const std::size_t typeEnd = v.find('\'', nameEnd + 3);
    if (typeEnd == std::string_view::npos) refuse(e.line, form);
    const std::string_view rest = FuzzyText::trim(v.substr(typeEnd + 1));
    if (rest.empty() || rest.front() != ',') refuse(e.line, form);
    Model::Term t;
    t.name = std::string(v.substr(1, nameEnd - 1));
    t.type = std::string(v.substr(nameEnd + 3, typeEnd - nameEnd - 3));
    t.shape = shapeOf(t.type);
    t.params = vector(rest.substr(1), e.line, e.key);
    t.line = e.line;
    return t;
}

Model::Variable variable(const Section& s, const std::string& label)
{
    Model::Variable var;
    var.line = s.line;
    std::optional<int> numMfs;
    std::map<int, Model::Term> mfs;
    std::map<std::string, int> seen;
    for (const Entry& e : s.entries) {
        if (seen.count(e.key)) refuse(e.line, e.key + " is given twice in [" + s.name + "]");
        seen[e.key] = e.line;
        if (e.key == "Name") {
            var.name = unquote(e);
        } else if (e.key == "Range") {
            const auto r = vector(e.value, e.line, "Range");
            if (r.size() != 2) refuse(e.line, "Range should have two numbers, [lo hi]");
            var.lo = r[0], var.hi = r[1];
            var.rangeLine = e.line;
        } else if (e.key == "NumMFs") {
            numMfs = whole(e);
        } else if (e.key.size() > 2 && e.key.size() <= 6 && e.key.compare(0, 2, "MF") == 0 &&
                   e.key.find_first_not_of("0123456789", 2) == std::string::npos && e.key[2] != '0') {
            mfs[std::stoi(e.key.substr(2))] = membership(e);
        } else {
            refuse(e.line, "[" + s.name + "] has an unknown key " + q(e.key));
        }
    }
    if (!seen.count("Range")) refuse(s.line, "[" + s.name + "] has no Range");
    if (!numMfs) refuse(s.line, "[" + s.name + "] has no NumMFs");
    for (int k = 1; k <= int(mfs.size()); ++k)
        if (!mfs.count(k)) refuse(s.line, "[" + s.name + "] has no MF" + num(k));
    if (int(mfs.size()) != *numMfs)
        refuse(seen["NumMFs"],
               "NumMFs=" + num(*numMfs) + " but " + label + " lists " + num(int(mfs.size())) + " membership functions");
    for (auto& [k, t] : mfs) var.terms.push_back(std::move(t));
    return var;
}

// "1, 1 (1) : 1": input MF, output MF, weight, connection (1 AND, 2 OR).
Model::Rule rule(std::string_view text, int line, std::size_t inputs, std::size_t outputs)
{
    const std::string form = "a rule should read like '1, 1 (1) : 1' (input MF, output MF, weight, connection)";
    const std::size_t comma = text.find(','), open = text.find('('), close = text.find(')');
    if (comma == std::string_view::npos || open == std::string_view::npos || close == std::string_view::npos ||
        !(comma < open && open < close))
        refuse(line, form);
    const std::string_view after = FuzzyText::trim(text.substr(close + 1));
    if (after.empty() || after.front() != ':') refuse(line, form);
    const long double connection = number(FuzzyText::trim(after.substr(1)), line, "the rule's connection");
    if (connection != 1.0L && connection != 2.0L) refuse(line, "the rule's connection should be 1 (and) or 2 (or)");
    const auto index = [&](std::string_view w) {
        const long double v = number(w, line, "the rule");
        if (v != std::floor(v) || std::abs(v) > 1e6)
            refuse(line, "the rule's '" + std::string(w) + "' is not an index");
        return static_cast<int>(v);
    };
    const auto ins = FuzzyText::words(text.substr(0, comma), true);
    const auto outs = FuzzyText::words(text.substr(comma + 1, open - comma - 1), true);
    const auto weight = FuzzyText::words(text.substr(open + 1, close - open - 1));
    if (ins.size() != inputs || outs.size() != outputs || weight.size() != 1)
        refuse(line, "the rule should have " + num(int(inputs)) + " input index(es), " + num(int(outputs)) +
                         " output index(es) and a weight");
    Model::Rule r;
    r.line = line;
    r.weight = number(weight.front(), line, "the rule's weight");
    if (inputs != 1 || outputs != 1) return r;  // refused by the structure check: counts first
    const int in = index(ins.front()), out = index(outs.front());
    if (in < 0) r.problem = "the rule says 'S_n is not' a set (a negative index); the lab's rules have no NOT";
    if (in == 0) r.problem = "the rule has no condition on the input (index 0)";
    if (out <= 0) r.problem = "the rule sets no output term (index " + num(out) + ")";
    r.input = in - 1;
    r.output = out - 1;
    return r;
}

std::vector<Section> sections(std::string_view text)
{
    std::vector<Section> out;
    int line = 0;
    for (std::string_view raw : FuzzyText::lines(text)) {
        ++line;
        const std::string_view l = FuzzyText::trim(raw);
        if (l.empty() || l.front() == '%' || l.front() == '#' || l.substr(0, 2) == "//") continue;
        if (l.front() == '[' && l.back() == ']' && l.find('=') == std::string_view::npos) {
            Section s;
            s.name = std::string(FuzzyText::trim(l.substr(1, l.size() - 2)));
            s.line = line;
            for (const auto& other : out)
                if (other.name == s.name)
                    refuse(line, "[" + s.name + "] appears twice (first on line " + num(other.line) + ")");
            out.push_back(std::move(s));
            continue;
        }
        if (out.empty()) refuse(line, "a .fis file starts with [System]");
        if (out.back().name == "Rules") {
            out.back().raw.emplace_back(l, line);
            continue;
        }
        const std::size_t eq = l.find('=');
        if (eq == std::string_view::npos) refuse(line, "expected KEY=VALUE in [" + out.back().name + "]");
        out.back().entries.push_back({std::string(FuzzyText::trim(l.substr(0, eq))), l.substr(eq + 1), line});
    }
    return out;
}

// The index k of "Input<k>" / "Output<k>", or 0.
int numbered(const std::string& name, const std::string& stem)
{
    if (name.size() <= stem.size() || name.compare(0, stem.size(), stem) != 0) return 0;
    const std::string digits = name.substr(stem.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits[0] == '0' || digits.size() > 4) return 0;
    return std::stoi(digits);
}

void writeVariable(std::string& s, const Model::Variable& v, const std::string& header)
{
    s += "\n[" + header + "]\nName='" + v.name + "'\nRange=[" + FuzzyText::number(v.lo) + " " +
         FuzzyText::number(v.hi) + "]\nNumMFs=" + num(int(v.terms.size())) + "\n";
    for (std::size_t k = 0; k < v.terms.size(); ++k) {
        const auto& t = v.terms[k];
        s += "MF" + num(int(k + 1)) + "='" + t.name + "':'" + t.type + "',[";
        for (std::size_t i = 0; i < t.params.size(); ++i) s += (i ? " " : "") + FuzzyText::number(t.params[i]);
        s += "]\n";
    }
}

}  // namespace

std::string FisFormat::write(const FuzzySystemModel& m)
{
    std::string s = "[System]\nName='" + m.name +
                    "'\nType='sugeno'\nVersion=2.0\nNumInputs=" + num(int(m.inputs.size())) +
                    "\nNumOutputs=" + num(int(m.outputs.size())) + "\nNumRules=" + num(int(m.rules.size())) +
                    "\nAndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtaver'\n";
    for (std::size_t i = 0; i < m.inputs.size(); ++i) writeVariable(s, m.inputs[i], "Input" + num(int(i + 1)));
    for (std::size_t i = 0; i < m.outputs.size(); ++i) writeVariable(s, m.outputs[i], "Output" + num(int(i + 1)));
    s += "\n[Rules]\n";
    for (const auto& r : m.rules)
        s += num(r.input + 1) + ", " + num(r.output + 1) + " (" + FuzzyText::number(r.weight) + ") : 1\n";
    return s;
}

std::variant<FuzzySystemModel, FuzzyFileProblem> FisFormat::read(std::string_view text)
{
    try {
        const auto all = sections(text);
        Model m;
        m.format = FuzzyFileFormat::Fis;
        const Section* system = nullptr;
        const Section* rules = nullptr;
        std::map<int, const Section*> inputs, outputs;
        for (const auto& s : all) {
            if (s.name == "System")
                system = &s;
            else if (s.name == "Rules")
                rules = &s;
            else if (int k = numbered(s.name, "Input"))
                inputs[k] = &s;
            else if (int k2 = numbered(s.name, "Output"))
                outputs[k2] = &s;
            else
                refuse(s.line, "unknown section [" + s.name + "]");
        }
        if (!system) refuse(0, "the file has no [System] section: it is not a .fis file");
        std::map<std::string, const Entry*> sys;
        for (const Entry& e : system->entries) {
            static const char* known[] = {"Name",      "Type",     "Version",   "NumInputs", "NumOutputs",  "NumRules",
                                          "AndMethod", "OrMethod", "ImpMethod", "AggMethod", "DefuzzMethod"};
            bool ok = false;
            for (const char* k : known) ok = ok || e.key == k;
            if (!ok) refuse(e.line, "[System] has an unknown key " + q(e.key));
            if (sys.count(e.key)) refuse(e.line, e.key + " is given twice in [System]");
            sys[e.key] = &e;
        }
        for (const char* k : {"Type", "NumInputs", "NumOutputs", "NumRules", "DefuzzMethod"})
            if (!sys.count(k)) refuse(system->line, std::string("[System] has no ") + k);
        if (sys.count("Name")) m.name = unquote(*sys["Name"]);
        const std::string type = unquote(*sys["Type"]), defuzz = unquote(*sys["DefuzzMethod"]);
        const int defuzzLine = sys["DefuzzMethod"]->line;
        if (type == "mamdani")
            refuse(defuzzLine, "defuzzifier " + q(defuzz) +
                                   " of a Mamdani system is not centre-average: the lab's fuzzy gain is a Sugeno "
                                   "system with constant outputs (Type='sugeno', DefuzzMethod='wtaver')");
        if (type != "sugeno") refuse(sys["Type"]->line, "Type=" + q(type) + " is neither 'sugeno' nor 'mamdani'");
        if (defuzz != "wtaver")
            refuse(defuzzLine, "defuzzifier " + q(defuzz) +
                                   " is not centre-average: the lab's is 'wtaver', the weighted average of the "
                                   "constant outputs");

        const auto collect = [&](const std::map<int, const Section*>& found, const char* key, const char* stem,
                                 std::vector<Model::Variable>& into) {
            const int declared = whole(*sys[key]);
            for (int k = 1; k <= int(found.size()); ++k)
                if (!found.count(k)) refuse(system->line, std::string("the file has no [") + stem + num(k) + "]");
            if (declared != int(found.size()))
                refuse(sys[key]->line, std::string(key) + "=" + num(declared) + " but the file has " +
                                           num(int(found.size())) + " [" + stem + "] sections");
            for (const auto& [k, s] : found)
                into.push_back(variable(*s, std::string(stem == std::string("Input") ? "input " : "output ") + num(k)));
        };
        collect(inputs, "NumInputs", "Input", m.inputs);
        collect(outputs, "NumOutputs", "Output", m.outputs);

        const int numRules = whole(*sys["NumRules"]);
        m.rulesLine = rules ? rules->line : system->line;
        if (rules)
            for (const auto& [l, line] : rules->raw)
                m.rules.push_back(rule(l, line, m.inputs.size(), m.outputs.size()));
        if (numRules != int(m.rules.size()))
            refuse(sys["NumRules"]->line,
                   "NumRules=" + num(numRules) + " but [Rules] lists " + num(int(m.rules.size())) + " rules");
        return m;
    } catch (const Refusal& r) {
        return FuzzyFileProblem{r.line, r.message};
    }
}

}  // namespace hsmc::core
