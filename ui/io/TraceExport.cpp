// SPDX-License-Identifier: MIT
#include "TraceExport.h"

#include "BoundedReader.h"

#include <QDir>

#include <string>

namespace hsmc::io {

namespace {
// Comments longer than this are not ours (a preset is a few kB); stop reading instead of
// scanning a huge file line by line.
constexpr qint64 kMaxCommentBytes = 2 << 20;
}  // namespace

PresetResult presetFromCsvText(const QByteArray& csv)
{
    // Only the leading comment block is looked at: the preset is written before the header.
    QByteArray json;
    bool inPreset = false;
    bool found = false;
    qsizetype pos = 0;
    while (pos < csv.size()) {
        qsizetype end = csv.indexOf('\n', pos);
        if (end < 0) end = csv.size();
        QByteArray line = csv.mid(pos, end - pos);
        pos = end + 1;
        if (line.endsWith('\r')) line.chop(1);
        if (!line.startsWith('#')) break;
        if (line == kPresetBegin) {
            inPreset = true;
            json.clear();
        } else if (line == kPresetEnd) {
            found = inPreset;
            break;
        } else if (inPreset) {
            json += line.startsWith("# ") ? line.mid(2) : line.mid(1);
            json += '\n';
        }
    }
    if (!found) {
        PresetResult r;
        r.error = inPreset ? QStringLiteral("the preset in the CSV comments is cut off (no \"%1\" line)")
                                 .arg(QLatin1String(kPresetEnd))
                           : QStringLiteral("the CSV has no preset in its comments (no \"%1\" line)")
                                 .arg(QLatin1String(kPresetBegin));
        return r;
    }
    PresetResult r = presetFromJson(json);
    if (!r.ok()) r.error = QStringLiteral("the preset in the CSV comments: ") + r.error;
    return r;
}

PresetResult presetFromCsvComments(const QString& path)
{
    // Read just the comment block, bounded: the rows after it may be hundreds of MB, and a file
    // whose first "line" is 300 MB long must not be read whole before it is refused.
    BoundedReader::Limits limits;
    limits.maxBytes = kMaxCommentBytes;
    limits.what = QStringLiteral("the comment block of a trace CSV");
    limits.enough = [](const QByteArray& head) {
        // Enough once a whole line is the end marker, or once a line is not a comment.
        for (qsizetype pos = 0;;) {
            const qsizetype nl = head.indexOf('\n', pos);
            if (nl < 0) return pos < head.size() && head.at(pos) != '#';
            QByteArrayView line(head.constData() + pos, nl - pos);
            if (line.endsWith('\r')) line.chop(1);
            if (!line.startsWith('#') || line == QByteArrayView(kPresetEnd)) return true;
            pos = nl + 1;
        }
    };
    QString error;
    const auto head = BoundedReader::read(path, limits, &error);
    if (!head) {
        PresetResult r;
        r.error = error;
        return r;
    }
    return presetFromCsvText(*head);
}

}  // namespace hsmc::io
