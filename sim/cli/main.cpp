// The `blursim` command: subcommands register themselves (command_registry.hpp); this file parses
// the command line and maps errors to exit codes (models/common/errors.hpp).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <iostream>

#include "models/common/errors.hpp"
#include "sim/cli/command_registry.hpp"
#include "traces/format/trace_error.hpp"

// A function-try-block: even building the command line may throw (std::bad_alloc).
int main(int argc, char** argv) try {
  using blursim::ExitCode;
  CLI::App app{
      "blursim: a cycle-level simulator of a GPU raster pipeline with stochastic motion "
      "and defocus blur.\nExit codes: 0 success, 1 internal error, 2 usage or "
      "configuration error, 3 bad input data (trace, scene, image).",
      "blursim"};
  app.require_subcommand(1);
  app.fallthrough(false);
  for (const auto& entry : blursim::cli::CommandRegistry::all()) entry.factory(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return static_cast<int>(ExitCode::usage);
  } catch (const blursim::UserError& e) {
    std::cerr << "blursim: error: " << e.what() << '\n';
    return static_cast<int>(e.code());
  } catch (const blursim::traces::TraceError& e) {
    std::cerr << "blursim: error: " << e.what() << '\n';
    return static_cast<int>(ExitCode::bad_input);
  } catch (const std::exception& e) {
    std::cerr
        << "blursim: internal error: " << e.what()
        << "\n(this is a bug in blursim; please report it with the command line and config)\n";
    return static_cast<int>(ExitCode::internal);
  }
  std::fflush(stdout);
  return static_cast<int>(ExitCode::ok);
} catch (...) {
  std::fputs("blursim: internal error while starting\n", stderr);
  return static_cast<int>(blursim::ExitCode::internal);
}
