// SPDX-License-Identifier: MIT
#pragma once
// PresetWriter: a preset as JSON text of the current schema (PresetSchema.h), in schema order,
// two-space indented, short arrays on one line, every field written (optional ones included),
// so the bytes are a function of the document: saving the same tuning twice gives the same file
// and a preset diffs cleanly in git.
#include "PresetDocument.h"

#include <QByteArray>

namespace hsmc::io {

class PresetWriter {
public:
    /// The JSON text of doc. An invalid scenario still writes what it holds (a caller may want
    /// to look at it); savePreset refuses to write one to disk.
    [[nodiscard]] static QByteArray toJson(const PresetDocument& doc);
};

}  // namespace hsmc::io
