// vsing: one binary with subcommands (`vsing --help` lists them), and the one exit-code contract of them
// all (docs/commands.md): 0 done; 1 a user error, one line "vsing: error: <where>: <what>, expected
// <what>"; 2 resumable and not finished (the command said "rerun to continue"); 3 an internal error.
#include <algorithm>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <new>

#include "command.h"
#include "vsing/core/eigen6.h"

namespace {

// The subcommand being parsed when CLI11 gave up (for the "<where>" of the message).
std::string where(const CLI::App& app) {
  for (const CLI::App* s : app.get_subcommands()) return s->get_name();
  return "";
}

// CLI11's help with the default in words after the description ("[default: 1]") instead of "TYPE=1".
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_option_opts(const CLI::Option* opt) const override {
    std::string s = CLI::Formatter::make_option_opts(opt);
    if (opt->get_type_size() != 0 && opt->get_option_text().empty() && !opt->get_default_str().empty()) {
      const std::string d = "=" + opt->get_default_str();
      if (const auto p = s.find(d); p != std::string::npos) s.erase(p, d.size());
    }
    return s;
  }
  std::string make_option_desc(const CLI::Option* opt) const override {
    std::string d = opt->get_description();
    if (shows_default(opt)) d += " [default: " + opt->get_default_str() + "]";
    return d;
  }

 private:
  static bool shows_default(const CLI::Option* opt) {
    const std::string& d = opt->get_default_str();
    return opt->get_type_size() != 0 && opt->get_option_text().empty() && !d.empty() && d != "[]" && !opt->get_required();
  }
};

int internal_error(const std::string& what) {
  std::cerr << "vsing: internal error: " << what
            << "\nThis is a bug in vsing: please report it with the command line and the output of `vsing --version`.\n";
  return 3;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vsing: singularity maps, cylinder reconstruction and active-vision servoing for three-point visual servoing"};
  app.set_version_flag("--version", std::string("vsing ") + VSING_VERSION);
  app.require_subcommand(1);
  app.option_defaults()->always_capture_default();  // --help shows the defaults the code uses
  app.formatter(std::make_shared<HelpFormatter>());
  vsing::app::setup_commands(app);
  // Under a file-size limit (ulimit -f) a write fails with EFBIG and a message, instead of SIGXFSZ killing vsing
  // without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  // A first word that is no command: say so and list them (CLI11 would say "A subcommand is required").
  const auto commands = app.get_subcommands([](CLI::App*) { return true; });
  if (argc > 1 && argv[1][0] != '-' &&
      std::none_of(commands.begin(), commands.end(), [&](CLI::App* s) { return s->check_name(argv[1]); })) {
    std::string names;
    for (const CLI::App* s : commands) names += (names.empty() ? "" : ", ") + s->get_name();
    std::cerr << "vsing: error: unknown command '" << std::string(argv[1]).substr(0, 80) << "', expected one of: " << names
              << " (vsing --help describes them)\n";
    return 1;
  }
  try {
    vsing::eigen6_isa();  // a bad VSING_ISA is reported before any work starts
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // the command printed why (compare: different; sweep: rerun to continue)
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    const std::string sub = where(app);
    const std::string help = sub.empty() ? "vsing --help" : "vsing " + sub + " --help";
    // A validator's message starts with the option ("--count: found '0', expected ..."); the parser's own
    // messages are sentences ("--poses is required").
    const bool validator = dynamic_cast<const CLI::ValidationError*>(&e) != nullptr;
    std::string what = e.what();
    if (!validator) what += ", expected what `" + help + "` lists";
    std::cerr << "vsing: error: " << (sub.empty() ? "" : sub + (validator ? " " : ": ")) << what << "\n";
    return 1;
  } catch (const vsing::Error& e) {
    std::cerr << "vsing: error: " << e.what() << "\n";
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "vsing: error: " << e.what() << "\n";  // names the path and the system's reason
    return 1;
  } catch (const std::bad_alloc&) {
    return internal_error("out of memory (a size that was not checked up front)");
  } catch (const std::exception& e) {
    return internal_error(e.what());
  }
  return 0;
}
