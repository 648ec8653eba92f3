// SPDX-License-Identifier: MIT
#include "TuneMerge.h"

#include "CliCommands.h"
#include "Console.h"

#include "BoundedReader.h"
#include "SafeFile.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QLocale>
#include <QRegularExpression>

#include <cmath>
#include <limits>
#include <optional>

namespace hsmc::app {

namespace {

int usage(const QString& m)
{
    Console::err("hsmc-cli: " + m + "\nTry 'hsmc-cli tune merge --help'.\n");
    return kExitUsage;
}

int fail(int code, const QString& m)
{
    Console::err("hsmc-cli: " + m + '\n');
    return code;
}

// A tuning writes one row per evaluation: a generous bound for a budget of a million.
constexpr qint64 kMaxCsvBytes = qint64{1} << 30;

struct Csv {
    QList<QByteArray> header;
    std::vector<QList<QByteArray>> rows;
    std::vector<QByteArray> lines;  ///< each row's text, as read
};

std::optional<QByteArray> readAll(const QString& path, qint64 max, QString* error)
{
    io::BoundedReader::Limits limits;
    limits.maxBytes = max;
    limits.what = QStringLiteral("a tuning's file");
    return io::BoundedReader::read(path, limits, error);
}

std::optional<Csv> readCsv(const QString& path, QString* error)
{
    const auto bytes = readAll(path, kMaxCsvBytes, error);
    if (!bytes) return std::nullopt;
    Csv c;
    const QList<QByteArray> lines = bytes->split('\n');
    c.header = lines.value(0).split(',');
    for (qsizetype i = 1; i < lines.size(); ++i) {
        if (lines[i].isEmpty()) continue;
        const QList<QByteArray> f = lines[i].split(',');
        if (f.size() != c.header.size()) {
            *error = QStringLiteral("%1, line %2: %3 fields, expected %4")
                         .arg(path)
                         .arg(i + 1)
                         .arg(f.size())
                         .arg(c.header.size());
            return std::nullopt;
        }
        c.rows.push_back(f);
        c.lines.push_back(lines[i]);
    }
    return c;
}

std::optional<double> number(const QByteArray& t)
{
    bool ok = false;
    const double v = QLocale::c().toDouble(QString::fromLatin1(t), &ok);
    return ok ? std::optional{v} : std::nullopt;
}

struct Restart {
    QString dir;
    QString seed;
    QString algorithm;
    std::size_t evaluations = 0;
    double best = std::numeric_limits<double>::infinity();
    QByteArray tuned;
    std::optional<Csv> pareto;
    QString problem;            ///< the tuning problem as report.md states it: runs, draws and cost terms
    QList<QByteArray> columns;  ///< evaluations.csv's header
};

std::optional<Restart> readRestart(const QString& dir, QString* error)
{
    const QDir d(dir);
    QStringList absent;
    for (const char* f : {"tuned.json", "evaluations.csv", "report.md"})
        if (!QFileInfo::exists(d.filePath(f))) absent << f;
    if (!absent.isEmpty()) {
        *error =
            QStringLiteral("%1 is not a finished tuning: it has no %2").arg(dir, absent.join(QStringLiteral(", ")));
        return std::nullopt;
    }
    Restart r;
    r.dir = dir;
    const auto tuned = readAll(d.filePath("tuned.json"), qint64{1} << 20, error);
    if (!tuned) return std::nullopt;
    r.tuned = *tuned;
    const auto report = readAll(d.filePath("report.md"), qint64{1} << 20, error);
    if (!report) return std::nullopt;
    static const QRegularExpression line(QStringLiteral("^- algorithm: ([a-z0-9]+),.* seed (\\d+)$"),
                                         QRegularExpression::MultilineOption);
    const auto m = line.match(QString::fromUtf8(*report));
    if (!m.hasMatch()) {
        *error = QStringLiteral("%1: report.md does not name the algorithm and seed of hsmc-cli tune").arg(dir);
        return std::nullopt;
    }
    // Costs compare only between restarts of one problem: the same runs, draws and weighted terms
    // (nsga2's cost is the sum of its objectives, so it compares with a single-objective restart's).
    static const QRegularExpression runs(QStringLiteral("^- (runs of .*)$"), QRegularExpression::MultilineOption);
    static const QRegularExpression costLine(QStringLiteral("^- cost: (.*?) \\("), QRegularExpression::MultilineOption);
    const QString text = QString::fromUtf8(*report);
    const auto mr = runs.match(text);
    const auto mc = costLine.match(text);
    if (!mr.hasMatch() || !mc.hasMatch()) {
        *error = QStringLiteral("%1: report.md does not state the runs and the cost of hsmc-cli tune").arg(dir);
        return std::nullopt;
    }
    r.problem = mr.captured(1) + "; cost " + mc.captured(1);
    r.algorithm = m.captured(1);
    r.seed = m.captured(2);
    const auto evaluations = readCsv(d.filePath("evaluations.csv"), error);
    if (!evaluations) return std::nullopt;
    const qsizetype cost = evaluations->header.indexOf("cost");
    if (cost < 0 || evaluations->rows.empty()) {
        *error = QStringLiteral("%1: evaluations.csv has no cost column or no evaluation").arg(dir);
        return std::nullopt;
    }
    r.columns = evaluations->header;
    r.evaluations = evaluations->rows.size();
    for (const auto& row : evaluations->rows) {
        const auto v = number(row[cost]);
        if (!v) {
            *error = QStringLiteral("%1: evaluations.csv: '%2' is not a cost").arg(dir, QString(row[cost]));
            return std::nullopt;
        }
        if (*v < r.best) r.best = *v;
    }
    if (QFileInfo::exists(d.filePath("pareto.csv"))) {
        r.pareto = readCsv(d.filePath("pareto.csv"), error);
        if (!r.pareto) return std::nullopt;
    }
    return r;
}

QString shortNum(double v)
{
    return QString::number(v, 'g', 6);
}

}  // namespace

std::vector<std::size_t> TuneMerge::nonDominated(const std::vector<std::vector<double>>& points)
{
    const auto dominates = [](const std::vector<double>& a, const std::vector<double>& b) {
        bool better = false;
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (!(a[i] <= b[i])) return false;
            better = better || a[i] < b[i];
        }
        return better;
    };
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < points.size(); ++i) {
        bool dominated = false;
        for (std::size_t j = 0; j < points.size() && !dominated; ++j)
            dominated = j != i && dominates(points[j], points[i]);
        if (!dominated) kept.push_back(i);
    }
    return kept;
}

