// SPDX-License-Identifier: MIT
#pragma once
// Writing a side-by-side run as the lab's trace CSV (the format: TraceExport.h): whole runs at
// once (exportTraceCsv, traceCsv) or streamed as a run produces them (TraceCsvWriter). Files go
// through SafeFile: an export that fails leaves any old file untouched.
//
// Threads: a TraceCsvWriter is used from one thread at a time (it is not synchronised).
#include "Preset.h"
#include "io/CsvWriter.h"
#include "sim/Sample.h"

#include <QByteArray>
#include <QString>

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>

namespace hsmc::io {

class SafeFile;

/// The lines around the preset in a trace CSV's comments.
inline constexpr char kPresetBegin[] = "# --- preset ---";
inline constexpr char kPresetEnd[] = "# --- end preset ---";

/// Which of the two lanes a row belongs to (lane 0, lane 1 of the scenario).
enum class Lane { Hrsmc, Hrfsmc };
/// The default pair's names, "HRSMC" / "HRFSMC"; a file names each lane by its controller.
[[nodiscard]] const char* laneName(Lane lane);

/// Writes a whole run: row k of hrsmc, then row k of hrfsmc, for every k (a lane that stopped
/// early, e.g. on divergence, just has fewer rows). Refuses an invalid scenario (the comments
/// must replay). On failure returns false, sets *error and leaves an old file at path.
bool exportTraceCsv(const QString& path, const core::Scenario& s, std::span<const core::Sample> hrsmc,
                    std::span<const core::Sample> hrfsmc, QString* error = nullptr, const PresetInfo& info = {});

/// The same CSV as text (for a clipboard, or a caller that stores it elsewhere); empty with
/// *error set when s is invalid.
[[nodiscard]] QByteArray traceCsv(const core::Scenario& s, std::span<const core::Sample> hrsmc,
                                  std::span<const core::Sample> hrfsmc, QString* error = nullptr,
                                  const PresetInfo& info = {});

/// Streams rows to a file as a run produces them; nothing appears at path until commit() (a
/// device or FIFO is written in place, see SafeFile.h).
class TraceCsvWriter {
public:
    TraceCsvWriter();
    ~TraceCsvWriter();  ///< an uncommitted file is discarded
    TraceCsvWriter(const TraceCsvWriter&) = delete;
    TraceCsvWriter& operator=(const TraceCsvWriter&) = delete;

    /// Starts a file for a run of s: writes leadingComments (whole "# …" lines, e.g. what the
    /// rows are a part of), the comments with the preset, and the header.
    /// events: what changed during the run (the live lab's edits), written into the preset so that
    /// loading it replays the run; may be null.
    bool open(const QString& path, const core::Scenario& s, QString* error = nullptr, const PresetInfo& info = {},
              const QByteArray& leadingComments = {}, const core::EventLog* events = nullptr);
    [[nodiscard]] bool isOpen() const;
    /// One row. Cheap: rows are buffered and written in large blocks.
    void append(Lane lane, const core::Sample& sample);
    /// Finishes the file (renames it over path). False, with *error, if any write failed.
    bool commit(QString* error = nullptr);
    /// Drops the file; an old file at path stays as it was.
    void cancel();

private:
    void flush(bool force);
    std::unique_ptr<SafeFile> file_;
    std::array<std::string, 2> names_;
    std::ostringstream buffer_;
    std::optional<core::CsvWriter> csv_;  // writes into buffer_
    QString path_;
    bool failed_ = false;
};

}  // namespace hsmc::io
