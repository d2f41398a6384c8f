// `phormica design`: automatic design of a Habanero PFSM for a mission by iterated racing
// (docs/design.md), on all cores or on MPI ranks, with a live progress line and an output folder
// holding the best controller (blob, AutoMoDe text, picture), the elite of each iteration, a
// rendered frame of the designed swarm and a short report.
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <vector>

#include "backend_run.h"
#include "commands.h"
#include "design_method.h"
#include "phormica/design/design.h"
#include "phormica/design/habanero.h"
#include "phormica/design/rng.h"
#include "phormica/design/stats.h"
#include "phormica/pfsm/codec.h"
#include "phormica/pfsm/text/automode.h"
#include "phormica/pfsm/text/dot.h"
#include "phormica/pfsm/text/summary.h"
#include "phormica/sim/evaluate.h"
#include "phormica/sim/mission_io.h"
#include "phormica/sim/render.h"
#include "phormica/sim/world.h"
#include "progress_line.h"

namespace phormica::cli {
namespace {

namespace fs = std::filesystem;
namespace d = phormica::design;

struct DesignArgs {
  std::string mission;
  std::string output;
  uint64_t budget = 100000;
  uint64_t seed = 1;
  unsigned threads = 0;
  bool mpi = false;
  int test_runs = 20;
  bool quiet = false;
  std::string method = "habanero";  // or a baseline (design_method.h)
};

// Everything the report needs besides the design result.
struct Context {
  const sim::Mission* mission = nullptr;
  const d::Grammar* grammar = nullptr;
  std::string backend;
  std::vector<uint64_t> test_seeds;
  std::vector<double> test_scores;
};

sim::Mission load_mission(const std::string& name) {
  try {
    return sim::load_mission(name);
  } catch (const sim::MissionError& e) {
    throw BadInput(e.what());
  }
}

d::Evaluator evaluator_of(const sim::Mission& mission) {
  std::shared_ptr<const sim::CompiledMission> compiled = sim::compile(mission);
  return [compiled](std::span<const uint8_t> blob, uint64_t seed) {
    const sim::Result r = sim::evaluate(compiled, blob.data(), blob.size(), seed);
    if (r.status != sim::Status::kOk)
      throw std::runtime_error(fmt::format("simulation failed: {}", sim::describe(r.status)));
    return r.score;
  };
}

d::Encoder encoder_of(const d::Grammar& grammar) {
  const d::habanero::Layout layout = d::habanero::Layout::of(grammar);
  return [&grammar, layout](const d::Configuration& config) {
    return d::habanero::encode(d::habanero::to_controller(grammar, layout, config));
  };
}

// Seeds for the held-out evaluation of the best controller: a stream of their own, skipping
// any seed the design itself used.
std::vector<uint64_t> test_seeds(const DesignArgs& a, size_t design_instances) {
  std::unordered_set<uint64_t> used;
  for (size_t i = 0; i < design_instances; ++i) used.insert(d::instance_seed(a.seed, i));
  std::vector<uint64_t> seeds;
  for (uint64_t k = 0; seeds.size() < static_cast<size_t>(a.test_runs); ++k) {
    const uint64_t s = 1 + d::derive_seed(d::derive_seed(a.seed, 7), k) % 2147483646u;
    if (!used.count(s)) seeds.push_back(s);
  }
  return seeds;
}

void evaluate_held_out(d::Backend& backend, const std::vector<uint8_t>& blob, Context& ctx) {
  std::vector<d::Job> jobs;
  for (uint64_t s : ctx.test_seeds) jobs.push_back({blob, s});
  ctx.test_scores.assign(jobs.size(), 0.0);
  backend.evaluate_batch(jobs, ctx.test_scores);
}

// ---- output folder ------------------------------------------------------------------------

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
}

void write_blob(const fs::path& path, const std::vector<uint8_t>& blob) {
  write_file(path, std::string(blob.begin(), blob.end()));
}

pfsm::Controller decoded(const std::vector<uint8_t>& blob) {
  pfsm::Controller c{};
  const pfsm::DecodeResult r = pfsm::decode(blob.data(), blob.size(), c);
  if (r.status != pfsm::DecodeStatus::kOk)
    throw std::logic_error(
        fmt::format("designed blob does not decode: {}", pfsm::describe(r.status)));
  return c;
}

// Runs graphviz `dot -Tpng`; returns false (the design is still written) when dot is missing or
// fails.
bool render_dot(const fs::path& dot_file, const fs::path& png) {
  std::string a0 = "dot", a1 = "-Tpng", a2 = dot_file.string(), a3 = "-o" + png.string();
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "dot", nullptr, nullptr, argv, environ) != 0) return false;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void write_controller(const fs::path& dir, const std::string& stem,
                      const std::vector<uint8_t>& blob, bool picture,
                      std::vector<std::string>& notes) {
  write_blob(dir / (stem + ".blob"), blob);
  const pfsm::Controller c = decoded(blob);
  const pfsm::text::PrintResult automode = pfsm::text::print_automode(c);
  if (automode.ok()) write_file(dir / (stem + ".txt"), automode.text + "\n");
  if (!picture) return;
  const pfsm::text::PrintResult dot = pfsm::text::print_dot(c);
  if (!dot.ok()) return;
  write_file(dir / (stem + ".dot"), dot.text);
  if (!render_dot(dir / (stem + ".dot"), dir / (stem + ".png")))
    notes.push_back("graphviz dot is missing or failed: no " + stem +
                    ".png (apt-get install graphviz)");
}

