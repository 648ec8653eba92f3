// SPDX-License-Identifier: MIT
#include "JsonFieldReader.h"

#include "model/Format.h"

#include <cmath>
#include <limits>

namespace hsmc::io {

JsonFieldReader::JsonFieldReader(QJsonObject object, QString path) : object_(std::move(object)), path_(std::move(path))
{
}

void JsonFieldReader::refuse(QString why)
{
    throw JsonRefusal{std::move(why)};
}

QString JsonFieldReader::describe(const QJsonValue& v)
{
    switch (v.type()) {
        case QJsonValue::Null:
            return QStringLiteral("null");
        case QJsonValue::Bool:
            return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
        case QJsonValue::Double:
            return QString::fromStdString(core::num(v.toDouble()));
        case QJsonValue::String: {
            QString t = v.toString();
            if (t.size() > 40) t = t.left(40) + QStringLiteral("…");
            return QStringLiteral("the string \"%1\"").arg(t);
        }
        case QJsonValue::Array:
            return QStringLiteral("an array");
        case QJsonValue::Object:
            return QStringLiteral("an object");
        case QJsonValue::Undefined:
            break;
    }
    return QStringLiteral("nothing");
}

double JsonFieldReader::numberAt(const QJsonValue& v, const QString& where)
{
    // JSON has no inf or nan, but Qt turns a number too large for a double into inf.
    if (!v.isDouble() || !std::isfinite(v.toDouble()))
        refuse(QStringLiteral("%1: must be a number, got %2").arg(where, describe(v)));
    return v.toDouble();
}

QString JsonFieldReader::where(const QString& key) const
{
    return path_.isEmpty() ? key : path_ + u'.' + key;
}

void JsonFieldReader::onlyKnownKeys(std::initializer_list<const char*> known) const
{
    for (auto it = object_.begin(); it != object_.end(); ++it) {
        bool found = false;
        for (const char* k : known) found = found || it.key() == QLatin1String(k);
        if (!found) refuse(QStringLiteral("unknown field '%1'").arg(where(it.key())));
    }
}

QJsonValue JsonFieldReader::need(const QString& key) const
{
    const auto it = object_.find(key);
    if (it == object_.end()) refuse(where(key) + QStringLiteral(": missing"));
    return *it;
}

JsonFieldReader JsonFieldReader::child(const QString& key) const
{
    const QJsonValue v = need(key);
    if (!v.isObject()) refuse(where(key) + QStringLiteral(": must be an object, got ") + describe(v));
    return JsonFieldReader(v.toObject(), where(key));
}

double JsonFieldReader::number(const QString& key) const
{
    return numberAt(need(key), where(key));
}

int JsonFieldReader::wholeNumber(const QString& key) const
{
    const QJsonValue v = need(key);
    const double d = v.toDouble();
    if (!v.isDouble() || !std::isfinite(d) || d != std::floor(d) || d < std::numeric_limits<int>::min() ||
        d > std::numeric_limits<int>::max())
        refuse(QStringLiteral("%1: must be a whole number, got %2").arg(where(key), describe(v)));
    return static_cast<int>(d);
}

bool JsonFieldReader::boolean(const QString& key) const
{
    const QJsonValue v = need(key);
    if (!v.isBool()) refuse(where(key) + QStringLiteral(": must be true or false, got ") + describe(v));
    return v.toBool();
}

QString JsonFieldReader::string(const QString& key) const
{
    const QJsonValue v = need(key);
    if (!v.isString()) refuse(where(key) + QStringLiteral(": must be a string, got ") + describe(v));
    return v.toString();
}

QJsonArray JsonFieldReader::array(const QString& key) const
{
    const QJsonValue v = need(key);
    if (!v.isArray()) refuse(where(key) + QStringLiteral(": must be an array, got ") + describe(v));
    return v.toArray();
}

std::vector<double> JsonFieldReader::numbers(const QString& key, int count, const QString& countWhy) const
{
    const QString at = where(key);
    const QJsonValue v = need(key);
    if (!v.isArray()) refuse(QStringLiteral("%1: must be an array of numbers, got %2").arg(at, describe(v)));
    const QJsonArray a = v.toArray();
    if (a.size() != count) refuse(QStringLiteral("%1: %2, got %3").arg(at, countWhy, QString::number(a.size())));
    std::vector<double> out;
    out.reserve(static_cast<std::size_t>(count));
    for (qsizetype i = 0; i < a.size(); ++i) out.push_back(numberAt(a.at(i), QStringLiteral("%1[%2]").arg(at).arg(i)));
    return out;
}

}  // namespace hsmc::io
