// SPDX-License-Identifier: MIT
// hsmc-bench: Google Benchmark with one summary table (case, median, min, max, real-time factor).
// With --benchmark_format or --benchmark_out the library's own reporters are used unchanged.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

// Google Benchmark prints one line per repetition; people comparing runs want one line per case.
class TableReporter final : public benchmark::BenchmarkReporter {
public:
    bool ReportContext(const Context& context) override
    {
        std::printf("hsmc-bench on %d CPU(s) at %.0f MHz%s\n\n", context.cpu_info.num_cpus,
                    context.cpu_info.cycles_per_second / 1e6,
                    context.cpu_info.scaling == benchmark::CPUInfo::ENABLED ? " (frequency scaling on)" : "");
        return true;
    }
    void ReportRuns(const std::vector<Run>& runs) override
    {
        for (const auto& r : runs) {
            if (r.run_type != Run::RT_Iteration) continue;
            // The family name and arguments only: "/iterations:1/real_time" suffixes are noise here.
            std::string name = r.run_name.function_name;
            if (!r.run_name.args.empty()) name += "/" + r.run_name.args;
            auto& c = cases_[name];
            if (c.order < 0) c.order = static_cast<int>(cases_.size());
            if (r.error_occurred) {
                c.error = r.error_message;
                continue;
            }
            c.seconds.push_back(r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit));
            if (auto it = r.counters.find("sim_s"); it != r.counters.end()) c.simSeconds = it->second.value;
        }
    }
    void Finalize() override
    {
        std::vector<std::pair<std::string, Case>> rows(cases_.begin(), cases_.end());
        std::sort(rows.begin(), rows.end(),
                  [](const auto& a, const auto& b) { return a.second.order < b.second.order; });
        std::printf("%-44s %12s %12s %12s %14s\n", "case", "median", "min", "max", "real-time ×");
        for (auto& [name, c] : rows) {
            if (!c.error.empty() || c.seconds.empty()) {
                std::printf("%-44s error: %s\n", name.c_str(), c.error.c_str());
                continue;
            }
            std::sort(c.seconds.begin(), c.seconds.end());
            const std::size_t n = c.seconds.size();
            const double median = n % 2 ? c.seconds[n / 2] : 0.5 * (c.seconds[n / 2 - 1] + c.seconds[n / 2]);
            std::printf("%-44s %12s %12s %12s", name.c_str(), human(median).c_str(), human(c.seconds.front()).c_str(),
                        human(c.seconds.back()).c_str());
            if (c.simSeconds > 0.0) std::printf(" %14.0f", c.simSeconds / median);
            std::printf("\n");
        }
    }

private:
    struct Case {
        int order = -1;
        std::vector<double> seconds;
        double simSeconds = 0.0;
        std::string error;
    };
    static std::string human(double s)
    {
        char buf[32];
        if (s >= 1.0)
            std::snprintf(buf, sizeof buf, "%.3f s", s);
        else if (s >= 1e-3)
            std::snprintf(buf, sizeof buf, "%.3f ms", s * 1e3);
        else if (s >= 1e-6)
            std::snprintf(buf, sizeof buf, "%.3f µs", s * 1e6);
        else
            std::snprintf(buf, sizeof buf, "%.1f ns", s * 1e9);
        return buf;
    }
    std::map<std::string, Case> cases_;
};

}  // namespace

int main(int argc, char** argv)
{
    std::vector<char*> args(argv, argv + argc);
    bool ownReporter = true, repetitionsGiven = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strncmp(argv[i], "--benchmark_format", 18) == 0 || std::strncmp(argv[i], "--benchmark_out", 15) == 0)
            ownReporter = false;
        if (std::strncmp(argv[i], "--benchmark_repetitions", 23) == 0) repetitionsGiven = true;
    }
    static char repetitions[] = "--benchmark_repetitions=5";
    if (!repetitionsGiven) args.insert(args.begin() + 1, repetitions);
    int n = static_cast<int>(args.size());
    benchmark::Initialize(&n, args.data());
    if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
    if (ownReporter) {
        TableReporter table;
        benchmark::RunSpecifiedBenchmarks(&table);
    } else {
        benchmark::RunSpecifiedBenchmarks();
    }
    benchmark::Shutdown();
    return 0;
}
