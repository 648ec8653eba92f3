// SPDX-License-Identifier: MIT
#pragma once
// JsonFieldReader: typed access to the fields of one JSON object, each refusal naming the field
// by its key path (`simulation.ts`, `lanes[1].fuzzy.peaks[3]`) and saying what was found.
//
// It checks JSON types only (a number, a whole number, a string, an array of so many numbers):
// what values are allowed is the core's to say (core::validate), and PresetSchema asks it field
// by field. A refusal is thrown as JsonRefusal and caught where the document is read, so each
// reading step stays a plain "get this or say why".
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <initializer_list>
#include <vector>

namespace hsmc::io {

struct JsonRefusal {
    QString why;
};

class JsonFieldReader {
public:
    JsonFieldReader(QJsonObject object, QString path);

    /// Throws JsonRefusal{why}.
    [[noreturn]] static void refuse(QString why);
    /// What a user wrote, for "got …": `null`, `true`, `-0.5`, `the string "fast"`, `an array`.
    [[nodiscard]] static QString describe(const QJsonValue& v);
    /// A finite number at `where`, or a refusal "where: must be a number, got …".
    [[nodiscard]] static double numberAt(const QJsonValue& v, const QString& where);

    [[nodiscard]] const QString& path() const { return path_; }
    [[nodiscard]] const QJsonObject& object() const { return object_; }
    /// The key path of a field of this object.
    [[nodiscard]] QString where(const QString& key) const;
    [[nodiscard]] bool has(const QString& key) const { return object_.contains(key); }

    /// Refuses the first key that is not in known: "unknown field 'hrsmc.gain'".
    void onlyKnownKeys(std::initializer_list<const char*> known) const;

    [[nodiscard]] QJsonValue need(const QString& key) const;  ///< "key: missing" when absent
    [[nodiscard]] JsonFieldReader child(const QString& key) const;
    [[nodiscard]] double number(const QString& key) const;  ///< any finite number
    /// A whole number an int holds (the range a value may take is the core's to check).
    [[nodiscard]] int wholeNumber(const QString& key) const;
    [[nodiscard]] bool boolean(const QString& key) const;
    [[nodiscard]] QString string(const QString& key) const;
    [[nodiscard]] QJsonArray array(const QString& key) const;
    /// An array of exactly count finite numbers; countWhy says why so many ("the Pendubot has 2
    /// subsystems, so 2 values are needed").
    [[nodiscard]] std::vector<double> numbers(const QString& key, int count, const QString& countWhy) const;

private:
    QJsonObject object_;
    QString path_;
};

}  // namespace hsmc::io
