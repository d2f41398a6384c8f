// phormica: design, simulate, flash and replay controllers for pheromone-based robot swarms.
#include <cstdio>
#include <exception>

#include "commands.h"

int main(int argc, char** argv) {
  using namespace phormica::cli;
  CLI::App app{
      "Phormica: automatic design, simulation, flashing and hardware-in-the-loop replay for "
      "e-puck swarms that coordinate through an artificial pheromone.",
      "phormica"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "phormica 0.1.0");
  register_controller_commands(app);
  register_compare_commands(app);
  register_design_commands(app);
  register_flash_commands(app);
  register_irace_commands(app);
  register_sim_commands(app);
  register_replay_commands(app);
  register_remote_commands(app);
  register_robot_commands(app);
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
    return kExitBadInput;
  } catch (const BadInput& e) {
    std::fprintf(stderr, "phormica: %s\n", e.what());
    return kExitBadInput;
  } catch (const ExitStatus& e) {
    return e.code;
  } catch (const Failure& e) {
    std::fprintf(stderr, "phormica: %s\n", e.what());
    return kExitInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "phormica: internal error: %s\n", e.what());
    return kExitInternal;
  }
  return kExitOk;
}