// The final frame of the best controller on the first held-out seed.
void write_frame(const fs::path& dir, const sim::Mission& mission, const std::vector<uint8_t>& blob,
                 uint64_t seed, std::vector<std::string>& notes) {
  sim::Trace trace;
  const sim::Result r = sim::evaluate(mission, blob.data(), blob.size(), seed, &trace);
  if (r.status != sim::Status::kOk) return;
  try {
    sim::write_image(sim::render_frame(mission, trace, trace.steps),
                     (dir / "best-run.png").string());
  } catch (const std::exception& e) {
    notes.push_back(fmt::format("no best-run.png: {}", e.what()));
  }
}

std::string automode_line(const std::vector<uint8_t>& blob) {
  const pfsm::text::PrintResult r = pfsm::text::print_automode(decoded(blob));
  return r.ok() ? r.text : "(" + r.error + ")";
}

void write_elites(const fs::path& dir, const d::DesignResult& r) {
  fs::create_directories(dir / "elites");
  std::string tsv = "iteration\trank\tid\tparent\tmean_score\truns\tautomode\n";
  for (const d::IterationRecord& it : r.iterations) {
    write_blob(dir / "elites" / fmt::format("iteration-{:02}.blob", it.iteration),
               it.elites.front().blob);
    for (size_t k = 0; k < it.elites.size(); ++k) {
      const d::CandidateRecord& e = it.elites[k];
      tsv += fmt::format("{}\t{}\t{}\t{}\t{:.6g}\t{}\t{}\n", it.iteration, k + 1, e.id, e.parent,
                         e.mean_score, e.runs, automode_line(e.blob));
    }
  }
  write_file(dir / "elites.tsv", tsv);
}

std::string iteration_table(const d::DesignResult& r) {
  std::string t =
      "| iteration | budget | runs | candidates (new) | soft restart | instances | tests "
      "(significant) | eliminated | race stopped because | best elite | its mean score (runs) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const d::IterationRecord& it : r.iterations) {
    const d::CandidateRecord& b = it.elites.front();
    t += fmt::format(
        "| {} | {} | {} | {} ({}) | {} | {} | {} ({}) | {} | {} | {} | {:.6g} ({}) |\n",
        it.iteration, it.budget, it.runs, it.candidates, it.new_candidates,
        it.soft_restart ? "yes" : "no", it.race.tasks, it.race.tests, it.race.significant,
        it.race.eliminated, it.race.stop_reason, b.id, b.mean_score, b.runs);
  }
  return t;
}

