// The `blastfdem` program: run, flow, validate, calibrate.
#include "Commands.h"
#include "LargePages.h"
#include "blast/core/Error.h"

#include <cstdio>
#include <exception>

int main(int argc, char **argv) {
  blast::cli::preferLargePages();
  CLI::App app{"blastfdem: gas flow of explosions in fracturing solids", "blastfdem"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "blastfdem 0.1.0");
  blast::cli::CommandAction chosen;
  blast::cli::addRunCommand(app, chosen);
  blast::cli::addFlowCommand(app, chosen);
  blast::cli::addValidateCommand(app, chosen);
#ifdef BLAST_HAVE_CALIB
  blast::cli::addCalibrateCommand(app, chosen);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  try {
    return chosen ? chosen() : 2;
  } catch (const blast::InputError &e) {
    std::fprintf(stderr, "blastfdem: error: %s\n", e.what());
    return 2;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "blastfdem: run failed: %s\n", e.what());
    return 1;
  }
}
