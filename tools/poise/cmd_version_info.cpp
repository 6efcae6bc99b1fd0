// `poise about`: versions and the exactness policy, for bug reports.
#include <iostream>

#include <CGAL/version.h>

#include "command.hpp"

namespace {
void setup_about(CLI::App& app) {
  auto* cmd = app.add_subcommand("about", "print versions and the exactness policy");
  cmd->callback([] {
    std::cout << "poise 0.1.0 (LGPL-3.0-or-later)\n"
              << "CGAL " << CGAL_VERSION_STR << " (Epeck: exact rationals, interval-filtered)\n"
              << "certified answers use exact rational arithmetic on the input as written;\n"
              << "floating point is used only for drawing, dynamics and simulation\n";
  });
}
}  // namespace

POISE_REGISTER_COMMAND("about", setup_about);
