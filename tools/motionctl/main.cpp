// motionctl: the command line over motiond's DDS topics.
// Exit status: 0 ok, 1 command rejected (the daemon's reason on stderr), 2 no daemon within the
// timeout, 3 usage or local error.

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <thread>

#include "dds/motion_client.hpp"
#include "tools/motionctl/identify_run.hpp"
#include "tools/motionctl/recording.hpp"
#include "tools/motionctl/stats_view.hpp"
#include "tools/common/stop_signals.hpp"
#include "tools/motionctl/status_view.hpp"

namespace {

using motion::dds::CommandKind;
using motion::dds::CommandRequest;
using motion::motionctl::print_status;
using motion::motionctl::status_json;
using nlohmann::json;

constexpr int kExitRejected = 1;
constexpr int kExitNoDaemon = 2;
constexpr int kExitError = 3;

struct Global {
  int domain = 0;
  double timeout_s = 5.0;
  bool json = false;
  std::string pki;
  std::string identity = "operator";
  std::vector<std::string> interfaces{"127.0.0.1"};
  std::vector<std::string> peers{"127.0.0.1"};
};

struct Exit {
  int code;
};

motion::rt::Nanos nanos(double s) { return motion::rt::from_seconds(s); }

class Session {
 public:
  Session(const Global& g, bool commands, motion::dds::MotionClient::Options options = {}) : g_(g) {
    options.commands = commands;
    motion::dds::ParticipantConfig pc;
    pc.domain_id = g.domain;
    pc.name = "motionctl";
    pc.transport.udp_interfaces = g.interfaces;
    pc.transport.initial_peers = g.peers;
    if (!g.pki.empty()) pc.security = motion::dds::SecurityConfig::from_pki_dir(g.pki, g.identity);
    participant_ = std::make_unique<motion::dds::Participant>(pc);
    client_ = std::make_unique<motion::dds::MotionClient>(*participant_, std::move(options));
    if (!client_->wait_for_daemon(nanos(g.timeout_s))) {
      std::cerr << "motionctl: no motiond found on DDS domain " << g.domain << " within " << g.timeout_s << " s\n";
      throw Exit{kExitNoDaemon};
    }
  }

  motion::dds::MotionClient& client() { return *client_; }

  motion::dds::StateSample state() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(g_.timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
      if (auto s = client_->latest_state(); s && !s->cycles.empty()) return *s;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::cerr << "motionctl: motiond publishes no state\n";
    throw Exit{kExitNoDaemon};
  }

  void command(CommandRequest r) {
    if (!client_->can_command()) {
      std::cerr << "motionctl: this identity is not permitted to send commands\n";
      throw Exit{kExitRejected};
    }
    auto reply = client_->send(std::move(r), nanos(g_.timeout_s));
    if (!reply) {
      std::cerr << "motionctl: no reply from motiond within " << g_.timeout_s << " s\n";
      throw Exit{kExitNoDaemon};
    }
    if (g_.json) {
      std::cout << json{{"accepted", reply->accepted},
                        {"reason", motion::dds::reject_reason_name(reply->reason)},
                        {"message", reply->message},
                        {"request_id", reply->request_id}}
                       .dump()
                << "\n";
    } else if (reply->accepted) {
      std::cout << "accepted\n";
    }
    if (!reply->accepted) {
      std::cerr << "motionctl: rejected (" << motion::dds::reject_reason_name(reply->reason) << "): " << reply->message << "\n";
      throw Exit{kExitRejected};
    }
  }

