// motion-sim: offline studies on motiond's own models and laws.
#include <CLI/CLI.hpp>

#include "tools/motion-sim/flexible_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"motion-sim: offline studies on motiond's models and control laws"};
  app.require_subcommand(1);
  add_flexible_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
