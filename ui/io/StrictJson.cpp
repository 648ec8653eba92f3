// SPDX-License-Identifier: MIT
#include "StrictJson.h"

#include <set>
#include <string>

namespace hsmc::io {

namespace {

struct Problem {
    QString why;
};

// Walks a document that QJsonDocument accepted: the grammar is known to be right, so only the
// three things Qt does not check are looked at; anything unexpected just ends the walk.
class Scanner {
public:
    explicit Scanner(const QByteArray& json) : p_(json.constData()), end_(json.constData() + json.size()) {}

    void document() { value(QString()); }

private:
    static QString join(const QString& path, const std::string& key)
    {
        const QString k = QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size()));
        return path.isEmpty() ? k : path + u'.' + k;
    }
    static QString where(const QString& path)
    {
        return path.isEmpty() ? QStringLiteral("the top level") : QStringLiteral("'%1'").arg(path);
    }

    void skipSpace()
    {
        while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
    }

    void value(const QString& path)
    {
        skipSpace();
        if (p_ >= end_) return;
        if (*p_ == '{') return object(path);
        if (*p_ == '[') return array(path);
        if (*p_ == '"') {
            (void)string(path, false);
            return;
        }
        while (p_ < end_ && *p_ != ',' && *p_ != ']' && *p_ != '}' && *p_ != ' ' && *p_ != '\n' && *p_ != '\r' &&
               *p_ != '\t')
            ++p_;  // a number, true, false or null
    }

    void object(const QString& path)
    {
        ++p_;  // '{'
        std::set<std::string> keys;
        while (true) {
            skipSpace();
            if (p_ >= end_ || *p_ == '}') break;
            if (*p_ == ',') {
                ++p_;
                continue;
            }
            const std::string key = string(path, true);
            const QString keyPath = join(path, key);
            if (!keys.insert(key).second)
                throw Problem{QStringLiteral("%1: the key appears twice in one object (JSON readers disagree on which "
                                             "one counts; keep one)")
                                  .arg(keyPath)};
            skipSpace();
            if (p_ < end_ && *p_ == ':') ++p_;
            value(keyPath);
        }
        if (p_ < end_) ++p_;
    }

    void array(const QString& path)
    {
        ++p_;  // '['
        int index = 0;
        while (true) {
            skipSpace();
            if (p_ >= end_ || *p_ == ']') break;
            if (*p_ == ',') {
                ++p_;
                continue;
            }
            value(QStringLiteral("%1[%2]").arg(path).arg(index++));
        }
        if (p_ < end_) ++p_;
    }

    static void appendUtf8(std::string& out, char32_t c)
    {
        if (c < 0x80) {
            out += static_cast<char>(c);
        } else if (c < 0x800) {
            out += static_cast<char>(0xC0 | (c >> 6));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
            out += static_cast<char>(0xE0 | (c >> 12));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (c >> 18));
            out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        }
    }

    // Four hex digits after "\u"; -1 when they are not there (Qt would have refused).
    int hex4()
    {
        if (end_ - p_ < 4) return -1;
        int v = 0;
        for (int i = 0; i < 4; ++i) {
            const char c = p_[i];
            v <<= 4;
            if (c >= '0' && c <= '9')
                v |= c - '0';
            else if (c >= 'a' && c <= 'f')
                v |= c - 'a' + 10;
            else if (c >= 'A' && c <= 'F')
                v |= c - 'A' + 10;
            else
                return -1;
        }
        p_ += 4;
        return v;
    }

    // A string token; returns its decoded UTF-8 (used for keys). path names the value, or the
    // object whose key this is.
    std::string string(const QString& path, bool isKey)
    {
        auto at = [&] { return isKey ? QStringLiteral("a key in %1").arg(where(path)) : where(path); };
        ++p_;  // '"'
        std::string out;
        while (p_ < end_ && *p_ != '"') {
            const auto c = static_cast<unsigned char>(*p_);
            if (c < 0x20) {
                const QString code = QString::number(c, 16).rightJustified(4, u'0');
                throw Problem{QStringLiteral("%1: a raw control character (U+%2) inside a string; JSON needs it "
                                             "written as an escape (\\u%3)")
                                  .arg(at(), code.toUpper(), code)};
            }
            if (c != '\\') {
                out += static_cast<char>(c);
                ++p_;
                continue;
            }
            ++p_;
            if (p_ >= end_) break;
            const char e = *p_++;
            switch (e) {
                case 'n':
                    out += '\n';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'r':
                    out += '\r';
                    break;
                case 'b':
                    out += '\b';
                    break;
                case 'f':
                    out += '\f';
                    break;
                case 'u': {
                    const int u = hex4();
                    if (u < 0) return out;
                    auto lone = [&](int unit) {
                        return Problem{QStringLiteral("%1: \\u%2 is half of a UTF-16 surrogate pair with no other "
                                                      "half, not a character")
                                           .arg(at())
                                           .arg(unit, 4, 16, QLatin1Char('0'))};
                    };
                    if (u >= 0xDC00 && u <= 0xDFFF) throw lone(u);
                    if (u >= 0xD800 && u <= 0xDBFF) {
                        if (end_ - p_ < 6 || p_[0] != '\\' || p_[1] != 'u') throw lone(u);
                        p_ += 2;
                        const int low = hex4();
                        if (low < 0xDC00 || low > 0xDFFF) throw lone(u);
                        appendUtf8(out, 0x10000 + ((static_cast<char32_t>(u) - 0xD800) << 10) +
                                            (static_cast<char32_t>(low) - 0xDC00));
                    } else {
                        appendUtf8(out, static_cast<char32_t>(u));
                    }
                    break;
                }
                default:
                    out += e;  // \" \\ \/
            }
        }
        if (p_ < end_) ++p_;
        return out;
    }

    const char* p_;
    const char* end_;
};

}  // namespace

std::optional<QString> StrictJson::check(const QByteArray& json)
{
    try {
        Scanner(json).document();
    } catch (const Problem& p) {
        return p.why;
    }
    return std::nullopt;
}

}  // namespace hsmc::io