 private:
  const Global& g_;
  std::unique_ptr<motion::dds::Participant> participant_;
  std::unique_ptr<motion::dds::MotionClient> client_;
};

// "X,Y,Z" → three numbers (m).
std::vector<double> parse_point(const std::string& text) {
  std::vector<double> out;
  try {
    for (std::size_t at = 0; at <= text.size();) {
      const auto comma = text.find(',', at);
      const std::string item = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
      std::size_t used = 0;
      out.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument("number");
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
  } catch (const std::exception&) {
    out.clear();
  }
  if (out.size() != 3) {
    std::cerr << "motionctl: --cartesian '" << text << "' is not X,Y,Z (metres)\n";
    throw Exit{kExitError};
  }
  return out;
}

CommandRequest simple(CommandKind kind) {
  CommandRequest r;
  r.kind = static_cast<std::uint8_t>(kind);
  return r;
}

std::uint8_t profile_code(const std::string& name) {
  if (name == "quintic") return 0;
  if (name == "trapezoidal") return 1;
  if (name == "jerk_limited") return 2;
  std::cerr << "motionctl: unknown profile '" << name << "' (quintic, trapezoidal, jerk_limited)\n";
  throw Exit{kExitError};
}

// "T:Q1,Q2,..." → a waypoint at T seconds with one position per axis.
motion::dds::WaypointRequest parse_waypoint(const std::string& text) {
  motion::dds::WaypointRequest w;
  const auto colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no ':'");
    std::size_t used = 0;
    w.time_s = std::stod(text.substr(0, colon), &used);
    if (used != colon) throw std::invalid_argument("time");
    std::string rest = text.substr(colon + 1);
    for (std::size_t at = 0; at <= rest.size();) {
      const auto comma = rest.find(',', at);
      const std::string item = rest.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
      w.positions_rad.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument("position");
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
  } catch (const std::exception&) {
    std::cerr << "motionctl: --point '" << text << "' is not T:Q1[,Q2...] (seconds, then radians)\n";
    throw Exit{kExitError};
  }
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  Global g;
  if (const char* d = std::getenv("MOTION_DDS_DOMAIN")) g.domain = std::atoi(d);
  CLI::App app{"motionctl: status, commands and recordings of motiond over DDS"};
  app.require_subcommand(1);
  // Global options may come anywhere, also after the subcommand (`motionctl status --json`):
  // a subcommand hands what it does not know to its parent. Set before the subcommands are
  // made, which inherit it (nested ones too: `gains get --json`).
  app.fallthrough();
  app.add_option("--domain", g.domain, "DDS domain id (env MOTION_DDS_DOMAIN)")->check(CLI::Range(0, 232));
  app.add_option("--timeout", g.timeout_s, "seconds to wait for motiond and for replies")->check(CLI::PositiveNumber);
  app.add_flag("--json", g.json, "machine-readable output");
  app.add_option("--pki", g.pki, "DDS-Security PKI directory (tools/make-test-pki.sh layout); off if empty");
  app.add_option("--identity", g.identity, "identity in the PKI directory");
  app.add_option("--interface", g.interfaces, "UDPv4 interfaces (default 127.0.0.1)");
  app.add_option("--peer", g.peers, "initial peers (default 127.0.0.1)");

  auto* status = app.add_subcommand("status", "table of axes");
  auto* stats_cmd = app.add_subcommand("stats", "motiond/stats: cycle timing, drops, and each bus's link (frames, DC phase error)");
  auto* watch = app.add_subcommand("watch", "live view, refreshed");
  double watch_interval = 0.5;
  int watch_count = 0;
  watch->add_option("--interval", watch_interval, "seconds between refreshes")->check(CLI::PositiveNumber);
  watch->add_option("--count", watch_count, "stop after N refreshes (0 = until interrupted)");
  auto* enable = app.add_subcommand("enable", "enable the group");
  auto* disable = app.add_subcommand("disable", "disable the group");
  auto* stop = app.add_subcommand("stop", "quick stop (group stop)");
  auto* reset = app.add_subcommand("reset", "fault reset");

  auto* move = app.add_subcommand("move", "move axes to positions, or the tool point along a line (--cartesian)");
  std::vector<std::string> move_axes;
  std::vector<double> move_positions;
  double move_v = 0.0, move_a = 0.0, move_j = 0.0;
  std::string move_profile = "quintic";
  std::string move_cartesian, move_group;
  double move_duration = 0.0;
  auto* axis_opt = move->add_option("--axis", move_axes, "axis name or index (repeat for several)");
  auto* position_opt = move->add_option("--position", move_positions, "target (rad), one per --axis");
  auto* cartesian_opt = move->add_option("--cartesian", move_cartesian,
                                         "X,Y,Z (m): a straight line of the tool point from where it is, through the "
                                         "robot's IK; checked for reach and singularity before anything moves");
  move->add_option("--group", move_group, "with --cartesian: the group (default: the one motiond serves)")->needs(cartesian_opt);
  move->add_option("--duration", move_duration, "with --cartesian: seconds, at least; 0 = as short as the limits allow")
      ->needs(cartesian_opt)
      ->check(CLI::NonNegativeNumber);
  axis_opt->excludes(cartesian_opt);
  position_opt->excludes(cartesian_opt);
  move->add_option("--velocity", move_v, "velocity limit (rad/s); 0 = the axis limit");
  move->add_option("--acceleration", move_a, "acceleration limit (rad/s^2)");
  move->add_option("--jerk", move_j, "jerk limit (rad/s^3)");
  move->add_option("--profile", move_profile, "quintic, trapezoidal or jerk_limited");

  auto* trajectory = app.add_subcommand("trajectory", "through timed waypoints, from where the axes are");
  std::vector<std::string> path_axes;
  std::vector<std::string> path_points;
  double path_v = 0.0, path_a = 0.0, path_j = 0.0;
  trajectory->add_option("--axis", path_axes, "axis name or index (repeat for several)")->required();
  trajectory->add_option("--point", path_points, "T:Q1[,Q2...] — reach these positions (rad, one per --axis) T s after the start; repeat")
      ->required();
  trajectory->add_option("--velocity", path_v, "velocity limit (rad/s); 0 = the axis limit");
  trajectory->add_option("--acceleration", path_a, "acceleration limit (rad/s^2)");
  trajectory->add_option("--jerk", path_j, "jerk limit (rad/s^3)");

  auto* law = app.add_subcommand("law", "the group's control law");
  law->require_subcommand(1);
  auto* law_set = law->add_subcommand("set", "switch to a prepared law (the group must be disabled)");
  std::string law_name;
  law_set->add_option("name", law_name, "pid, ctc, robust_ctc, adaptive_ctc or impedance")->required();

  auto* jog = app.add_subcommand("jog", "velocity jog with a deadman deadline");
  std::vector<std::string> jog_axes;
  std::vector<double> jog_velocities;
  double jog_deadline_ms = 200.0;
  jog->add_option("--axis", jog_axes, "axis name or index")->required();
  jog->add_option("--velocity", jog_velocities, "rad/s, one per --axis")->required();
  jog->add_option("--deadline-ms", jog_deadline_ms, "stop this long after receipt unless renewed");

  auto* gains = app.add_subcommand("gains", "controller gains");
  gains->require_subcommand(1);
  auto* gains_get = gains->add_subcommand("get", "show the gains");
  auto* gains_set = gains->add_subcommand("set", "set gains of axes");
  std::vector<std::string> gain_axes;
  motion::dds::AxisGains new_gains;
  gains_set->add_option("--axis", gain_axes, "axis name or index")->required();
  gains_set->add_option("--kp", new_gains.kp)->required();
  gains_set->add_option("--ki", new_gains.ki)->required();
  gains_set->add_option("--kd", new_gains.kd)->required();
  gains_set->add_option("--kaw", new_gains.kaw);

  auto* impedance = app.add_subcommand("impedance", "the Cartesian impedance law's gains");
  impedance->require_subcommand(1);
  auto* impedance_set = impedance->add_subcommand("set", "K_d and B_d of one task axis, reached over the law's gain ramp");
  std::string impedance_axis, impedance_group;
  double impedance_k = 0.0, impedance_b = 0.0;
  impedance_set->add_option("--axis", impedance_axis, "task axis: x, y, z, rx, ry, rz")->required();
  impedance_set->add_option("--stiffness", impedance_k, "K_d (N/m; N m/rad on rx, ry, rz)")->required();
  impedance_set->add_option("--damping", impedance_b, "B_d (N s/m; N m s/rad on rx, ry, rz)")->required();
  impedance_set->add_option("--group", impedance_group, "the group (default: the one motiond serves)");

  auto* force = app.add_subcommand("force", "a contact force target along a task axis (the impedance law's force loop)");
  auto* force_clear = force->add_subcommand("clear", "back to position along the axis");
  std::string force_axis, force_target, force_group;
  force->add_option("--axis", force_axis, "task axis: x, y or z")->required();
  force->add_option("--target", force_target, "N (the surface's force on the tool along the axis), or off");
  force->add_option("--group", force_group, "the group (default: the one motiond serves)");

  auto* record = app.add_subcommand("record", "record every cycle of every axis to CSV");
  double record_s = 5.0;
  std::string record_out;
  record->add_option("--duration", record_s, "seconds")->required()->check(CLI::PositiveNumber);
  record->add_option("--out", record_out, "CSV file")->required();

  auto* identify = app.add_subcommand("identify", "identify the group's dynamics: motiond excites it, records, fits and writes a URDF");
  motion::motionctl::IdentifyRequest identify_request;
  identify->add_option("--group", identify_request.group, "the group (default: the one motiond serves)");
  identify->add_option("--duration", identify_request.duration_s, "seconds of excitation (after a move to its start)")->required();
  identify->add_option("--out", identify_request.out, "the URDF motiond writes: an absolute path (motiond's working directory is not this one)")->required();

  auto* plot = app.add_subcommand("plot", "plot a recording (tracking, following error) to PNG");
  std::string plot_in, plot_out;
  plot->add_option("csv", plot_in, "recording")->required()->check(CLI::ExistingFile);
  plot->add_option("--out", plot_out, "PNG file")->required();

  CLI11_PARSE(app, argc, argv);

  // Fast DDS logs to stdout by default; stdout is for data (and --json), so its messages go to
  // stderr, errors only.
  namespace flog = eprosima::fastdds::dds;
  flog::Log::ClearConsumers();
  flog::Log::RegisterConsumer(std::unique_ptr<flog::LogConsumer>(new flog::StdoutErrConsumer));
  flog::Log::SetVerbosity(flog::Log::Error);

  try {
    if (plot->parsed()) {
      motion::motionctl::plot_csv(plot_in, plot_out);
      if (g.json) std::cout << json{{"png", plot_out}}.dump() << "\n";
      return 0;
    }
    if (status->parsed()) {
      Session s(g, false);
      auto st = s.state();
      auto stats = s.client().latest_stats();
      if (g.json) {
        std::cout << status_json(st, stats).dump(2) << "\n";
      } else {
        print_status(st, stats);
      }
      return 0;
    }
    if (stats_cmd->parsed()) {
      Session s(g, false);  // waits for motiond's stats
      const auto stats = s.client().latest_stats();
      if (!stats) {
        std::cerr << "motionctl: motiond publishes no stats\n";
        return kExitNoDaemon;
      }
      if (g.json) {
        std::cout << motion::motionctl::stats_json(*stats).dump(2) << "\n";
      } else {
        motion::motionctl::print_stats(*stats);
      }
      return 0;
    }
    if (watch->parsed()) {
      Session s(g, false);
      for (int i = 0; watch_count == 0 || i < watch_count; ++i) {
        auto st = s.state();
        if (g.json) {
          std::cout << status_json(st, s.client().latest_stats()).dump() << std::endl;
        } else {
          std::printf("\033[H\033[2J");
          print_status(st, s.client().latest_stats());
          std::fflush(stdout);
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(watch_interval));
      }
      return 0;
    }
    if (enable->parsed()) Session(g, true).command(simple(CommandKind::kEnable));
    if (disable->parsed()) Session(g, true).command(simple(CommandKind::kDisable));
    if (stop->parsed()) Session(g, true).command(simple(CommandKind::kQuickStop));
    if (reset->parsed()) Session(g, true).command(simple(CommandKind::kFaultReset));
    if (move->parsed() && !move_cartesian.empty()) {
      CommandRequest r = simple(CommandKind::kMoveCartesian);
      r.values = parse_point(move_cartesian);
      r.group = move_group;
      r.duration_s = move_duration;
      Session(g, true).command(r);
    } else if (move->parsed()) {
      if (move_axes.empty() || move_positions.empty()) {
        std::cerr << "motionctl: move needs --axis and --position, or --cartesian X,Y,Z\n";
        throw Exit{kExitError};
      }
      CommandRequest r = simple(CommandKind::kMove);
      r.axes = move_axes;
      r.values = move_positions;
      r.velocity_limit_rad_s = move_v;
      r.acceleration_limit_rad_s2 = move_a;
      r.jerk_limit_rad_s3 = move_j;
      r.trajectory_type = profile_code(move_profile);
      Session(g, true).command(r);
    }
    if (trajectory->parsed()) {
      CommandRequest r = simple(CommandKind::kTrajectory);
      r.axes = path_axes;
      r.velocity_limit_rad_s = path_v;
      r.acceleration_limit_rad_s2 = path_a;
      r.jerk_limit_rad_s3 = path_j;
      for (const auto& p : path_points) r.waypoints.push_back(parse_waypoint(p));
      Session(g, true).command(r);
    }
    if (law_set->parsed()) {
      CommandRequest r = simple(CommandKind::kSetLaw);
      r.law = law_name;
      Session(g, true).command(r);
    }
    if (jog->parsed()) {
      CommandRequest r = simple(CommandKind::kJog);
      r.axes = jog_axes;
      r.values = jog_velocities;
      r.deadline_ns = motion::rt::from_seconds(jog_deadline_ms * 1e-3);
      Session(g, true).command(r);
    }
    if (gains_set->parsed()) {
      CommandRequest r = simple(CommandKind::kSetGains);
      r.axes = gain_axes;
      r.gains = new_gains;
      Session(g, true).command(r);
    }
    if (gains_get->parsed()) {
      Session s(g, false);
      auto stats = s.client().latest_stats();
      json axes = json::array();
      for (std::size_t i = 0; i < stats->axis_names.size() && i < stats->gains.size(); ++i) {
        const auto& k = stats->gains[i];
        axes.push_back({{"name", stats->axis_names[i]}, {"kp", k.kp}, {"ki", k.ki}, {"kd", k.kd}, {"kaw", k.kaw}});
        if (!g.json) std::printf("%-12s kp %10.4g  ki %10.4g  kd %10.4g  kaw %10.4g\n", stats->axis_names[i].c_str(), k.kp, k.ki, k.kd, k.kaw);
      }
      if (g.json) std::cout << json{{"law", stats->law}, {"axes", axes}}.dump(2) << "\n";
      if (!g.json) std::printf("law %s\n", stats->law.c_str());
    }
    if (impedance_set->parsed()) {
      CommandRequest r = simple(CommandKind::kImpedanceGains);
      r.task_axis = impedance_axis;
      r.stiffness = impedance_k;
      r.damping = impedance_b;
      r.group = impedance_group;
      Session(g, true).command(r);
    }
    if (force->parsed()) {
      const bool off = force_clear->parsed() || force_target == "off";
      if (!off && force_target.empty()) {
        std::cerr << "motionctl: force needs --target N, --target off or the subcommand clear\n";
        throw Exit{kExitError};
      }
      CommandRequest r = simple(off ? CommandKind::kForceClear : CommandKind::kForceTarget);
      r.task_axis = force_axis;
      r.group = force_group;
      if (!off) {
        try {
          std::size_t used = 0;
          r.force_n = std::stod(force_target, &used);
          if (used != force_target.size()) throw std::invalid_argument("number");
        } catch (const std::exception&) {
          std::cerr << "motionctl: --target '" << force_target << "' is not a force in N or off\n";
          throw Exit{kExitError};
        }
      }
      Session(g, true).command(r);
    }
    if (identify->parsed()) {
      Session s(g, true);
      return motion::motionctl::run_identify(s.client(), identify_request, g.json, g.timeout_s);
    }
    if (record->parsed()) {
      std::mutex m;
      std::vector<motion::dds::CycleTelemetry> cycles;
      std::vector<std::string> names;
      std::atomic<bool> recording{false};
      motion::dds::MotionClient::Options o;
      o.reliable_state = true;
      o.state_depth = 256;
      o.on_state = [&](const motion::dds::StateSample& s) {
        if (!recording.load()) return;
        std::lock_guard<std::mutex> lock(m);
        if (names.empty()) names = s.axis_names;
        cycles.insert(cycles.end(), s.cycles.begin(), s.cycles.end());
      };
      Session s(g, false, o);
      const motion::tools::StopSignals signals;  // Ctrl-C or SIGTERM: end early, keep what was recorded
      recording = true;
      const auto t0 = std::chrono::steady_clock::now();
      const bool tty = isatty(STDERR_FILENO);
      auto next_report = t0;
      for (;;) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::size_t n;
        {
          std::lock_guard<std::mutex> lock(m);
          n = cycles.size();
        }
        const bool done = elapsed >= record_s || signals.requested();
        if (done || std::chrono::steady_clock::now() >= next_report) {
          std::fprintf(stderr, "%srecording %.1f / %.1f s, %zu cycles%s", tty ? "\r" : "", std::min(elapsed, record_s), record_s, n,
                       tty ? "   " : "\n");
          next_report += std::chrono::milliseconds(tty ? 100 : 1000);
        }
        if (done) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (signals.requested()) std::fprintf(stderr, "recording ended early by a signal; writing what it has\n");
      recording = false;
      if (tty) std::fprintf(stderr, "\n");
      std::lock_guard<std::mutex> lock(m);
      std::uint64_t gaps = 0;
      for (std::size_t i = 1; i < cycles.size(); ++i) gaps += cycles[i].cycle - cycles[i - 1].cycle - 1;
      motion::motionctl::write_csv(record_out, names, cycles);
      if (g.json) {
        std::cout << json{{"out", record_out}, {"cycles", cycles.size()}, {"missing_cycles", gaps}, {"axes", names}}.dump() << "\n";
      } else {
        std::printf("%zu cycles of %zu axes to %s (%llu missing)\n", cycles.size(), names.size(), record_out.c_str(),
                    static_cast<unsigned long long>(gaps));
      }
    }
    return 0;
  } catch (const Exit& e) {
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "motionctl: " << e.what() << "\n";
    return kExitError;
  }
}
