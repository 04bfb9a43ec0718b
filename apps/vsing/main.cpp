// vsing: one binary with subcommands (`vsing --help` lists them).
#include <csignal>
#include <iostream>

#include "command.h"
#include "vsing/core/eigen6.h"

int main(int argc, char** argv) {
  CLI::App app{"vsing: singularity maps, cylinder reconstruction and active-vision servoing for three-point visual servoing"};
  app.set_version_flag("--version", std::string("vsing ") + VSING_VERSION);
  app.require_subcommand(1);
  vsing::app::setup_commands(app);
  // Under a file-size limit (ulimit -f) a write fails with EFBIG and a message, instead of SIGXFSZ killing vsing
  // without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    vsing::eigen6_isa();  // a bad VSING_ISA is reported before any work starts
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const vsing::Error& e) {
    std::cerr << "vsing: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "vsing: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
