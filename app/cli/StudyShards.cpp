// SPDX-License-Identifier: MIT
#include "StudyShards.h"

#include "CliCommands.h"
#include "Console.h"
#include "OptionValues.h"
#include "StudyCellRun.h"
#include "StudyFinalFiles.h"
#include "StudyRunsCsv.h"

#include "BoundedReader.h"
#include "SafeFile.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

namespace hsmc::app {

namespace {

const QByteArray kPrefix = "# hsmc-lab study shard ";

int fail(int code, const QString& m)
{
    Console::err("hsmc-cli: " + m + '\n');
    return code;
}

QByteArray hashOf(const QByteArray& canonical)
{
    return QCryptographicHash::hash(canonical, QCryptographicHash::Sha256).toHex();
}

// The first line of a file (without reading the rest), or nullopt.
std::optional<QByteArray> firstLineOf(const QString& path)
{
    io::BoundedReader::Limits limits;
    limits.maxBytes = 4096;
    limits.what = QStringLiteral("a study shard's first line");
    limits.enough = [](const QByteArray& b) { return b.contains('\n'); };
    QString error;
    const auto bytes = io::BoundedReader::read(path, limits, &error);
    if (!bytes) return std::nullopt;
    const qsizetype end = bytes->indexOf('\n');
    return end < 0 ? *bytes : bytes->left(end + 1);
}

// Every shard file in dir/shards whose first line is not this study's: another study's shards are
// never mixed with these.
QStringList foreignShards(const QString& dir, const QByteArray& hash)
{
    QStringList foreign;
    const QDir shards(QDir(dir).filePath(QStringLiteral("shards")));
    static const QRegularExpression name(QStringLiteral("^shard-\\d+-of-\\d+\\.csv$"));
    for (const QString& f : shards.entryList({QStringLiteral("shard-*-of-*.csv")}, QDir::Files, QDir::Name)) {
        if (!name.match(f).hasMatch()) continue;
        const auto line = firstLineOf(shards.filePath(f));
        const auto read = line ? StudyShards::readFirstLine(*line) : std::nullopt;
        if (!read || read->second != hash) foreign << shards.filePath(f);
    }
    return foreign;
}

}  // namespace

std::optional<ShardId> StudyShards::parse(const QString& text, QString* why)
{
    const QStringList parts = text.split('/');
    const auto bad = [&](const QString& w) {
        *why = QStringLiteral("--shard: '%1' %2").arg(text, w);
        return std::nullopt;
    };
    if (parts.size() != 2) return bad(QStringLiteral("is not K/N (shard K of N, 0 ≤ K < N)"));
    const auto n = OptionValues::whole(parts[1], 1, static_cast<long long>(core::kMaxStudyCells));
    if (!n)
        return bad(QStringLiteral("does not have a whole number of shards N from 1 to %1").arg(core::kMaxStudyCells));
    const auto k = OptionValues::whole(parts[0], 0, *n - 1);
    if (!k) return bad(QStringLiteral("has no shard K from 0 to %1 (K counts from 0)").arg(*n - 1));
    return ShardId{*k, *n};
}

QString StudyShards::fileName(ShardId id)
{
    return QStringLiteral("shard-%1-of-%2.csv").arg(id.k).arg(id.n);
}

QString StudyShards::filePath(const QString& dir, ShardId id)
{
    return QDir(QDir(dir).filePath(QStringLiteral("shards"))).filePath(fileName(id));
}

QByteArray StudyShards::firstLine(const QByteArray& studyHash, ShardId id)
{
    return kPrefix + QByteArray::number(id.k) + " of " + QByteArray::number(id.n) + "; study sha256 " + studyHash +
           '\n';
}

std::optional<std::pair<ShardId, QByteArray>> StudyShards::readFirstLine(const QByteArray& line)
{
    static const QRegularExpression re(
        QStringLiteral("^# hsmc-lab study shard (\\d+) of (\\d+); study sha256 ([0-9a-f]{64})\\n$"));
    const auto m = re.match(QString::fromLatin1(line));
    if (!m.hasMatch()) return std::nullopt;
    bool okK = false, okN = false;
    const ShardId id{m.captured(1).toLongLong(&okK), m.captured(2).toLongLong(&okN)};
    if (!okK || !okN || id.n < 1 || id.k >= id.n) return std::nullopt;
    return std::pair{id, m.captured(3).toLatin1()};
}

int StudyShards::run(const io::StudyDocument& doc, const QString& dir, ShardId id, int threads)
{
    const QByteArray canonical = io::studyToJson(doc);
    const QByteArray hash = hashOf(canonical);
    QString error;
    if (!StudyFinalFiles::folderIsFree(dir, canonical, &error)) return fail(kExitUsage, error);
    const QStringList foreign = foreignShards(dir, hash);
    if (!foreign.isEmpty())
        return fail(kExitUsage, QStringLiteral("%1 holds shards of a different study (%2); nothing was changed — "
                                               "choose another --out folder")
                                    .arg(dir, foreign.join(QStringLiteral(", "))));
    const QString path = filePath(dir, id);
    if (QFileInfo::exists(path)) {
        // Only a complete shard has its file (and foreignShards checked it is this study's).
        return Console::out(QStringLiteral("shard %1 of %2 is already complete: %3\n").arg(id.k).arg(id.n).arg(path))
                   ? kExitOk
                   : kExitIo;
    }
    if (!QDir().mkpath(QFileInfo(path).path()))
        return fail(kExitIo, QStringLiteral("cannot create the folder %1").arg(QFileInfo(path).path()));

    const QString partialPath =
        QFileInfo(path).path() + QStringLiteral("/shard-%1-of-%2.partial.csv").arg(id.k).arg(id.n);
    std::vector<core::CellResult> results;
    const int code = StudyCellRun::run(
        doc.spec, hash, partialPath, [id](std::size_t i) { return holds(id, i); }, threads, &results);
    if (code != kExitOk) return code;

    const QString studyJson = QDir(dir).filePath(QStringLiteral("study.json"));
    if (!QFileInfo::exists(studyJson) && !io::writeFileAtomically(studyJson, canonical, &error))
        return fail(kExitIo, error);
    QByteArray bytes = firstLine(hash, id) + io::StudyRunsCsv::header(doc.spec);
    for (const auto& c : results) bytes += io::StudyRunsCsv::row(doc.spec, c);
    if (!io::writeFileAtomically(path, bytes, &error)) return fail(kExitIo, error);
    if (!QFile::remove(partialPath))
        Console::err(QStringLiteral("hsmc-cli: warning: %1 could not be removed\n").arg(partialPath));
    return Console::out(
               QStringLiteral("shard %1 of %2: %3 cells; wrote %4\n").arg(id.k).arg(id.n).arg(results.size()).arg(path))
               ? kExitOk
               : kExitIo;
}

int StudyShards::printMissing(const io::StudyDocument& doc, const QString& dir, long long n)
{
    const QByteArray canonical = io::studyToJson(doc);
    const QByteArray hash = hashOf(canonical);
    QString error;
    if (!StudyFinalFiles::folderIsFree(dir, canonical, &error)) return fail(kExitUsage, error);
    const QStringList foreign = foreignShards(dir, hash);
    if (!foreign.isEmpty())
        return fail(
            kExitUsage,
            QStringLiteral("%1 holds shards of a different study (%2)").arg(dir, foreign.join(QStringLiteral(", "))));
    QStringList missing;
    for (long long k = 0; k < n; ++k)
        if (!QFileInfo::exists(filePath(dir, {k, n}))) missing << QString::number(k);
    return Console::out(missing.join(',') + '\n') ? kExitOk : kExitIo;
}

}  // namespace hsmc::app