std::string held_out_text(const Context& ctx) {
  if (ctx.test_scores.empty()) return "no held-out runs (--test-runs 0)";
  std::vector<double> s = ctx.test_scores;
  double mean = 0;
  for (double v : s) mean += v;
  mean /= double(s.size());
  const d::stats::BoxStats b = d::stats::box_stats(s);
  return fmt::format(
      "{} runs on seeds not used during the design: mean {:.6g}, median {:.6g}, quartiles "
      "{:.6g} .. {:.6g}, range {:.6g} .. {:.6g}",
      s.size(), mean, b.median, b.lower_hinge, b.upper_hinge, *std::min_element(s.begin(), s.end()),
      *std::max_element(s.begin(), s.end()));
}

void write_report(const fs::path& dir, const DesignArgs& a, const d::DesignResult& r,
                  const Context& ctx, const std::vector<std::string>& notes) {
  const sim::Mission& m = *ctx.mission;
  std::string md = fmt::format("# Design: {}\n\n{}\n\n", m.name, m.description);
  md += fmt::format(
      "| | |\n|---|---|\n| mission | `{}` ({} the score; {} robots, {} steps) |\n"
      "| budget | {} runs ({} used, {} distinct seeds) |\n| design seed | {} |\n"
      "| backend | {} |\n| time | {} ({:.2f} ms per run; {:.2f} s = {:.2f}% outside simulation) |\n"
      "| free parameters, planned iterations, minimum survivors | {}, {}, {} |\n"
      "| stopped because | {} |\n\n",
      a.mission, sim::goal_name(m.goal), m.robots, m.steps, a.budget, r.runs, r.instances, a.seed,
      ctx.backend, clock_text(r.elapsed_s),
      1000.0 * r.elapsed_s / double(std::max<uint64_t>(1, r.runs)), r.elapsed_s - r.evaluation_s,
      100.0 * (r.elapsed_s - r.evaluation_s) / std::max(1e-9, r.elapsed_s), r.free_parameters,
      r.planned_iterations, r.min_survivors, r.stop_reason);
  md += "## Best controller\n\n![best controller](best.png)\n\n```\n" +
        pfsm::text::summarize(decoded(r.best.blob)) + "```\n\n";
  md += fmt::format(
      "AutoMoDe: `{}`\n\nBlob: `best.blob` ({} bytes). Mean score during the design: "
      "{:.6g} over {} runs. Held-out: {}.\n\n![a run of the best controller]"
      "(best-run.png)\n\n",
      automode_line(r.best.blob), r.best.blob.size(), r.best.mean_score, r.best.runs,
      held_out_text(ctx));
  md +=
      "## Iterations\n\nThe best elite of each iteration is `elites/iteration-NN.blob`; every "
      "elite is listed in `elites.tsv`.\n\n" +
      iteration_table(r);
  for (const std::string& n : notes) md += "\nNote: " + n + "\n";
  write_file(dir / "report.md", md);
}

void write_outputs(const DesignArgs& a, const d::DesignResult& r, const Context& ctx) {
  const fs::path dir = a.output;
  std::vector<std::string> notes;
  write_controller(dir, "best", r.best.blob, true, notes);
  write_elites(dir, r);
  if (!ctx.test_seeds.empty())
    write_frame(dir, *ctx.mission, r.best.blob, ctx.test_seeds[0], notes);
  write_report(dir, a, r, ctx, notes);
  for (const std::string& n : notes) std::fprintf(stderr, "phormica design: %s\n", n.c_str());
}

void prepare_output(const std::string& output) {
  std::error_code ec;
  fs::create_directories(output, ec);
  if (ec || !fs::is_directory(output))
    throw BadInput(fmt::format("cannot create the output folder {}: {}", output, ec.message()));
}

