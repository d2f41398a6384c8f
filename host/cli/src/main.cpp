// phormica: design, simulate, flash and replay controllers for pheromone-based robot swarms.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "commands.h"

#if defined(__x86_64__) && defined(__AVX2__)
// A build for x86-64-v3 (PHORMICA_X86_64_V3, docs/performance.md) on a processor without AVX2:
// say so before any static initialiser runs vector code (priority 101 comes first), in a function
// compiled for the x86-64 baseline.
__attribute__((constructor(101), target("arch=x86-64"))) static void require_x86_64_v3() {
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("bmi2")) {
    std::fputs(
        "phormica: this build uses x86-64-v3 instructions (AVX2, BMI2) that this processor lacks; "
        "configure with -DPHORMICA_X86_64_V3=OFF and rebuild\n",
        stderr);
    std::_Exit(phormica::cli::kExitInternal);
  }
}
#endif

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
