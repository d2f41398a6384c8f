// `phormica irace-export DIR`: a directory the real irace 3.5 (R package, Debian r-cran-irace)
// tunes as it is: the Habanero grammar as irace parameters, a scenario, the simulation seeds as
// instances, a target runner that evaluates one configuration on one seed with `phormica
// simulate --cost`, and a script that compiles irace's best configuration into a blob
// (docs/design.md, "irace interop").
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "phormica/design/habanero.h"
#include "phormica/design/irace.h"
#include "phormica/sim/mission_io.h"
#include "seeds.h"

namespace phormica::cli {
namespace {

namespace fs = std::filesystem;
namespace irace = phormica::design::irace;

// irace 3.5 refuses a deterministic scenario with fewer instances than firstTest (checkScenario).
constexpr size_t kMinInstances = 5;
// More iterations than this leave each iteration a handful of runs; the cap also keeps irace's
// minimum-budget product far from overflow.
constexpr int kMaxIterations = 1000;

struct IraceExportArgs {
  std::string dir;
  std::string mission = "decision_making";
  uint64_t budget = 100000;
  std::string seeds = "1..1000";
  int iterations = 0;
  unsigned parallel = 0;
  uint64_t seed = 1;
};

// The mission as JSON text: a built-in one's embedded text, or the file's content, once it
// has been checked to load.
std::string mission_text(const std::string& name_or_path, sim::Mission& mission) {
  try {
    mission = sim::load_mission(name_or_path);
  } catch (const sim::MissionError& e) {
    throw BadInput(e.what());
  }
  if (mission.source.rfind("builtin:", 0) == 0) {
    return std::string(sim::builtin_mission_text(name_or_path));
  }
  std::ifstream in(name_or_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw BadInput(fmt::format("cannot read {}: {}", name_or_path, std::strerror(errno)));
  return text.str();
}

// A path inside single quotes for sh: each ' becomes '\''.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string phormica_path() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("phormica") : self.string();
}

// Reads the script's own directory and the phormica executable (PHORMICA overrides it).
std::string script_prologue() {
  return "here=$(CDPATH= cd -- \"$(dirname -- \"$0\")\" && pwd) || exit 1\n"
         "phormica=${PHORMICA:-" +
         shell_quoted(phormica_path()) + "}\n";
}

std::string target_runner(const sim::Mission& m) {
  const std::string cost = m.goal == sim::Goal::kMaximise
                               ? "# " + m.name + ", negated as the mission maximises it.\n"
                               : "# " + m.name + ", which the mission minimises.\n";
  return "#!/bin/sh\n"
         "# irace target runner, written by `phormica irace-export` (docs/design.md).\n"
         "# irace 3.5 calls it as\n"
         "#   target-runner ID_CONFIGURATION ID_INSTANCE SEED INSTANCE [BOUND] CONFIGURATION...\n"
         "# INSTANCE is the simulation seed (a line of instances.txt); irace's SEED is not used,\n"
         "# the scenario being deterministic. CONFIGURATION is an AutoMoDe description\n"
         "# (--nstates 2 --s0 0 ...). Prints one number, the cost irace minimises: the score of\n" +
         cost + "# PHORMICA=/path/to/phormica overrides the executable.\n" + script_prologue() +
         "if [ \"$#\" -lt 5 ]; then\n"
         "  echo \"target-runner: expected ID_CONFIGURATION ID_INSTANCE SEED INSTANCE"
         " CONFIGURATION..., got $# arguments\" >&2\n"
         "  exit 2\n"
         "fi\n"
         "instance=$4\n"
         "shift 4\n"
         "# A bound (irace's adaptive capping, off here) would come before the first switch.\n"
         "case \"$1\" in --*) ;; *) shift ;; esac\n"
         "exec \"$phormica\" simulate --mission \"$here/mission.json\" --seeds \"$instance\""
         " --threads 1 --cost -- \"$@\"\n";
}

// irace's best configuration: the first of the last iteration's elites (ranked by irace), its
// switches rebuilt with irace's own buildCommandLine, as irace prints them at the end.
std::string best_controller_script() {
  return "#!/bin/sh\n"
         "# Writes irace's best configuration (the first final elite in irace.Rdata) as best.txt\n"
         "# (AutoMoDe text) and best.blob, written by `phormica irace-export` (docs/design.md).\n"
         "# Usage: ./best-controller [IRACE_RDATA]   (default: irace.Rdata beside this script)\n"
         "# PHORMICA=/path/to/phormica overrides the executable.\n" +
         script_prologue() +
         "log=${1:-\"$here/irace.Rdata\"}\n"
         "Rscript --vanilla -e '\n"
         "  r <- irace::read_logfile(commandArgs(TRUE)[1])\n"
         "  e <- irace::getFinalElites(r, n = 1)\n"
         "  p <- r$parameters\n"
         "  x <- irace::removeConfigurationsMetaData(e)[1, p$names, drop = FALSE]\n"
         "  cat(trimws(irace::buildCommandLine(x, p$switches)), \"\\n\", sep = \"\")\n"
         "  cost <- r$experiments[, as.character(e$.ID.)]\n"
         "  message(sprintf(\"irace best: configuration %s, mean cost %.6g on %d instances\",\n"
         "                  e$.ID., mean(cost, na.rm = TRUE), sum(!is.na(cost))))\n"
         "' \"$log\" > \"$here/best.txt\" || exit 1\n"
         "exec \"$phormica\" compile -o \"$here/best.blob\" \"$here/best.txt\"\n";
}

// Seeds for a held-out check of irace's best: the 30 after the largest tuning seed.
std::string held_out_seeds(const std::vector<uint64_t>& seeds) {
  const uint64_t last = *std::max_element(seeds.begin(), seeds.end());
  return fmt::format("{}..{}", last + 1, last + 30);
}

std::string readme(const sim::Mission& m, const IraceExportArgs& a,
                   const std::vector<uint64_t>& seeds) {
  return fmt::format(
      "# irace tuning of {mission} ({goal})\n\n"
      "Written by `phormica irace-export` (docs/design.md, \"irace interop\"): the Habanero "
      "grammar,\na budget of {budget} simulation runs, {n} simulation seeds as instances.\n\n"
      "Run irace 3.5 from this directory:\n\n"
      "    cd {dir} && Rscript -e 'irace::irace.cmdline()' --scenario scenario.txt\n\n"
      "or with irace's launcher, which Debian's `r-cran-irace` installs off PATH, as\n"
      "`$(Rscript -e 'cat(system.file(\"bin/irace\", package = \"irace\"))')`:\n\n"
      "    cd {dir} && irace --scenario scenario.txt\n\n"
      "then compile irace's best configuration into `best.txt` and `best.blob`, and try it on "
      "seeds\nirace did not see:\n\n"
      "    ./best-controller\n"
      "    phormica simulate --mission mission.json --controller best.blob --seeds {held_out}\n\n"
      "| file | content |\n|---|---|\n"
      "| parameters.txt | the grammar, one irace parameter per line |\n"
      "| scenario.txt | irace's settings (maxExperiments, digits, deterministic, ...) |\n"
      "| instances.txt | one simulation seed per line |\n"
      "| mission.json | the mission the target runner simulates |\n"
      "| target-runner | evaluates one configuration on one seed, prints its cost |\n"
      "| best-controller | irace.Rdata's best configuration to best.txt and best.blob |\n",
      fmt::arg("mission", m.name), fmt::arg("goal", sim::goal_name(m.goal)),
      fmt::arg("budget", a.budget), fmt::arg("n", seeds.size()), fmt::arg("dir", a.dir),
      fmt::arg("held_out", held_out_seeds(seeds)));
}

void write_file(const fs::path& path, const std::string& text, bool executable) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw BadInput(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
  if (!executable) return;
  std::error_code ec;
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add, ec);
  if (ec) throw BadInput(fmt::format("cannot make {} executable: {}", path.string(), ec.message()));
}

std::vector<uint64_t> instance_seeds(const std::string& spec) {
  std::vector<uint64_t> seeds = parse_seeds(spec);
  if (seeds.size() < kMinInstances) {
    throw BadInput(fmt::format(
        "--seeds {}: irace needs at least {} instances (its firstTest) in a deterministic "
        "scenario, got {}",
        spec, kMinInstances, seeds.size()));
  }
  std::set<uint64_t> seen;
  for (uint64_t s : seeds) {
    if (!seen.insert(s).second) {
      throw BadInput(fmt::format("--seeds {}: seed {} is given twice", spec, s));
    }
  }
  return seeds;
}

void check_budget(const IraceExportArgs& a, size_t free_parameters) {
  const uint64_t minimum = irace::minimum_budget(free_parameters, a.iterations);
  if (a.budget >= minimum) return;
  const int iterations =
      a.iterations > 0 ? a.iterations : irace::default_iterations(free_parameters);
  throw BadInput(
      fmt::format("--budget {}: irace 3.5 needs at least {} runs for {} free parameters and {} "
                  "iterations; raise --budget or lower --iterations",
                  a.budget, minimum, free_parameters, iterations));
}

void check_options(const IraceExportArgs& a, size_t free_parameters) {
  if (a.iterations < 0 || a.iterations > kMaxIterations) {
    throw BadInput(fmt::format("--iterations {}: expected 0 (irace's default) to {}", a.iterations,
                               kMaxIterations));
  }
  check_budget(a, free_parameters);
  if (a.seed > irace::kMaxSeed) {
    throw BadInput(
        fmt::format("--seed {}: irace takes a seed of at most {}", a.seed, irace::kMaxSeed));
  }
}

void write_directory(const IraceExportArgs& a, const sim::Mission& mission, const std::string& json,
                     const design::Grammar& grammar, const std::vector<uint64_t>& seeds) {
  std::error_code ec;
  fs::create_directories(a.dir, ec);
  if (ec) throw BadInput(fmt::format("cannot create {}: {}", a.dir, ec.message()));
  const fs::path dir(a.dir);
  irace::Scenario scenario;
  scenario.title = fmt::format("Habanero PFSM for {} ({}), {} simulation seeds", mission.name,
                               sim::goal_name(mission.goal), seeds.size());
  scenario.budget = a.budget;
  scenario.digits = grammar.digits();
  scenario.iterations = a.iterations;
  scenario.parallel = a.parallel > 0 ? a.parallel : std::thread::hardware_concurrency();
  scenario.seed = a.seed;
  write_file(dir / "parameters.txt", grammar.irace_parameters(), false);
  write_file(dir / "scenario.txt", irace::scenario_file(scenario), false);
  write_file(dir / "instances.txt", irace::instances_file(seeds), false);
  write_file(dir / "mission.json", json, false);
  write_file(dir / "target-runner", target_runner(mission), true);
  write_file(dir / "best-controller", best_controller_script(), true);
  write_file(dir / "README.md", readme(mission, a, seeds), false);
}

void run_irace_export(const IraceExportArgs& a) {
  sim::Mission mission;
  const std::string json = mission_text(a.mission, mission);
  const design::Grammar grammar = design::habanero::grammar();
  check_options(a, grammar.free_count());
  const std::vector<uint64_t> seeds = instance_seeds(a.seeds);
  write_directory(a, mission, json, grammar, seeds);
  fmt::print(
      "wrote {dir}: {n} parameters, {budget} runs of {mission} ({goal}), {seeds} seeds\n"
      "run:  cd {dir} && Rscript -e 'irace::irace.cmdline()' --scenario scenario.txt   (see "
      "{dir}/README.md)\n"
      "then: {dir}/best-controller   (writes best.txt and best.blob)\n",
      fmt::arg("dir", a.dir), fmt::arg("n", grammar.free_count()), fmt::arg("budget", a.budget),
      fmt::arg("mission", mission.name), fmt::arg("goal", sim::goal_name(mission.goal)),
      fmt::arg("seeds", seeds.size()));
}

}  // namespace

