// motiond: the motion controller daemon. Parses the command line, loads the config and hands
// over to run_daemon; everything else lives in the libraries.
#include <cstdio>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "config/loader.hpp"
#include "config/kinds.hpp"
#include "daemon/assembly/config_checks.hpp"
#include "daemon/service/runtime.hpp"

namespace {

int print_errors(const motion::config::ConfigException& e) {
  for (const auto& err : e.errors()) std::cerr << err.to_string() << '\n';
  std::cerr << e.errors().size() << " error(s) in the configuration\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"motiond - hard-real-time multi-axis motion controller"};
  std::string config_file;
  std::string check_file;
  bool print_default = false;
  double duration_s = 0.0;
  std::string clock;
  std::string stats_json;
  std::string log_level;
  app.add_option("--config", config_file, "YAML configuration file (default: the embedded default)")->check(CLI::ExistingFile);
  app.add_option("--check-config", check_file, "validate a configuration file and exit (0 = valid)");
  app.add_flag("--print-default-config", print_default, "print the embedded default configuration and exit");
  app.add_option("--duration", duration_s, "stop cleanly after this many seconds (default: until SIGINT/SIGTERM)")
      ->check(CLI::PositiveNumber);
  app.add_option("--clock", clock, "real: CLOCK_MONOTONIC; sim: simulated time, as fast as the CPU allows")
      ->check(CLI::IsMember({"real", "sim"}));
  app.add_option("--stats-json", stats_json, "write the exit summary as JSON to this file");
  app.add_option("--log-level", log_level, "override log.level")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    std::cerr << app.help();
    return 2;
  }

  if (print_default) {
    std::fwrite(motion::config::embedded_default_yaml().data(), 1, motion::config::embedded_default_yaml().size(), stdout);
    return 0;
  }
  if (!check_file.empty()) {
    try {
      motion::config::load_file(check_file, motion::daemon::config_checks());
      std::cout << check_file << ": valid\n";
      return 0;
    } catch (const motion::config::ConfigException& e) {
      return print_errors(e);
    }
  }

  motion::config::Config config;
  try {
    const auto checks = motion::daemon::config_checks();
    config = config_file.empty() ? motion::config::load_embedded_default(checks)
                                 : motion::config::load_file(config_file, checks);
  } catch (const motion::config::ConfigException& e) {
    return print_errors(e);
  }
  if (!clock.empty()) config.clock = *motion::config::parse_word<motion::config::ClockKind>(clock);  // CLI11 checked the word
  spdlog::set_level(spdlog::level::from_str(log_level.empty() ? config.log.level : log_level));
  spdlog::info("configuration: {}", config.source);

  motion::daemon::RunOptions options;
  options.duration_s = duration_s;
  options.stats_json = stats_json;
  return motion::daemon::run_daemon(config, options);
}
