// SPDX-License-Identifier: MIT
#include "JsonWriter.h"

#include <charconv>
#include <cmath>

namespace hsmc::io {

std::string jsonNumber(double v)
{
    if (!std::isfinite(v)) return "null";
    char buf[40];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
    std::string text(buf, ec == std::errc{} ? ptr : buf);
    // Qt reads a token without '.', 'e' as an integer first: "-0" would come back as +0, and
    // an integral value past the 64-bit range could be refused. ".0" makes it a double token.
    const bool looksInteger = text.find_first_of(".eE") == std::string::npos;
    if (looksInteger && ((std::signbit(v) && v == 0.0) || std::fabs(v) >= 0x1.0p53)) text += ".0";
    return text;
}

std::string jsonString(const QString& s)
{
    const QByteArray utf8 = s.toUtf8();
    std::string out = "\"";
    for (const char ch : utf8) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\r':
                out += "\\r";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\b':
                out += "\\b";
                break;
            case '\f':
                out += "\\f";
                break;
            default:
                if (c < 0x20) {
                    // Other control characters have no short escape; JSON wants \u00XX.
                    static constexpr char hex[] = "0123456789abcdef";
                    out += "\\u00";
                    out += hex[c >> 4];
                    out += hex[c & 0xF];
                } else {
                    out += ch;  // UTF-8 passes through: JSON text is UTF-8
                }
        }
    }
    out += '"';
    return out;
}

void JsonWriter::member(std::string_view key)
{
    if (open_.empty()) return;  // the top-level value has no key
    Level& level = open_.back();
    if (!level.first) out_ += ',';
    out_ += '\n';
    out_.append(2 * open_.size(), ' ');
    level.first = false;
    if (level.array) return;  // an element has no key
    out_ += jsonString(QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size())));
    out_ += ": ";
}

JsonWriter& JsonWriter::beginObject(std::string_view key)
{
    member(key);
    out_ += '{';
    open_.push_back({false, true});
    return *this;
}

JsonWriter& JsonWriter::beginArray(std::string_view key)
{
    member(key);
    out_ += '[';
    open_.push_back({true, true});
    return *this;
}

JsonWriter& JsonWriter::close(char bracket)
{
    const bool empty = open_.back().first;
    open_.pop_back();
    if (!empty) {
        out_ += '\n';
        out_.append(2 * open_.size(), ' ');
    }
    out_ += bracket;
    return *this;
}

JsonWriter& JsonWriter::endObject()
{
    return close('}');
}

JsonWriter& JsonWriter::endArray()
{
    return close(']');
}

JsonWriter& JsonWriter::element(const QString& text)
{
    member({});
    out_ += jsonString(text);
    return *this;
}

JsonWriter& JsonWriter::rawElement(std::string_view json)
{
    member({});
    out_ += json;
    return *this;
}

JsonWriter& JsonWriter::field(std::string_view key, double v)
{
    return rawField(key, jsonNumber(v));
}
JsonWriter& JsonWriter::field(std::string_view key, bool v)
{
    return rawField(key, v ? "true" : "false");
}
JsonWriter& JsonWriter::field(std::string_view key, int v)
{
    return rawField(key, std::to_string(v));
}
JsonWriter& JsonWriter::field(std::string_view key, const QString& text)
{
    return rawField(key, jsonString(text));
}

JsonWriter& JsonWriter::rawField(std::string_view key, std::string_view json)
{
    member(key);
    out_ += json;
    return *this;
}

JsonWriter& JsonWriter::field(std::string_view key, std::span<const double> values)
{
    member(key);
    out_ += '[';
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) out_ += ", ";
        out_ += jsonNumber(values[i]);
    }
    out_ += ']';
    return *this;
}

QByteArray JsonWriter::finish()
{
    out_ += '\n';
    QByteArray doc(out_.data(), static_cast<qsizetype>(out_.size()));
    out_.clear();
    open_.clear();
    return doc;
}

}  // namespace hsmc::io