void register_irace_commands(CLI::App& app) {
  auto args = std::make_shared<IraceExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "irace-export",
      "Write a directory that irace 3.5 tunes: parameters, scenario, instances, target runner");
  cmd->add_option("dir", args->dir, "Directory to write (created if missing)")->required();
  cmd->add_option("--mission,-m", args->mission,
                  "Built-in mission name or path to a .json file (default decision_making)");
  cmd->add_option("--budget,-b", args->budget,
                  "maxExperiments: simulation runs irace may spend (default 100000)");
  cmd->add_option("--seeds,-s", args->seeds,
                  "Simulation seeds, one irace instance each: N, A..B or a list (default 1..1000)");
  cmd->add_option("--iterations", args->iterations,
                  "irace's nbIterations (default 0: irace's own, 8 for this grammar)");
  cmd->add_option("--parallel,-j", args->parallel,
                  "Target runner calls at once (irace's parallel; default: all cores)");
  cmd->add_option("--seed", args->seed, "irace's own random seed (default 1)");
  cmd->footer(
      "Example:\n"
      "  phormica irace-export dm-irace --mission decision_making --budget 100000 "
      "--seeds 1..1000\n"
      "  cd dm-irace && Rscript -e 'irace::irace.cmdline()' --scenario scenario.txt\n"
      "  ./best-controller\n"
      "irace 3.5 needs at least 1008 runs with its default 8 iterations, 54 with "
      "--iterations 1.\n"
      "Files and conventions: docs/design.md, \"irace interop\"");
  cmd->callback([args] { run_irace_export(*args); });
}

}  // namespace phormica::cli
