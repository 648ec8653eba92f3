// SPDX-License-Identifier: MIT
#include "FuzzyCommand.h"

#include "CliCommands.h"  // exit codes

#include "io/FuzzyGainFiles.h"
#include "io/ParseList.h"
#include "model/Format.h"
#include "sim/Scenario.h"

#include "Preset.h"

#include <QCommandLineParser>
#include <QTextStream>

#include <cstdio>
#include <optional>

namespace hsmc::app {

namespace {

int fail(int code, const QString& message)
{
    QTextStream(stderr) << "hsmc-cli fuzzy: " << message << '\n';
    return code;
}

int usage(const QString& message)
{
    return fail(kExitUsage, message + "\nTry 'hsmc-cli fuzzy --help'.");
}

const char* kHelp =
    "Usage: hsmc-cli fuzzy export [options] --out FILE\n"
    "       hsmc-cli fuzzy import FILE\n\n"
    "HRFSMC's fuzzy switching gain eta(S_n) as a MATLAB .fis or a fuzzylite .fll file: a Sugeno system\n"
    "with input Sn (sets A..G peaking at S_scale*p_j, shoulders to infinity at both ends), output eta\n"
    "(constants k1*y_j), the rules 'if Sn is X then eta is X' and the weighted average, which is the\n"
    "lab's centre-average. The input range is [-S_scale, S_scale], the output range [0, k1]. See the\n"
    "lab's Help > Method, section 6.\n\n"
    "import reads a file with that structure back and prints its parameters; any other structure is\n"
    "refused, naming the line and what differs (exit code 2).\n\n"
    "Exit codes: 0 success, 1 the file could not be written, 2 bad input.\n";

struct Gain {
    core::FuzzyParams fuzzy{};
    double sScale = 1.0;
};

// Options applied in order: the preset's HRFSMC lane, --gains, then --k1, --s-scale, --peaks, --centres.
std::optional<Gain> gainFromOptions(const QCommandLineParser& p, QString& error)
{
    // Without a preset: the lab's default gain (the paper's case, k1 = 0.01, S_scale = 1).
    core::Scenario base = core::Scenario::paper("pendubot");
    core::ControllerParams params = base.lanes[core::findLane(base, "hrfsmc").value_or(0)].params;
    if (p.isSet("preset")) {
        const auto loaded = io::loadPreset(p.value("preset"));
        if (!loaded.ok()) {
            error = "--preset " + p.value("preset") + ": " + loaded.error;
            return std::nullopt;
        }
        const auto lane = core::findLane(*loaded.scenario, "hrfsmc");
        if (!lane) {
            error = "--preset " + p.value("preset") + ": the preset has no HRFSMC lane";
            return std::nullopt;
        }
        params = loaded.scenario->lanes[*lane].params;
    }
    const auto set = [&](const std::string& name, double v) {
        if (!error.isEmpty()) return;
        if (auto refused = core::setParameter(params, name, v)) error = QString::fromStdString(*refused);
    };
    if (p.isSet("gains")) {
        std::string why;
        const auto list = core::parseAssignments(p.value("gains").toStdString(), why);
        if (!list) error = "--gains: " + QString::fromStdString(why);
        for (const auto& [name, value] : list ? *list : decltype(list)::value_type{}) {
            const bool fuzzy = name == "k1" || name == "s_scale" ||
                               ((name[0] == 'p' || name[0] == 'y') && core::getParameter(params, name));
            if (!fuzzy) {
                error = QString("--gains: '%1' is not a parameter of the fuzzy gain (k1, s_scale, p1..p7, y1..y7)")
                            .arg(QString::fromStdString(name));
                break;
            }
            set(name, value);
            if (!error.isEmpty()) {
                error = "--gains: " + error;
                break;
            }
        }
    }
    for (const char* name : {"k1", "s-scale"}) {
        if (!p.isSet(name) || !error.isEmpty()) continue;
        const auto v = core::parseNumber(p.value(name).toStdString());
        if (!v)
            error = QString("--%1: '%2' is not a finite number").arg(name, p.value(name));
        else
            set(std::string(name) == "k1" ? "k1" : "s_scale", *v);
    }
    for (const char* name : {"peaks", "centres"}) {
        if (!p.isSet(name) || !error.isEmpty()) continue;
        std::string why;
        const auto list = core::parseNumberList(p.value(name).toStdString(), why);
        if (!list || list->size() != std::size_t(core::kFuzzySets)) {
            error = QString("--%1: %2")
                        .arg(name, list ? QString("give 7 numbers, one per set A..G") : QString::fromStdString(why));
            continue;
        }
        // All seven at once: moving one peak at a time could pass a neighbour on the way.
        core::ControllerParams candidate = params;
        auto& target = std::string(name) == "peaks" ? candidate.fuzzy.peaks : candidate.fuzzy.centres;
        std::copy(list->begin(), list->end(), target.begin());
        if (auto refused = core::validate(candidate))
            error = QString("--%1: ").arg(name) + QString::fromStdString(*refused);
        else
            params = candidate;
    }
    if (!error.isEmpty()) return std::nullopt;
    return Gain{params.fuzzy, params.sScale};
}

int cmdExport(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "hsmc-cli fuzzy export: write HRFSMC's fuzzy gain as a .fis or .fll file (how: hsmc-cli fuzzy --help).\n"
        "The gain is the lab's default (k1 = 0.01, S_scale = 1, Table 1's sets), or a preset's, changed by the\n"
        "options in the order listed.");
    p.addHelpOption();
    p.addOptions({
        {"preset", "Take the gain from a preset's HRFSMC lane (a file or :/presets/NAME.json).", "FILE"},
        {"gains", "k1, s_scale, p1..p7, y1..y7 as name=value,… (after --preset).", "LIST"},
        {"k1", "Post-processing gain k1 > 0 (default 0.01).", "K"},
        {"s-scale", "S_scale > 0: z = S_n / S_scale (default 1).", "S"},
        {"peaks", "The seven peaks p1..p7 on z, increasing (default -1,-0.667,-0.333,0,0.333,0.667,1).", "a,…"},
        {"centres", "The seven output centres y1..y7 (default 1,0.667,0.333,0,0.333,0.667,1).", "a,…"},
        {"format", "fis (MATLAB) or fll (fuzzylite); default: the suffix of --out.", "F"},
        {"out", "The file to write, or - for standard output (required).", "FILE"},
    });
    if (!p.parse(QStringList{"hsmc-cli fuzzy export"} + args)) return usage(p.errorText());
    if (p.isSet("help")) {
        QTextStream(stdout) << p.helpText();
        return kExitOk;
    }
    if (!p.positionalArguments().isEmpty())
        return usage("unexpected argument '" + p.positionalArguments().first() + "'");
    if (!p.isSet("out")) return usage("--out is required (a .fis or .fll file, or - for standard output)");
    const QString out = p.value("out");
    std::optional<core::FuzzyFileFormat> format;
    if (p.isSet("format")) {
        format = core::FuzzyGainFile::formatFromName(p.value("format").toStdString());
        if (!format) return usage("--format: '" + p.value("format") + "' is not fis or fll");
    } else if (out != "-") {
        format = io::FuzzyGainFiles::formatOf(out);
    }
    if (!format) return usage("--format is required (fis or fll) when --out has no .fis or .fll suffix");

