// motion-bench: motiond's dynamics and control cycle against KDL, and the delta robots' cycle
// against their peers (a plain reference, MINPACK), in the same run, with a table of ours, the
// peer's and their ratio at the end. Google Benchmark's own flags are honoured; the
// defaults below apply only where the command line does not set the flag.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <iterator>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace {

/// Repeated, interleaved runs so a load spike on a shared machine hits both sides of a ratio
/// alike; medians are what the table compares.
constexpr const char* kDefaultFlags[] = {
    "--benchmark_repetitions=9",
    "--benchmark_enable_random_interleaving=true",
    "--benchmark_report_aggregates_only=true",
};

/// The value of `--name=value` on the command line (the last one wins), or `fallback`.
std::string flag_value(int argc, char** argv, std::string_view name, std::string fallback) {
  const std::string prefix = "--" + std::string(name) + "=";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], prefix.c_str(), prefix.size()) == 0) fallback = argv[i] + prefix.size();
  }
  return fallback;
}

/// Whether the command line sets the flag of `flag` (`--name=value`), in either spelling.
bool flag_given(int argc, char** argv, std::string_view flag) {
  const std::string_view name = flag.substr(0, flag.find('='));
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg(argv[i]);
    if (arg == name || (arg.size() > name.size() && arg.substr(0, name.size()) == name && arg[name.size()] == '='))
      return true;
  }
  return false;
}

/// Passes every report to the reporter the flags chose, noting each benchmark's median
/// (or its single run) in wall and CPU time, ns, for the table.
class MedianCollector : public benchmark::BenchmarkReporter {
 public:
  explicit MedianCollector(benchmark::BenchmarkReporter& inner) : inner_(inner) {}

  bool ReportContext(const Context& context) override { return inner_.ReportContext(context); }
  void Finalize() override { inner_.Finalize(); }

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const std::string name = run.run_name.function_name;
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") {
        median_[name] = {to_ns(run, run.GetAdjustedRealTime()), to_ns(run, run.GetAdjustedCPUTime())};
      } else if (run.run_type == Run::RT_Iteration && run.repetitions <= 1) {
        median_.emplace(name, Times{to_ns(run, run.GetAdjustedRealTime()), to_ns(run, run.GetAdjustedCPUTime())});
      }
    }
    inner_.ReportRuns(runs);
  }

  struct Times {
    double wall_ns = 0.0, cpu_ns = 0.0;
  };
  const Times* find(const std::string& name) const {
    const auto it = median_.find(name);
    return it == median_.end() ? nullptr : &it->second;
  }

 private:
  static double to_ns(const Run& run, double t) { return t / benchmark::GetTimeUnitMultiplier(run.time_unit) * 1e9; }

  benchmark::BenchmarkReporter& inner_;
  std::map<std::string, Times> median_;
};

struct Pair {
  const char* label;
  const char* ours;
  const char* peer;
  double goal_ratio;   ///< peer time over ours, at least (0: none)
  double goal_ours_ns;  ///< our CPU time per call, at most (0: none)
};

constexpr Pair kPairs[] = {
    {"RNEA (KDL ChainIdSolver_RNE)", "BM_Rnea", "BM_KdlRnea", 4.0, 0.0},
    {"CRBA (KDL ChainDynParam::JntToMass)", "BM_Crba", "BM_KdlCrba", 3.0, 0.0},
    {"forward dynamics (KDL ChainFdSolver_RNE)", "BM_ForwardDynamics", "BM_KdlForwardDynamics", 3.0, 0.0},
    {"delta-3 IK+J+dynamics (plain reference)", "BM_Delta3Cycle", "BM_Delta3CyclePlain", 0.0, 1000.0},
    {"hexa FK Newton-Raphson (MINPACK hybrj)", "BM_HexaFk", "BM_HexaFkMinpack", 0.0, 10000.0},
};

/// The table: medians of this run, ratio = peer / ours; goals are judged on CPU time, which a
/// descheduled process does not accrue.
void print_table(std::FILE* out, const MedianCollector& c) {
  std::fprintf(out, "\n%-42s %10s %10s %10s %10s %8s  %s\n", "median, ns per call", "ours cpu", "peer cpu",
               "ours wall", "peer wall", "ratio", "goal (cpu)");
  for (const Pair& p : kPairs) {
    const MedianCollector::Times* a = c.find(p.ours);
    const MedianCollector::Times* b = c.find(p.peer);
    if (a == nullptr || b == nullptr) continue;
    const double ratio = b->cpu_ns / a->cpu_ns;
    char goal[64];
    if (p.goal_ratio > 0.0) {
      std::snprintf(goal, sizeof goal, ">= %.1fx %s", p.goal_ratio, ratio >= p.goal_ratio ? "met" : "NOT met");
    } else {
      std::snprintf(goal, sizeof goal, "<= %.0f ns %s", p.goal_ours_ns, a->cpu_ns <= p.goal_ours_ns ? "met" : "NOT met");
    }
    std::fprintf(out, "%-42s %10.1f %10.1f %10.1f %10.1f %7.2fx  %s (wall %.2fx)\n", p.label, a->cpu_ns, b->cpu_ns,
                 a->wall_ns, b->wall_ns, ratio, goal, b->wall_ns / a->wall_ns);
  }
  if (const MedianCollector::Times* cycle = c.find("BM_ControlCycle")) {
    std::fprintf(out, "%-42s %10.1f %10s %10.1f %10s %8s  <= 2000 ns %s\n", "6-axis control cycle", cycle->cpu_ns,
                 "-", cycle->wall_ns, "-", "-", cycle->cpu_ns <= 2000.0 ? "met" : "NOT met");
  }
}

}  // namespace

int main(int argc, char** argv) {
  // argv[0], the defaults the command line leaves unset, then the command line itself.
  std::vector<char*> args;
  args.reserve(static_cast<std::size_t>(argc) + std::size(kDefaultFlags) + 1);
  args.push_back(argv[0]);
  for (const char* flag : kDefaultFlags) {
    if (!flag_given(argc, argv, flag)) args.push_back(const_cast<char*>(flag));
  }
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  // Read before Initialize, which takes the flags it knows out of the argument list, and
  // checked here because it answers an unknown format with its usage and exit status 0.
  const std::string format = flag_value(n, args.data(), "benchmark_format", "console");
  const std::string out_format = flag_value(n, args.data(), "benchmark_out_format", "json");
  for (const auto& [flag, value] : {std::pair{"--benchmark_format", format}, std::pair{"--benchmark_out_format", out_format}}) {
    if (value != "console" && value != "json" && value != "csv") {
      std::fprintf(stderr, "%s: unknown %s '%s' (console, json or csv)\n", argv[0], flag, value.c_str());
      return 1;
    }
  }
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  // Google Benchmark's own display reporter, as its flags chose it (--benchmark_format,
  // --benchmark_color, --benchmark_counters_tabular); it exits on an unknown format. The
  // library keeps it for the life of the process.
  benchmark::BenchmarkReporter* display = benchmark::CreateDefaultDisplayReporter();
  MedianCollector collector(*display);
  benchmark::RunSpecifiedBenchmarks(&collector);
  // Console output keeps the table with the results; json and csv keep stdout machine-readable.
  std::fflush(stdout);
  print_table(format == "console" ? stdout : stderr, collector);
  benchmark::Shutdown();
  return 0;
}
