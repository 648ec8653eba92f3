// SPDX-License-Identifier: MIT
#pragma once
// hsmc-lab's command line, read with QtCore alone: no QApplication, no display, no file opened.
// main() calls parse() before it creates the GUI application, so `--help`, `--version` and a
// refusal answer on a server or in a packager's smoke test; a fuzz target can call it as it is.
//
//   hsmc-lab [--preset FILE | --plant ID] [--run] [--rate R] [--presentation] [--fresh]
//   hsmc-lab [--preset FILE | --plant ID] --export FILE [--export-size WxH] [--dpi N] [--duration S]
//
// Qt's own options (-platform, -style, -reverse, … as QGuiApplication and QApplication document
// them) are accepted and left in argv for QApplication, which consumes them.
#include <QString>
#include <QStringList>

#include <optional>

namespace hsmc::app {

struct LabCommandLine {
    /// --export: run the scenario to its end and write the dashboard, headless.
    struct Export {
        QString path;                    ///< the file; its suffix (.png, .svg, .pdf) is checked by the caller
        int width = 1800;                ///< --export-size, pixels (200 … 20000)
        int height = 1200;               ///< pixels (150 … 20000)
        int dpi = 150;                   ///< --dpi (30 … 1200)
        std::optional<double> duration;  ///< --duration, simulated seconds in (0, 3600]; unset: the scenario's
    };
    /// What the lab is to do: the options as given, each checked for its range.
    struct Options {
        QString presetPath;          ///< --preset FILE (a path or a :/presets/… resource); empty: not given
        QString plant;               ///< --plant ID (one of core::plantIds()); empty: not given
        bool run = false;            ///< --run: start running at once
        bool presentation = false;   ///< --presentation: large fonts, thick lines
        bool fresh = false;          ///< --fresh: do not restore the last session's scenario
        std::optional<double> rate;  ///< --rate: 0 (as fast as possible) or 0.1 … 10 × real time
        std::optional<Export> exportTo;
    };

    /// Set: go on and start the lab (or export). Unset: stop with exitCode after printing out
    /// (to standard output) and err (to standard error).
    std::optional<Options> options;
    int exitCode = 0;  ///< 0 for --help and --version, 2 for bad input (hsmc-cli's codes)
    QString out;       ///< the usage (--help, --help-all) or the version (--version)
    QString err;       ///< "hsmc-lab: <what is wrong>" and where to look

    /// Reads `arguments` (arguments[0] is the program, as QCoreApplication::arguments() gives it).
    /// The version printed is QCoreApplication::applicationVersion(), set by main() before.
    [[nodiscard]] static LabCommandLine parse(const QStringList& arguments);
};

}  // namespace hsmc::app
