// motion-sim: offline studies on motiond's own models and control laws, one subcommand per file.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "tools/motion-sim/compliant_command.hpp"
#include "tools/motion-sim/delta_command.hpp"
#include "tools/motion-sim/flexible_command.hpp"
#include "tools/motion-sim/impedance_command.hpp"
#include "tools/motion-sim/tracking_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"motion-sim: offline studies on motiond's models and control laws"};
  app.require_subcommand(1);
  add_tracking_command(app);
  add_flexible_command(app);
  add_compliant_command(app);
  add_delta_command(app);
  add_impedance_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // also carries a study's own exit code (CLI::RuntimeError)
  } catch (const std::exception& e) {
    std::cerr << "motion-sim: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
