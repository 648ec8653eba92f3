// SPDX-License-Identifier: MIT
#include "TraceRun.h"

#include "DeviceStreamBuf.h"

#include "io/CsvWriter.h"
#include "plants/Plant.h"

#include <ostream>

namespace hsmc::app {

namespace {

// Thrown from the row sink when the CSV can no longer be written: the run stops there.
struct WriteStopped {};

}  // namespace

bool runTraceCsv(const core::Scenario& s, const core::EventLog& events, std::size_t lane, io::SafeFile& out,
                 core::RunResult* result)
{
    const bool truePlantColumns = !s.truePlant.ideal();
    const auto plant = core::makePlant(s.plant, s.plantParams);
    bool stopped = false;
    {
        DeviceStreamBuf buf(out);
        std::ostream os(&buf);
        core::CsvWriter writer(os, plant->subsystems(), {}, truePlantColumns);
        writer.writeHeader();
        core::RunOptions run;
        run.lanes = 1u << lane;
        run.events = &events;
        run.sink = [&](std::uint64_t, std::span<const core::Sample> rows) {
            writer.writeRow(rows[0]);
            if (!buf.good()) throw WriteStopped{};  // not a std::exception: runAndMeasure lets it through
        };
        try {
            *result = core::runAndMeasure(s, run);
        } catch (const WriteStopped&) {
            stopped = true;
        }
        os.flush();
        stopped = stopped || !buf.good();
    }
    return !stopped && out.commit();
}

}  // namespace hsmc::app
