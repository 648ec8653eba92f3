// SPDX-License-Identifier: MIT
#pragma once
// `hsmc-cli tune export DIR --point I --out FILE`: the preset of point I (its row in
// DIR/pareto.csv, 1-based; for a tuning's own front its rank) of an nsga2 tuning's front, copied
// to FILE through io::SafeFile.
// A merged folder (hsmc-cli tune merge) works too: its pareto.csv names each point's restart
// folder, whose preset is copied. A point that is not on the front, a folder without a front or a
// preset that does not load is a message and exit 2, with nothing written.
#include <QStringList>

namespace hsmc::app {

class TuneExport {
public:
    /// args: what follows "tune export". An exit code.
    static int run(const QStringList& args);
};

}  // namespace hsmc::app
