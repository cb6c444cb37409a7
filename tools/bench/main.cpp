// motion-bench: motiond's dynamics and control cycle against KDL in the same run, with the
// ratios printed at the end.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

namespace {

/// The console output, plus a note of each benchmark's time (ns) for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const std::string name = run.run_name.function_name;
      if (run.run_type == Run::RT_Aggregate) {
        if (run.aggregate_name == "median") {
          median_ns[name] = run.GetAdjustedRealTime();
          cpu_ns[name] = run.GetAdjustedCPUTime();
        }
      } else if (run.repetitions <= 1) {
        median_ns.emplace(name, run.GetAdjustedRealTime());
        cpu_ns.emplace(name, run.GetAdjustedCPUTime());
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> median_ns, cpu_ns;
};

/// Peer time over ours, in wall time and in CPU time (the latter is robust to a loaded machine).
void ratio(const RatioReporter& r, const char* ours, const char* peer, double goal) {
  const auto a = r.median_ns.find(ours), b = r.median_ns.find(peer);
  const auto ac = r.cpu_ns.find(ours), bc = r.cpu_ns.find(peer);
  if (a == r.median_ns.end() || b == r.median_ns.end() || ac == r.cpu_ns.end() || bc == r.cpu_ns.end()) return;
  const double wall = b->second / a->second;
  const double cpu = bc->second / ac->second;
  std::printf("ratio %s / %s = %.2f wall, %.2f cpu (goal >= %.1f: %s)\n", peer, ours, wall, cpu, goal,
              cpu >= goal ? "met" : "NOT met");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n");
  ratio(reporter, "BM_Rnea", "BM_KdlRnea", 4.0);
  ratio(reporter, "BM_Crba", "BM_KdlCrba", 1.0);
  const auto cycle = reporter.median_ns.find("BM_ControlCycle");
  if (cycle != reporter.median_ns.end()) {
    const double us = cycle->second / 1000.0;
    const double cpu_us = reporter.cpu_ns["BM_ControlCycle"] / 1000.0;
    std::printf("ControlCycle median = %.3f us wall, %.3f us cpu (goal <= 2 us: %s)\n", us, cpu_us,
                cpu_us <= 2.0 ? "met" : "NOT met");
  }
  benchmark::Shutdown();
  return 0;
}
