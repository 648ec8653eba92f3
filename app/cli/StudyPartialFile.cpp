// SPDX-License-Identifier: MIT
#include "StudyPartialFile.h"

#include "StudyRunsCsv.h"

#include "BoundedReader.h"

#include <QFileInfo>

namespace hsmc::app {

namespace {

const QByteArray kPrefix = "# hsmc-lab study cells so far; study sha256 ";

// A row is at most a few hundred bytes; a study at most kMaxStudyCells rows.
constexpr qint64 kMaxPartialBytes = qint64{1024} * static_cast<qint64>(core::kMaxStudyCells);

}  // namespace

QByteArray StudyPartialFile::firstLine(const QByteArray& studyHash)
{
    return kPrefix + studyHash + '\n';
}

bool StudyPartialFile::open(const QString& path, const core::StudySpec& s, const QByteArray& studyHash, QString* error,
                            bool* differentStudy)
{
    spec_ = &s;
    *differentStudy = false;
    done_.clear();
    file_.setFileName(path);
    const QByteArray header = io::StudyRunsCsv::header(s);
    if (!QFileInfo::exists(path)) {
        if (!file_.open(QIODevice::WriteOnly | QIODevice::Append)) {
            *error = QStringLiteral("%1 cannot be written: %2").arg(path, file_.errorString());
            return false;
        }
        const QByteArray start = firstLine(studyHash) + header;
        if (file_.write(start) != start.size() || !file_.flush()) {
            *error = QStringLiteral("%1 cannot be written: %2").arg(path, file_.errorString());
            return false;
        }
        return true;
    }

    io::BoundedReader::Limits limits;
    limits.maxBytes = kMaxPartialBytes;
    limits.what = QStringLiteral("a study's cells");
    const auto bytes = io::BoundedReader::read(path, limits, error);
    if (!bytes) return false;
    const qsizetype firstEnd = bytes->indexOf('\n');
    const QByteArray first = firstEnd < 0 ? *bytes : bytes->left(firstEnd + 1);
    if (!first.startsWith(kPrefix)) {
        *differentStudy = true;
        *error = QStringLiteral("%1 is not the record of a study's cells (its first line is not hsmc-cli's)").arg(path);
        return false;
    }
    if (first != firstLine(studyHash)) {
        *differentStudy = true;
        *error = QStringLiteral("%1 holds the cells of a different study (another study file, or this one edited)")
                     .arg(path);
        return false;
    }
    const qsizetype headerEnd = firstEnd + 1 + header.size();
    if (bytes->mid(firstEnd + 1, header.size()) != header) {
        *differentStudy = true;
        *error = QStringLiteral("%1: its column header is not this study's").arg(path);
        return false;
    }
    // Complete rows end in a newline; anything after the last one was cut short.
    const qsizetype lastEnd = bytes->lastIndexOf('\n');
    const qsizetype keep = std::max(headerEnd, lastEnd + 1);
    const QList<QByteArray> rows = bytes->mid(headerEnd, keep - headerEnd).split('\n');
    int line = 2;
    for (const QByteArray& row : rows) {
        ++line;
        if (row.isEmpty()) continue;
        QString why;
        auto cell = io::StudyRunsCsv::parse(s, row, &why);
        if (!cell) {
            *error = QStringLiteral("%1, line %2: %3 (remove the file to start the study afresh)")
                         .arg(path)
                         .arg(line)
                         .arg(why);
            return false;
        }
        done_.emplace(cell->index, std::move(*cell));
    }
    if (!file_.open(QIODevice::ReadWrite) || !file_.resize(keep) || !file_.seek(keep)) {
        *error = QStringLiteral("%1 cannot be written: %2").arg(path, file_.errorString());
        return false;
    }
    return true;
}

bool StudyPartialFile::append(const core::CellResult& cell)
{
    const QByteArray row = io::StudyRunsCsv::row(*spec_, cell);
    return file_.write(row) == row.size() && file_.flush();
}

bool StudyPartialFile::remove()
{
    file_.close();
    return file_.remove();
}

}  // namespace hsmc::app
