// docs/faults.md row 9 on the non-RT side: an overrunning loop's warnings are summed up in the
// log (how many, the longest streak, the worst lateness) while every single one still reaches
// the event consumers. The real cycle and loop on simulated time, with cycles made late by a known amount.
#include <gtest/gtest.h>

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "config/loader.hpp"
#include "daemon/assembly.hpp"
#include "daemon/overrun_tally.hpp"
#include "daemon/supervisor.hpp"
#include "rt/clock.hpp"
#include "rt/cycle_loop.hpp"

namespace motion::daemon {
namespace {

using rt::EventCode;

/// Captures what spdlog's default logger writes while it lives.
class LogCapture {
 public:
  LogCapture() : previous_(spdlog::default_logger()) {
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(text_);
    auto logger = std::make_shared<spdlog::logger>("capture", sink);
    logger->set_pattern("%l %v");
    logger->set_level(spdlog::level::info);
    spdlog::set_default_logger(logger);
  }
  ~LogCapture() { spdlog::set_default_logger(previous_); }
  std::vector<std::string> lines_with(const std::string& word) const {
    std::vector<std::string> out;
    std::istringstream in(text_.str());
    for (std::string line; std::getline(in, line);) {
      if (line.find(word) != std::string::npos) out.push_back(line);
    }
    return out;
  }

 private:
  std::shared_ptr<spdlog::logger> previous_;
  std::ostringstream text_;
};

// Three streaks below the limit (10 in the embedded default): 5, 8 and 3 late cycles, each one
// ending `late(k)` after the next planned wake (under one period, so no cycle is skipped).
struct Streak {
  std::uint64_t from, count;
};
constexpr Streak kStreaks[] = {{1000, 5}, {2000, 8}, {3000, 3}};
constexpr std::uint64_t kLastCycle = 3500;

rt::Nanos late(std::uint64_t k, rt::Nanos period) { return period / 16 * static_cast<rt::Nanos>(1 + k % 7); }

bool is_late(std::uint64_t k) {
  return std::any_of(std::begin(kStreaks), std::end(kStreaks), [k](const Streak& s) { return k >= s.from && k < s.from + s.count; });
}

class LateCycles final : public rt::CycleTask {
 public:
  LateCycles(MotionCycle& inner, rt::SimClock& clock, rt::Nanos period) : inner_(inner), clock_(clock), period_(period) {}
  bool run_cycle(const rt::CycleTiming& t, rt::PhaseTimes& p) noexcept override {
    const bool go = inner_.run_cycle(t, p);
    if (is_late(t.cycle)) {
      const rt::Nanos end = t.planned_wake + period_ + late(t.cycle, period_);
      if (end > clock_.now()) clock_.advance(end - clock_.now());
    }
    if (supervisor != nullptr && t.cycle % 50 == 0) supervisor->poll();  // as the main thread would, in between
    return go && t.cycle < kLastCycle;
  }
  Supervisor* supervisor = nullptr;

 private:
  MotionCycle& inner_;
  rt::SimClock& clock_;
  rt::Nanos period_;
};

TEST(OverrunLog, OneSummaryLineInsteadOfALinePerOverrunAndEveryEventKept) {
  const config::Config cfg = config::load_embedded_default();
  auto cycle = build_motion_cycle(cfg);
  cycle->activate();
  rt::SimClock clock;
  const rt::LoopConfig lc = loop_config(cfg, 0.0);
  LateCycles task(*cycle, clock, lc.period_ns);
  rt::CycleLoop loop(clock, lc, task);
  LogCapture log;
  // A status interval longer than the run: the summary comes when the loop ends.
  Supervisor supervisor(loop, *cycle, make_naming(cfg), 3600.0);
  std::vector<rt::Event> overrun_events;
  supervisor.on_event = [&](const rt::Event& e) {
    if (e.code == EventCode::kOverrun) overrun_events.push_back(e);
  };
  task.supervisor = &supervisor;
  loop.run();
  supervisor.poll();
  cycle->deactivate();

  std::uint64_t expected = 0, longest = 0;
  rt::Nanos worst = 0;
  for (const Streak& s : kStreaks) {
    expected += s.count;
    longest = std::max(longest, s.count);
    for (std::uint64_t k = s.from; k < s.from + s.count; ++k) worst = std::max(worst, late(k, lc.period_ns));
  }
  ASSERT_EQ(loop.stats().overruns, expected);

  // The event log keeps every one, each with its own lateness, in the cycle after the late one.
  ASSERT_EQ(overrun_events.size(), expected);
  for (const auto& e : overrun_events) {
    ASSERT_TRUE(is_late(e.cycle - 1)) << e.cycle;
    EXPECT_EQ(rt::overrun_lateness(e), late(e.cycle - 1, lc.period_ns)) << e.cycle;
  }

  // The log has one line for all of them, with the figures computed above.
  const auto lines = log.lines_with("overrun");
  ASSERT_EQ(lines.size(), 1u) << "one summary line, not one per overrun; first: " << (lines.empty() ? "" : lines.front());
  const std::string& line = lines.front();
  EXPECT_EQ(line.rfind("warning ", 0), 0u) << line;
  EXPECT_NE(line.find(std::to_string(expected) + " overrun(s)"), std::string::npos) << line;
  EXPECT_NE(line.find("longest streak " + std::to_string(longest) + " (limit " + std::to_string(lc.overrun_limit) + ")"),
            std::string::npos)
      << line;
  EXPECT_NE(line.find(fmt::format("worst {:.1f} us late", static_cast<double>(worst) / 1e3)), std::string::npos) << line;
}

TEST(OverrunTally, SumsUpAndStartsOverAfterEachLine) {
  OverrunTally tally;
  EXPECT_TRUE(tally.empty());
  auto overrun = [](std::uint64_t cycle, double streak, rt::Nanos late_ns) {
    rt::Event e;
    e.code = EventCode::kOverrun;
    e.cycle = cycle;
    e.value = streak;
    e.limit = 4.0;
    const auto bytes = rt::lateness_bytes(late_ns);
    std::copy(bytes.begin(), bytes.end(), e.raw.begin());
    e.raw_len = 8;
    return e;
  };
  tally.add(overrun(10, 1, 1'500));
  tally.add(overrun(11, 2, 90'000));
  tally.add(overrun(40, 1, 7'000));
  EXPECT_EQ(tally.count(), 3u);
  EXPECT_EQ(tally.longest_streak(), 2u);
  EXPECT_EQ(tally.worst_late_ns(), 90'000);
  EXPECT_EQ(tally.take_line(), "3 overrun(s) in cycles 10..40: longest streak 2 (limit 4), worst 90.0 us late");
  EXPECT_TRUE(tally.empty());
  tally.add(overrun(50, 1, 2'000));
  EXPECT_EQ(tally.take_line(), "1 overrun(s) in cycles 50..50: longest streak 1 (limit 4), worst 2.0 us late");
}

}  // namespace
}  // namespace motion::daemon
