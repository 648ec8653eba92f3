// SPDX-License-Identifier: MIT
#pragma once
// A small JSON emitter with the key order the caller chooses. QJsonDocument sorts keys
// alphabetically and puts every array element on its own line; a preset handed to a class
// reads better in schema order with short arrays on one line. Output is plain UTF-8 JSON that
// QJsonDocument (and any other parser) reads.
#include <QByteArray>
#include <QString>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hsmc::io {

/// The JSON text of v that reads back to the same double: the shortest round-trip digits
/// (std::to_chars), with ".0" added to integral values of magnitude ≥ 2^53 and to −0 so a
/// parser that reads integers separately (Qt does) cannot lose them. Non-finite values have no
/// JSON form and are written as null.
[[nodiscard]] std::string jsonNumber(double v);

class JsonWriter {
public:
    /// Opens an object: the top-level one, a member of the current object (its key), or an
    /// element of the current array (key ignored).
    JsonWriter& beginObject(std::string_view key = {});
    JsonWriter& endObject();
    /// Opens an array member whose elements go one per line (objects, strings).
    JsonWriter& beginArray(std::string_view key);
    JsonWriter& endArray();
    /// A string element of the current array.
    JsonWriter& element(const QString& text);
    /// A raw JSON element of the current array (the caller formatted it), e.g. a short array.
    JsonWriter& rawElement(std::string_view json);
    JsonWriter& field(std::string_view key, double v);
    JsonWriter& field(std::string_view key, bool v);
    JsonWriter& field(std::string_view key, int v);
    JsonWriter& field(std::string_view key, const QString& text);
    JsonWriter& field(std::string_view key, const char* text) { return field(key, QString::fromUtf8(text)); }
    /// A JSON number holding an exact integer (caller keeps it ≤ 2^53) or, written as text,
    /// any raw JSON token the caller formatted.
    JsonWriter& rawField(std::string_view key, std::string_view json);
    /// An array of numbers, on one line.
    JsonWriter& field(std::string_view key, std::span<const double> values);
    /// The document; the writer is empty afterwards.
    [[nodiscard]] QByteArray finish();

private:
    void member(std::string_view key);
    JsonWriter& close(char bracket);
    struct Level {
        bool array = false;
        bool first = true;  // nothing written in it yet
    };
    std::string out_;
    std::vector<Level> open_;  // the containers open, innermost last
};

/// s as a JSON string literal, quotes included.
[[nodiscard]] std::string jsonString(const QString& s);

}  // namespace hsmc::io
