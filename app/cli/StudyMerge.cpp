// SPDX-License-Identifier: MIT
#include "StudyMerge.h"

#include "CliCommands.h"
#include "Console.h"
#include "StudyFinalFiles.h"
#include "StudyRunsCsv.h"
#include "StudyShards.h"

#include "BoundedReader.h"
#include "Preset.h"
#include "StudyFile.h"

#include <QCommandLineParser>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

#include <map>
#include <set>

namespace hsmc::app {

namespace {

int usage(const QString& m)
{
    Console::err("hsmc-cli: " + m + "\nTry 'hsmc-cli study merge --help'.\n");
    return kExitUsage;
}

int fail(int code, const QString& m)
{
    Console::err("hsmc-cli: " + m + '\n');
    return code;
}

// A row is at most a few hundred bytes; a study at most kMaxStudyCells rows.
constexpr qint64 kMaxShardBytes = qint64{1024} * static_cast<qint64>(core::kMaxStudyCells);

struct Shard {
    QString path;
    ShardId id;
    QByteArray hash;
    QByteArray bytes;
};

QString joined(const std::set<long long>& ks)
{
    QStringList t;
    for (const long long k : ks) t << QString::number(k);
    return t.join(QStringLiteral(", "));
}

}  // namespace

int StudyMerge::run(const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Merge a study's shards: reads DIR/shards/shard-K-of-N.csv from every input folder (written by\n"
        "'hsmc-cli study STUDY --shard K/N --out DIR') and, when they are every shard 0 … N−1 of one\n"
        "study exactly once, writes into --out exactly the files 'hsmc-cli study STUDY --out DIR' writes.\n"
        "Otherwise it names the missing or duplicated shards, writes nothing and exits with 2.");
    p.addHelpOption();
    p.addPositionalArgument("DIR…", "The folders holding the shards (usually the study's one --out folder).");
    QCommandLineOption outOpt{"out", "Output folder (required; may be an input folder).", "DIR"};
    QCommandLineOption metricOpt{"metric",
                                 "The map's metric, as for 'hsmc-cli study' (default: the study's colour_by).", "ID"};
    p.addOptions({outOpt, metricOpt});
    if (!p.parse(QStringList{"hsmc-cli study merge"} + args)) return usage(p.errorText());
    if (p.isSet("help")) return Console::out(p.helpText()) ? kExitOk : kExitIo;
    if (p.positionalArguments().isEmpty()) return usage("at least one folder of shards is required");
    if (!p.isSet(outOpt) || p.value(outOpt).isEmpty()) return usage("--out DIR is required");
    const QString out = p.value(outOpt);

    // The input folders, each once (the same folder named twice holds no second copy of a shard).
    QStringList dirs;
    for (const QString& d : p.positionalArguments()) {
        const QFileInfo info(d);
        if (!info.isDir()) return fail(kExitUsage, QStringLiteral("%1 is not a folder (nothing written)").arg(d));
        if (!dirs.contains(info.canonicalFilePath())) dirs << info.canonicalFilePath();
    }

    std::vector<Shard> shards;
    static const QRegularExpression name(QStringLiteral("^shard-(\\d+)-of-(\\d+)\\.csv$"));
    io::BoundedReader::Limits limits;
    limits.maxBytes = kMaxShardBytes;
    limits.what = QStringLiteral("a study shard");
    for (const QString& d : dirs) {
        const QDir sd(QDir(d).filePath(QStringLiteral("shards")));
        for (const QString& f : sd.entryList({QStringLiteral("shard-*-of-*.csv")}, QDir::Files, QDir::Name)) {
            const auto m = name.match(f);
            if (!m.hasMatch()) continue;
            QString error;
            const auto bytes = io::BoundedReader::read(sd.filePath(f), limits, &error);
            if (!bytes) return fail(kExitIo, error + QStringLiteral(" (nothing written)"));
            const qsizetype end = bytes->indexOf('\n');
            const auto first = StudyShards::readFirstLine(bytes->left(end + 1));
            if (end < 0 || !first || first->first.k != m.captured(1).toLongLong() ||
                first->first.n != m.captured(2).toLongLong())
                return fail(kExitUsage, QStringLiteral("%1 is not a shard file of hsmc-cli study (its first line does "
                                                       "not name shard %2 of %3); nothing written")
                                            .arg(sd.filePath(f), m.captured(1), m.captured(2)));
            shards.push_back({sd.filePath(f), first->first, first->second, *bytes});
        }
    }
    if (shards.empty())
        return fail(
            kExitUsage,
            QStringLiteral("no shard files (shards/shard-K-of-N.csv) in %1; nothing written").arg(dirs.join(", ")));

    std::map<QByteArray, QStringList> byHash;
    std::map<long long, QStringList> byCount;
    for (const Shard& s : shards) {
        byHash[s.hash] << s.path;
        byCount[s.id.n] << s.path;
    }
    if (byHash.size() > 1) {
        QString list;
        for (const auto& [h, paths] : byHash)
            list += QStringLiteral("\n  study %1…: %2").arg(QString::fromLatin1(h.left(12)), paths.join(", "));
        return fail(
            kExitUsage,
            QStringLiteral("the shards are of %1 different studies; nothing written:%2").arg(byHash.size()).arg(list));
    }
    if (byCount.size() > 1) {
        QString list;
        for (const auto& [n, paths] : byCount) list += QStringLiteral("\n  of %1: %2").arg(n).arg(paths.join(", "));
        return fail(
            kExitUsage,
            QStringLiteral("the shards split the study in different numbers of shards; nothing written:%1").arg(list));
    }
    const QByteArray hash = byHash.begin()->first;
    const long long n = byCount.begin()->first;