int TuneMerge::run(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Merge independent restarts of 'hsmc-cli tune' (each with its own --seed or --algorithm, into its\n"
        "own folder): writes into --out tuned.json (the restart of the lowest best cost), pareto.csv (the\n"
        "non-dominated points of the union of the restarts' fronts, when some restart ran nsga2),\n"
        "restarts.csv (folder, seed, algorithm, evaluations and best cost of each) and report.md. A\n"
        "restart folder without tuned.json, evaluations.csv or report.md is named and nothing is written.");
    p.addHelpOption();
    p.addPositionalArgument("DIR…", "The restarts' folders (e.g. DIR/restarts/*).");
    QCommandLineOption outOpt{"out", "Output folder (required; not one of the restarts').", "DIR"};
    p.addOption(outOpt);
    if (!p.parse(QStringList{"hsmc-cli tune merge"} + args)) return usage(p.errorText());
    if (p.isSet("help")) return Console::out(p.helpText()) ? kExitOk : kExitIo;
    if (p.positionalArguments().isEmpty()) return usage("at least one restart folder is required");
    if (!p.isSet(outOpt) || p.value(outOpt).isEmpty()) return usage("--out DIR is required");
    const QString out = p.value(outOpt);
    const QString outCanonical = QFileInfo(out).canonicalFilePath();

    std::vector<Restart> restarts;
    QStringList problems;
    for (const QString& dir : p.positionalArguments()) {
        if (!outCanonical.isEmpty() && QFileInfo(dir).canonicalFilePath() == outCanonical)
            return usage(
                QStringLiteral("--out %1 is one of the restarts: its tuned.json would be overwritten").arg(out));
        QString error;
        auto r = readRestart(dir, &error);
        if (!r)
            problems << error;
        else
            restarts.push_back(std::move(*r));
    }
    if (!problems.isEmpty())
        return fail(kExitUsage, problems.join(QStringLiteral("\nhsmc-cli: ")) + "\nnothing written");

    for (const Restart& r : restarts)
        if (r.problem != restarts.front().problem || r.columns != restarts.front().columns)
            return fail(kExitUsage,
                        QStringLiteral("%1 and %2 tuned different problems, their costs do not compare (%3 against %4, "
                                       "or other free parameters); nothing written")
                            .arg(restarts.front().dir, r.dir, restarts.front().problem, r.problem));
    std::size_t best = 0;
    for (std::size_t i = 1; i < restarts.size(); ++i)
        if (restarts[i].best < restarts[best].best) best = i;

    // The union of the fronts: every front must measure the same objectives.
    std::optional<QList<QByteArray>> header;
    std::vector<std::vector<double>> points;
    std::vector<std::pair<std::size_t, std::size_t>> origin;  // restart, row
    for (std::size_t i = 0; i < restarts.size(); ++i) {
        if (!restarts[i].pareto) continue;
        const Csv& c = *restarts[i].pareto;
        if (header && *header != c.header)
            return fail(kExitUsage,
                        QStringLiteral("%1/pareto.csv has other columns than %2/pareto.csv (another cost or "
                                       "other free parameters); nothing written")
                            .arg(restarts[i].dir, restarts[origin.front().first].dir));
        header = c.header;
        std::vector<qsizetype> objectives;
        for (qsizetype k = 0; k < c.header.size(); ++k)
            if (c.header[k].startsWith("objective_")) objectives.push_back(k);
        for (std::size_t r = 0; r < c.rows.size(); ++r) {
            std::vector<double> point;
            for (const qsizetype k : objectives) {
                const auto v = number(c.rows[r][k]);
                if (!v)
                    return fail(kExitUsage, QStringLiteral("%1/pareto.csv, line %2: '%3' is not a number")
                                                .arg(restarts[i].dir)
                                                .arg(r + 2)
                                                .arg(QString(c.rows[r][k])));
                point.push_back(*v);
            }
            points.push_back(point);
            origin.emplace_back(i, r);
        }
    }

    const QDir d(out);
    if (!QDir().mkpath(out)) return fail(kExitIo, QStringLiteral("cannot create the folder %1").arg(out));
    QString error;
    if (!io::writeFileAtomically(d.filePath("tuned.json"), restarts[best].tuned, &error)) return fail(kExitIo, error);
    std::vector<std::size_t> front;
    if (header) {
        front = nonDominated(points);
        QByteArray csv = "restart," + header->join(',') + '\n';
        for (const std::size_t k : front)
            csv += restarts[origin[k].first].dir.toUtf8() + ',' +
                   restarts[origin[k].first].pareto->lines[origin[k].second] + '\n';
        if (!io::writeFileAtomically(d.filePath("pareto.csv"), csv, &error)) return fail(kExitIo, error);
    }
    QByteArray csv = "dir,seed,algorithm,evaluations,best_cost\n";
    QString table = "| restart | seed | algorithm | evaluations | best cost |\n|---|---:|---|---:|---:|\n";
    for (const Restart& r : restarts) {
        csv += r.dir.toUtf8() + ',' + r.seed.toUtf8() + ',' + r.algorithm.toUtf8() + ',' +
               QByteArray::number(static_cast<qulonglong>(r.evaluations)) + ',' + QByteArray::number(r.best, 'g', 17) +
               '\n';
        table += QStringLiteral("| %1 | %2 | %3 | %4 | %5 |\n")
                     .arg(r.dir, r.seed, r.algorithm)
                     .arg(r.evaluations)
                     .arg(shortNum(r.best));
    }
    if (!io::writeFileAtomically(d.filePath("restarts.csv"), csv, &error)) return fail(kExitIo, error);
    QString md =
        QStringLiteral(
            "# Tuning restarts merged\n\n%1 restarts; the best is %2 (seed %3, %4): best cost %5, "
            "its tuned.json is this folder's.\n\n")
            .arg(restarts.size())
            .arg(restarts[best].dir, restarts[best].seed, restarts[best].algorithm, shortNum(restarts[best].best));
    md += table;
    if (header)
        md += QStringLiteral("\npareto.csv: %1 non-dominated points of the %2 on the restarts' fronts.\n")
                  .arg(front.size())
                  .arg(points.size());
    if (!io::writeFileAtomically(d.filePath("report.md"), md.toUtf8(), &error)) return fail(kExitIo, error);
    return Console::out(QStringLiteral("merged %1 restarts into %2: the best is %3, best cost %4\n")
                            .arg(restarts.size())
                            .arg(out, restarts[best].dir, shortNum(restarts[best].best)))
               ? kExitOk
               : kExitIo;
}

}  // namespace hsmc::app
