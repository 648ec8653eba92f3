// SPDX-License-Identifier: MIT
#pragma once
// SessionSettings: the lab's session file (window layout, plot options, the scenario, the
// clean-exit flag) as a QSettings with a format of its own.
//
// Why not QSettings' INI file: its writer (Qt 6.4 QConfFile) writes into a buffered QSaveFile
// and commits without checking the flush, so on a full disk the new, empty file replaces the old
// one and status() still says NoError — the session is lost without a word. A registered format
// keeps everything else of QSettings (scopes, paths, caching, locking) and does the writing here:
// the bytes, then an explicit flush and sync to disk, each checked; a failure makes QSettings
// drop the new file (the old one stays) and set AccessError, and lastWriteError() says why.
//
// The file is JSON, one object of typed values (true/false, numbers, strings, byte arrays as
// base64), read with the same strictness as presets and at most kMaxBytes. An old INI session
// (hsmc-lab 0.1) is taken over once when no session file exists yet.
//
// Reading values: boolValue()/numberValue() accept only what they say — a hand-edited
// "overlay": "maybe" is not true; it gives the fallback and a sentence saying so (also logged).
#include <QSettings>
#include <QString>
#include <QVariant>

#include <memory>

namespace hsmc::io {

class SessionSettings {
public:
    static constexpr qint64 kMaxBytes = 16 << 20;

    /// The registered format (registered on first use).
    [[nodiscard]] static QSettings::Format format();
    /// The session store of this application (user scope, organisation and application name).
    [[nodiscard]] static std::unique_ptr<QSettings> open();
    /// Why the last write of a session file failed; empty after a successful one.
    [[nodiscard]] static QString lastWriteError();
    /// Syncs s and says why it was NOT saved, or returns an empty string when it was.
    [[nodiscard]] static QString sync(QSettings& s);

    /// key as a boolean: a stored true/false (or the words "true"/"false"); anything else gives
    /// fallback and, when problem is given, a sentence naming the key and the value.
    [[nodiscard]] static bool boolValue(const QSettings& s, const QString& key, bool fallback,
                                        QString* problem = nullptr);
    /// key as a finite number; anything else gives fallback (and a problem, as boolValue).
    [[nodiscard]] static double numberValue(const QSettings& s, const QString& key, double fallback,
                                            QString* problem = nullptr);
};

}  // namespace hsmc::io