    std::map<long long, QStringList> byK;
    for (const Shard& s : shards) byK[s.id.k] << s.path;
    std::set<long long> missing, duplicated;
    for (long long k = 0; k < n; ++k)
        if (!byK.count(k)) missing.insert(k);
    QString copies;
    for (const auto& [k, paths] : byK)
        if (paths.size() > 1) {
            duplicated.insert(k);
            copies += QStringLiteral("\n  shard %1: %2").arg(k).arg(paths.join(", "));
        }
    if (!missing.empty() || !duplicated.empty()) {
        QString m;
        if (!missing.empty()) m += QStringLiteral("missing shards: %1 of %2\n").arg(joined(missing)).arg(n);
        if (!duplicated.empty())
            m += QStringLiteral("duplicated shards: %1 of %2 (each must be in one folder only):%3\n")
                     .arg(joined(duplicated))
                     .arg(n)
                     .arg(copies);
        Console::err(
            QStringLiteral("hsmc-cli: the shards in %1 (a study in %2 shards) cannot be merged; nothing written\n")
                .arg(dirs.join(", "))
                .arg(n) +
            m);
        return kExitUsage;
    }

    // The study itself: a study.json of these shards' hash in an input folder.
    std::optional<io::StudyDocument> doc;
    QByteArray canonical;
    for (const QString& d : dirs) {
        const QString path = QDir(d).filePath(QStringLiteral("study.json"));
        if (!QFileInfo::exists(path)) continue;
        io::BoundedReader::Limits sl;
        sl.maxBytes = io::kMaxStudyBytes + io::kMaxPresetBytes;
        sl.what = QStringLiteral("a study");
        QString error;
        const auto bytes = io::BoundedReader::read(path, sl, &error);
        if (!bytes || QCryptographicHash::hash(*bytes, QCryptographicHash::Sha256).toHex() != hash) continue;
        auto loaded = io::studyFromJson(*bytes);
        if (!loaded.study) return fail(kExitUsage, path + ": " + loaded.error + QStringLiteral(" (nothing written)"));
        doc = std::move(loaded.study);
        canonical = *bytes;
        break;
    }
    if (!doc)
        return fail(kExitUsage, QStringLiteral("no input folder holds the shards' study.json (study sha256 %1); "
                                               "nothing written")
                                    .arg(QString::fromLatin1(hash)));
    const core::StudySpec& spec = doc->spec;
    const QString metricId = p.isSet(metricOpt) ? p.value(metricOpt) : doc->colourBy;
    const auto metric = core::metricFromId(metricId.toStdString());
    if (!metric) return usage("--metric: '" + metricId + "' is not a metric of a study");

    // Every row: its shard's cell, once.
    const QByteArray header = io::StudyRunsCsv::header(spec);
    std::map<std::size_t, core::CellResult> cells;
    for (const Shard& s : shards) {
        const qsizetype start = s.bytes.indexOf('\n') + 1;
        if (s.bytes.mid(start, header.size()) != header)
            return fail(kExitUsage,
                        QStringLiteral("%1: its column header is not the study's; nothing written").arg(s.path));
        const QList<QByteArray> rows = s.bytes.mid(start + header.size()).split('\n');
        int line = 2;
        for (const QByteArray& row : rows) {
            ++line;
            if (row.isEmpty()) continue;
            QString why;
            auto cell = io::StudyRunsCsv::parse(spec, row, &why);
            if (!cell)
                return fail(kExitUsage,
                            QStringLiteral("%1, line %2: %3; nothing written").arg(s.path).arg(line).arg(why));
            if (!StudyShards::holds(s.id, cell->index))
                return fail(kExitUsage, QStringLiteral("%1, line %2: cell %3 is not in shard %4 of %5; nothing written")
                                            .arg(s.path)
                                            .arg(line)
                                            .arg(cell->index)
                                            .arg(s.id.k)
                                            .arg(s.id.n));
            const std::size_t index = cell->index;
            if (!cells.emplace(index, std::move(*cell)).second)
                return fail(
                    kExitUsage,
                    QStringLiteral("%1, line %2: cell %3 twice; nothing written").arg(s.path).arg(line).arg(index));
        }
    }
    const std::size_t total = core::cellCount(spec);
    if (cells.size() != total) {
        QStringList absent;
        for (std::size_t i = 0; i < total && absent.size() < 10; ++i)
            if (!cells.count(i)) absent << QString::number(i);
        return fail(kExitUsage, QStringLiteral("the shards hold %1 of the study's %2 cells (missing: %3%4); nothing "
                                               "written")
                                    .arg(cells.size())
                                    .arg(total)
                                    .arg(absent.join(", "))
                                    .arg(total - cells.size() > 10 ? QStringLiteral(", …") : QString()));
    }

    QString error;
    if (!StudyFinalFiles::folderIsFree(out, canonical, &error)) return fail(kExitUsage, error);
    std::vector<core::CellResult> results;
    results.reserve(cells.size());
    for (auto& [index, cell] : cells) results.push_back(std::move(cell));
    if (!StudyFinalFiles::write(*doc, canonical, results, *metric, out, &error)) return fail(kExitIo, error);
    return Console::out(QStringLiteral("merged %1 shards; ").arg(n) + StudyFinalFiles::report(*doc, results, out))
               ? kExitOk
               : kExitIo;
}

}  // namespace hsmc::app