    QString error;
    const auto gain = gainFromOptions(p, error);
    if (!gain) return usage(error);
    if (out == "-") {
        std::string why;
        const auto text = core::FuzzyGainFile::write(gain->fuzzy, gain->sScale, *format, &why);
        if (!text) return usage(QString::fromStdString(why));
        if (std::fwrite(text->data(), 1, text->size(), stdout) != text->size() || std::fflush(stdout) != 0)
            return fail(kExitIo, "could not write to standard output");
        return kExitOk;
    }
    if (!io::FuzzyGainFiles::save(out, gain->fuzzy, gain->sScale, *format, &error)) return fail(kExitIo, error);
    QTextStream(stdout) << "wrote " << out << " (" << QString::fromLatin1(core::FuzzyGainFile::name(*format).data())
                        << ", S_scale = " << QString::fromStdString(core::num(gain->sScale))
                        << ", k1 = " << QString::fromStdString(core::num(gain->fuzzy.k1)) << ")\n";
    return kExitOk;
}

int cmdImport(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "hsmc-cli fuzzy import FILE: read a .fis or .fll file with the lab's structure and print its\n"
        "parameters, and a --gains list for 'hsmc-cli run'; another structure is refused (exit code 2).");
    p.addHelpOption();
    p.addPositionalArgument("FILE", "A .fis or .fll file with the lab's structure.");
    if (!p.parse(QStringList{"hsmc-cli fuzzy import"} + args)) return usage(p.errorText());
    if (p.isSet("help")) {
        QTextStream(stdout) << p.helpText();
        return kExitOk;
    }
    if (p.positionalArguments().size() != 1) return usage("import takes one file");
    const QString path = p.positionalArguments().first();
    QString error;
    const auto got = io::FuzzyGainFiles::load(path, &error);
    if (!got.ok()) return fail(kExitUsage, error);

    core::ControllerParams params;
    params.fuzzy = got.fuzzy;
    params.sScale = got.sScale;
    QTextStream out(stdout);
    out << path << ": the lab's fuzzy gain\n";
    QStringList gains;
    for (const std::string& name : core::parameterNames(1)) {
        if (name != "k1" && name != "s_scale" && name[0] != 'p' && name[0] != 'y') continue;
        const std::string v = core::num(*core::getParameter(params, name));
        out << QString::fromStdString(name).leftJustified(8) << ' ' << QString::fromStdString(v) << '\n';
        gains << QString::fromStdString(name + "=" + v);
    }
    out << "--gains " << gains.join(',') << '\n';
    return kExitOk;
}

}  // namespace

int cmdFuzzy(const QStringList& args)
{
    if (args.isEmpty() || args.first() == "-h" || args.first() == "--help" || args.first() == "help") {
        QTextStream(args.isEmpty() ? stderr : stdout) << kHelp;
        return args.isEmpty() ? kExitUsage : kExitOk;
    }
    if (args.first() == "export") return cmdExport(args.mid(1));
    if (args.first() == "import") return cmdImport(args.mid(1));
    return usage("unknown subcommand '" + args.first() + "' (export or import)");
}

}  // namespace hsmc::app