// Designs with `backend` (rank 0 only under MPI) and writes everything.
void design_on(d::Backend& backend, const DesignArgs& a, const sim::Mission& mission) {
  if (const d::Method m = method_of(a.method); m != d::Method::kHabanero)
    return design_with_method(m, backend, {a.output, a.budget, a.seed, a.test_runs, a.quiet},
                              mission);
  const d::Grammar grammar = d::habanero::grammar();
  d::DesignOptions o;
  o.budget = a.budget;
  o.seed = a.seed;
  o.sense = mission.goal == sim::Goal::kMaximise ? d::Sense::kMaximise : d::Sense::kMinimise;
  ProgressLine line(a.quiet);
  d::DesignResult r;
  try {
    r = d::run_design(grammar, encoder_of(grammar), backend, o, [&line](const d::Progress& p) {
      show_design_progress(line, p, "iteration");
    });
  } catch (const std::invalid_argument& e) {
    line.done();
    throw BadInput(e.what());
  }
  line.done();
  Context ctx{&mission, &grammar, backend.describe(), test_seeds(a, r.instances), {}};
  evaluate_held_out(backend, r.best.blob, ctx);
  write_outputs(a, r, ctx);
  if (!a.quiet)
    std::fprintf(stderr, "design: best mean score %.4g (%zu runs); held-out %s\n%s/report.md\n",
                 r.best.mean_score, r.best.runs, held_out_text(ctx).c_str(), a.output.c_str());
}

void run_design_command(const DesignArgs& a) {
  if (a.budget == 0) throw BadInput("--budget must be at least 1 run");
  if (a.test_runs < 0) throw BadInput("--test-runs must be 0 or more");
  method_of(a.method);  // bad input before anything runs
  const sim::Mission mission = load_mission(a.mission);
  prepare_output(a.output);
  with_backend(evaluator_of(mission), a.mpi, a.threads,
               [&](d::Backend& backend) { design_on(backend, a, mission); });
}

}  // namespace

void register_design_commands(CLI::App& app) {
  auto a = std::make_shared<DesignArgs>();
  CLI::App* cmd = app.add_subcommand(
      "design", "Design a Habanero PFSM for a mission by iterated racing (docs/design.md)");
  cmd->add_option("--mission,-m", a->mission, "built-in mission name or mission .json file")
      ->required();
  cmd->add_option("--budget,-b", a->budget, "simulation runs (at least 1008)")
      ->capture_default_str();
  cmd->add_option("--seed,-s", a->seed, "design seed: the same seed gives the same design")
      ->capture_default_str();
  cmd->add_option("--output,-o", a->output, "output folder (created if missing)")->required();
  cmd->add_option("--threads,-j", a->threads,
                  "evaluation threads (per rank with --mpi); 0: all cores")
      ->capture_default_str();
  cmd->add_flag("--mpi", a->mpi, "spread runs over MPI ranks (start under mpirun)");
  cmd->add_option("--test-runs", a->test_runs, "held-out runs of the best controller")
      ->capture_default_str();
  cmd->add_flag("--quiet,-q", a->quiet, "no progress line");
  cmd->add_option("--method", a->method, "habanero, evopheromone or random-walk (docs/compare.md)")
      ->capture_default_str();
  cmd->footer(
      "Examples:\n"
      "  phormica design --mission decision_making --budget 100000 --seed 1 -o dm-1\n"
      "  phormica design --method evopheromone -m stop -b 100000 -s 1 -o stop-evo-1\n"
      "  mpirun -np 4 phormica design --mpi -m aggregation -b 100000 -s 2 -o agg-2\n"
      "Writes DIR/best.blob, best.txt (AutoMoDe), best.dot/.png, best-run.png, elites/, "
      "elites.tsv and report.md.");
  cmd->callback([a] { run_design_command(*a); });
}

}  // namespace phormica::cli
