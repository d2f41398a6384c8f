// `phormica compare`: the comparison protocol of design methods (docs/compare.md): independent
// designs per method and mission, evaluation on common unseen seeds, paired Wilcoxon tests per
// mission, a Friedman test across missions, box, rank and module-usage plots and a summary.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "backend_run.h"
#include "commands.h"
#include "phormica/compare/analysis.h"
#include "phormica/compare/compare.h"
#include "phormica/compare/report.h"
#include "phormica/compare/scenario.h"
#include "phormica/design/backend.h"
#include "phormica/design/method.h"
#include "phormica/sim/mission_io.h"
#include "progress_line.h"

namespace phormica::cli {
namespace {

namespace cmp = phormica::compare;
namespace d = phormica::design;

struct CompareArgs {
  std::string missions;
  std::string methods = "habanero,evopheromone,random-walk";
  size_t designs = 10;
  uint64_t budget = 100000;
  size_t eval_seeds = 1;
  uint64_t seed = 1;
  unsigned threads = 0;
  std::string output;
  bool quiet = false;
  bool mpi = false;
};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// The name a mission gets in file names: a built-in name as it is, a file by its stem.
std::string mission_label(const std::string& arg) {
  if (arg.find('/') == std::string::npos && !arg.ends_with(".json")) return arg;
  return std::filesystem::path(arg).stem().string();
}

std::vector<cmp::Scenario> scenarios_of(const std::string& list) {
  std::vector<cmp::Scenario> out;
  for (const std::string& name : split(list)) {
    try {
      out.push_back(cmp::sim_scenario(sim::load_mission(name), mission_label(name)));
    } catch (const sim::MissionError& e) {
      throw BadInput(fmt::format("--missions: {}", e.what()));
    }
  }
  if (out.empty()) throw BadInput("--missions: no mission given");
  return out;
}

std::vector<d::Method> methods_of(const std::string& list) {
  std::vector<d::Method> out;
  for (const std::string& name : split(list)) {
    const std::optional<d::Method> m = d::parse_method(name);
    if (!m)
      throw BadInput(fmt::format(
          "--methods: unknown method \"{}\" (habanero, evopheromone, random-walk)", name));
    out.push_back(*m);
  }
  if (out.empty()) throw BadInput("--methods: no method given");
  return out;
}

// The comparison's line; off a terminal a new line per stage and per whole percent of the runs.
void show_progress(ProgressLine& line, const cmp::Progress& p) {
  const uint64_t percent = p.runs_done * 100 / std::max<uint64_t>(1, p.runs_total);
  if (!line.due(fmt::format("{} {}", p.stage, percent), p.stage == "done")) return;
  std::string t =
      fmt::format("compare: designs {}/{} | runs {}/{} ({:.1f}%) | {} elapsed, ETA {} | {}",
                  p.designs_done, p.designs_total, p.runs_done, p.runs_total,
                  100.0 * double(p.runs_done) / double(std::max<uint64_t>(1, p.runs_total)),
                  clock_text(p.elapsed_s), clock_text(p.eta_s), p.stage);
  if (p.design.iteration > 0)
    t += fmt::format(": {} {}/{}",
                     p.stage.find("evopheromone") != std::string::npos ? "generation" : "iteration",
                     p.design.iteration, std::max(p.design.iteration, p.design.iterations));
  if (p.design.has_best) t += fmt::format(", best {:.4g}", p.design.best_mean_score);
  line.show(t);
}

void print_ranks(const cmp::Results& r, const cmp::Analysis& a) {
  if (!a.by_design.valid) return;
  std::fprintf(stderr,
               "Friedman across missions: chi2 %.4g, p %.3g; average rank (95%% interval):\n",
               a.by_design.test.statistic, a.by_design.test.p_value);
  for (size_t j = 0; j < r.methods.size(); ++j)
    std::fprintf(stderr, "  %-13s %.3g (%.3g .. %.3g)\n", d::method_title(r.methods[j]),
                 a.by_design.ranks[j].average_rank, a.by_design.ranks[j].lower,
                 a.by_design.ranks[j].upper);
}

// The whole comparison on `backend` (under MPI: rank 0), then the report.
void compare_on(d::Backend& backend, const CompareArgs& a,
                const std::vector<cmp::Scenario>& scenarios, const cmp::Options& o) {
  ProgressLine line(a.quiet);
  cmp::Results results;
  try {
    results = cmp::run_compare(scenarios, o, backend, a.threads,
                               [&line](const cmp::Progress& p) { show_progress(line, p); });
  } catch (const std::invalid_argument& e) {
    line.done();
    throw BadInput(e.what());
  }
  line.done();
  const cmp::Analysis analysis = cmp::analyse(results);
  cmp::write_report(results, analysis, a.output);
  if (!a.quiet) {
    print_ranks(results, analysis);
    std::fprintf(stderr, "%s/summary.md\n", a.output.c_str());
  }
}

void run_compare_command(const CompareArgs& a) {
  const std::vector<cmp::Scenario> scenarios = scenarios_of(a.missions);
  cmp::Options o;
  o.methods = methods_of(a.methods);
  o.designs = a.designs;
  o.budget = a.budget;
  o.eval_seeds = a.eval_seeds;
  o.seed = a.seed;
  // Under MPI every rank checked the arguments above; the workers only evaluate what rank 0
  // sends (a job's seed names its mission, compare::tag_seed), so the results are the threads'.
  with_backend(cmp::multiplexed(scenarios), a.mpi, a.threads,
               [&](d::Backend& backend) { compare_on(backend, a, scenarios, o); });
}

}  // namespace

void register_compare_commands(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd =
      app.add_subcommand("compare",
                         "Compare design methods on missions: designs, unseen-seed evaluation, "
                         "statistics, plots (docs/compare.md)");
  cmd->add_option("--missions", a->missions,
                  "comma-separated built-in mission names or mission .json files")
      ->required();
  cmd->add_option("--methods", a->methods, "comma-separated: habanero, evopheromone, random-walk")
      ->capture_default_str();
  cmd->add_option("--designs", a->designs, "independent designs per method and mission")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--budget,-b", a->budget, "simulation runs per design (Habanero: at least 1008)")
      ->capture_default_str();
  cmd->add_option("--eval-seeds", a->eval_seeds, "unseen seeds each design is scored on")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--seed,-s", a->seed,
                  "comparison seed: design and evaluation seeds derive from it")
      ->capture_default_str();
  cmd->add_option("--threads,-j", a->threads,
                  "evaluation threads (per rank with --mpi); 0: all cores")
      ->capture_default_str();
  cmd->add_option("--output,-o", a->output, "output folder (created if missing)")->required();
  cmd->add_flag("--quiet,-q", a->quiet, "no progress line");
  cmd->add_flag("--mpi", a->mpi, "spread runs over MPI ranks (start under mpirun)");
  cmd->footer(
      "Example (the thesis' protocol, 10 designs x 100 000 runs per method and mission):\n"
      "  phormica compare --missions aggregation,decision_making,rendezvous_point,stop \\\n"
      "      --methods habanero,evopheromone,random-walk --designs 10 --budget 100000 -o cmp\n"
      "On a cluster: mpirun -np 64 phormica compare --mpi ... (same results as on threads)\n"
      "Writes DIR/results.csv, designs.csv, usage.csv, controllers/, box-<mission>.png/.svg,\n"
      "ranks.png/.svg, usage.png/.svg and summary.md.");
  cmd->callback([a] { run_compare_command(*a); });
}

}  // namespace phormica::cli
