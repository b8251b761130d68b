// hvsa: the command line. Parse, run the chosen subcommand, map errors to exit
// codes (0 ok, 1 bad data, 2 bad usage).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <new>
#include <vector>

#include "commands.h"
#include "hvsa/errors.h"

int main(int argc, char** argv) {
  CLI::App app{"hvsa: structure recovery by hybrid variational surface approximation "
               "(Wu & Kobbelt 2005)"};
  app.require_subcommand(1);
  const std::vector<hvsa::cli::Command> commands = {
      hvsa::cli::add_approximate_command(app),
      hvsa::cli::add_simplify_command(app),
      hvsa::cli::add_distance_command(app),
      hvsa::cli::add_render_command(app),
      hvsa::cli::add_export_step_command(app),
  };

  // CLI11 reports an unknown command as "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const auto& c : commands) known = known || c.app->get_name() == argv[1];
    if (!known) {
      std::cerr << "hvsa: error: unknown command '" << argv[1]
                << "' (expected approximate, simplify, distance or render; see hvsa --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    if (msg.empty()) msg = "invalid command line";
    std::cerr << "hvsa: error: " << msg << " (see hvsa --help)\n";
    return 2;
  }
  try {
    for (const auto& c : commands)
      if (*c.app) {
        const int code = c.run();
        // A result printed to a full disk or a closed pipe is lost: say so.
        std::cout.flush();
        if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
          std::cerr << "hvsa: error: standard output: write failed\n";
          return 1;
        }
        return code;
      }
  } catch (const hvsa::UsageError& e) {
    std::cerr << "hvsa: error: " << e.what() << "\n";
    return 2;
  } catch (const hvsa::InputError& e) {
    std::cerr << "hvsa: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "hvsa: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "hvsa: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
