// SPDX-License-Identifier: MIT
#include "SessionSettings.h"

#include "StrictJson.h"
#include "io/ParseList.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileDevice>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMutex>
#include <QMutexLocker>
#include <QStringList>
#include <QTemporaryFile>

#include <algorithm>
#include <cmath>

#ifdef Q_OS_UNIX
#include <unistd.h>
#include <cerrno>
#include <cstring>
#endif

namespace hsmc::io {

namespace {

constexpr char kFormatName[] = "hsmc-lab session";

QMutex& errorLock()
{
    static QMutex m;
    return m;
}
QString& lastError()
{
    static QString e;
    return e;
}
void setLastError(const QString& why)
{
    const QMutexLocker lock(&errorLock());
    lastError() = why;
}

QJsonValue encode(const QVariant& v)
{
    switch (v.typeId()) {
        case QMetaType::Bool:
            return v.toBool();
        case QMetaType::Int:
        case QMetaType::UInt:
        case QMetaType::LongLong:
        case QMetaType::ULongLong:
        case QMetaType::Double:
        case QMetaType::Float:
            return v.toDouble();
        case QMetaType::QByteArray:
            return QJsonObject{{QStringLiteral("base64"), QString::fromLatin1(v.toByteArray().toBase64())}};
        case QMetaType::QStringList:
            return QJsonArray::fromStringList(v.toStringList());
        default:
            return v.toString();
    }
}

QVariant decode(const QJsonValue& v)
{
    if (v.isBool()) return v.toBool();
    if (v.isDouble()) return v.toDouble();
    if (v.isString()) return v.toString();
    if (v.isObject() && v.toObject().value(QStringLiteral("base64")).isString())
        return QByteArray::fromBase64(v.toObject().value(QStringLiteral("base64")).toString().toLatin1());
    if (v.isArray()) {
        QStringList list;
        for (const QJsonValue& item : v.toArray()) list << item.toString();
        return list;
    }
    return {};
}

bool readSession(QIODevice& device, QSettings::SettingsMap& map)
{
    // In pieces: QIODevice::read(n) makes (and zeroes) an n-byte buffer first, 16 MiB for every
    // session read, whatever the file's size.
    QByteArray bytes;
    while (bytes.size() <= SessionSettings::kMaxBytes) {
        const QByteArray piece =
            device.read(std::min<qint64>(qint64{1} << 16, SessionSettings::kMaxBytes + 1 - bytes.size()));
        if (piece.isEmpty()) break;
        bytes += piece;
    }
    if (bytes.size() > SessionSettings::kMaxBytes) {
        qWarning("hsmc-lab: the session file is larger than %lld bytes; it is ignored",
                 static_cast<long long>(SessionSettings::kMaxBytes));
        return false;
    }
    if (bytes.trimmed().isEmpty()) return true;
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    QString why;
    if (error.error != QJsonParseError::NoError)
        why = error.errorString();
    else if (auto strict = StrictJson::check(bytes))
        why = *strict;
    else if (!doc.isObject() || !doc.object().value(QStringLiteral("values")).isObject())
        why = QStringLiteral("it is not a session file (no \"values\" object)");
    if (!why.isEmpty()) {
        qWarning("hsmc-lab: the session file is not readable (%s); it is ignored", qUtf8Printable(why));
        return false;
    }
    const QJsonObject values = doc.object().value(QStringLiteral("values")).toObject();
    for (auto it = values.begin(); it != values.end(); ++it) {
        const QVariant v = decode(*it);
        if (v.isValid())
            map.insert(it.key(), v);
        else
            qWarning("hsmc-lab: session value %s is not understood; it is ignored", qUtf8Printable(it.key()));
    }
    return true;
}

bool writeSession(QIODevice& device, const QSettings::SettingsMap& map)
{
    QJsonObject values;
    for (auto it = map.begin(); it != map.end(); ++it) values.insert(it.key(), encode(it.value()));
    const QJsonObject root{{QStringLiteral("format"), QLatin1String(kFormatName)},
                           {QStringLiteral("version"), 1},
                           {QStringLiteral("values"), values}};
    const QByteArray bytes = QJsonDocument(root).toJson(QJsonDocument::Indented);
    auto* file = qobject_cast<QFileDevice*>(&device);
    const QString name = file ? QDir::toNativeSeparators(file->fileName()) : QStringLiteral("the session file");
    auto fail = [&](const QString& why) {
        setLastError(QStringLiteral("%1 was NOT saved: %2; the file that was there is unchanged").arg(name, why));
        return false;  // QSettings then drops the new file and keeps the old one
    };
    if (device.write(bytes) != bytes.size()) return fail(device.errorString());
    // QSettings commits its QSaveFile without looking at the final flush: do it here.
    if (file && (!file->flush() || file->error() != QFileDevice::NoError)) {
        // A short write (a file-size limit, the last blocks of a disk) fails without a reason;
        // a second try of the same buffer gets the system's. The file is discarded either way.
        const QString first = file->errorString();
        if (!file->flush()) return fail(file->errorString());
        return fail(first);
    }
#ifdef Q_OS_UNIX
    if (file && file->handle() >= 0 && ::fsync(file->handle()) != 0 && errno != EINVAL && errno != EROFS)
        return fail(QString::fromLocal8Bit(std::strerror(errno)));
#endif
    setLastError({});
    return true;
}

QString describe(const QVariant& v)
{
    const QString text = v.toString();
    return text.isEmpty() && v.typeId() != QMetaType::QString ? QStringLiteral("a value of another kind")
                                                              : QStringLiteral("\"%1\"").arg(text.left(40));
}

}  // namespace

QSettings::Format SessionSettings::format()
{
    static const QSettings::Format f = QSettings::registerFormat(QStringLiteral("json"), readSession, writeSession);
    return f;
}

std::unique_ptr<QSettings> SessionSettings::open()
{
    auto s = std::make_unique<QSettings>(format(), QSettings::UserScope, QCoreApplication::organizationName(),
                                         QCoreApplication::applicationName());
    if (!QFileInfo::exists(s->fileName()) && s->allKeys().isEmpty()) {
        // Take over an INI session of an older HSMC Lab once; it stays where it was.
        const QSettings old(QSettings::IniFormat, QSettings::UserScope, QCoreApplication::organizationName(),
                            QCoreApplication::applicationName());
        if (QFileInfo::exists(old.fileName()))
            for (const QString& key : old.allKeys()) s->setValue(key, old.value(key));
    }
    return s;
}

QString SessionSettings::lastWriteError()
{
    const QMutexLocker lock(&errorLock());
    return lastError();
}

QString SessionSettings::sync(QSettings& s)
{
    setLastError({});
    s.sync();
    if (s.status() == QSettings::NoError) return {};
    if (QString why = lastWriteError(); !why.isEmpty()) return why;
    // QSettings failed before writing (its lock file, or the file itself, could not be made)
    // and says only "AccessError": find the reason by trying the same thing.
    const QString file = QDir::toNativeSeparators(s.fileName());
    QTemporaryFile probe(QFileInfo(s.fileName()).absolutePath() + QStringLiteral("/.probe-XXXXXX"));
    QString reason = QStringLiteral("it could not be written");
    if (!probe.open())
        reason = probe.errorString();
    else if (probe.write(QByteArray(512, '\n')) != 512 || !probe.flush())
        reason = probe.errorString();
    return QStringLiteral("%1 was NOT saved: %2; the file that was there is unchanged").arg(file, reason);
}

bool SessionSettings::boolValue(const QSettings& s, const QString& key, bool fallback, QString* problem)
{
    if (!s.contains(key)) return fallback;
    const QVariant v = s.value(key);
    if (v.typeId() == QMetaType::Bool) return v.toBool();
    // An INI session written by an older HSMC Lab stores booleans as these words.
    const QString text = v.typeId() == QMetaType::QString ? v.toString() : QString();
    if (text == QLatin1String("true")) return true;
    if (text == QLatin1String("false")) return false;
    const QString why = QStringLiteral("the session's %1 is %2, not true or false; using %3")
                            .arg(key, describe(v), fallback ? QStringLiteral("true") : QStringLiteral("false"));
    qWarning("hsmc-lab: %s", qUtf8Printable(why));
    if (problem) *problem = why;
    return fallback;
}

double SessionSettings::numberValue(const QSettings& s, const QString& key, double fallback, QString* problem)
{
    if (!s.contains(key)) return fallback;
    const QVariant v = s.value(key);
    std::optional<double> x;
    if (v.typeId() == QMetaType::Double || v.typeId() == QMetaType::Int || v.typeId() == QMetaType::LongLong)
        x = v.toDouble();
    else if (v.typeId() == QMetaType::QString)
        x = core::parseNumber(v.toString().toStdString());  // an older INI session stores numbers as text
    if (x && std::isfinite(*x)) return *x;
    const QString why =
        QStringLiteral("the session's %1 is %2, not a number; using %3").arg(key, describe(v)).arg(fallback);
    qWarning("hsmc-lab: %s", qUtf8Printable(why));
    if (problem) *problem = why;
    return fallback;
}

}  // namespace hsmc::io
