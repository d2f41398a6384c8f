// `phormica missions` and `phormica simulate`: the built-in missions, and simulated runs of a
// controller (blob, AutoMoDe text or JSON) with per-seed scores, a summary, a rendered frame and
// a video. Formats: docs/missions.md, docs/simulator.md.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "phormica/pfsm/codec.h"
#include "phormica/pfsm/text/automode.h"
#include "phormica/pfsm/text/json.h"
#include "phormica/sim/evaluate.h"
#include "phormica/sim/mission_io.h"
#include "phormica/sim/render.h"
#include "seeds.h"

namespace phormica::cli {
namespace {

constexpr size_t kMaxControllerBytes = 1 << 20;

sim::Mission mission_or_bad_input(const std::string& name) {
  try {
    return sim::load_mission(name);
  } catch (const sim::MissionError& e) {
    throw BadInput(e.what());
  }
}

void run_missions() {
  std::vector<sim::Mission> all;
  size_t width = 4;
  for (const std::string& n : sim::builtin_mission_names()) {
    all.push_back(mission_or_bad_input(n));
    width = std::max(width, n.size());
  }
  fmt::print("{:<{}}  {:>7}  {:>6}  {:<8}  {}\n", "name", width, "time", "robots", "goal",
             "description");
  for (const sim::Mission& m : all) {
    fmt::print("{:<{}}  {:>6.0f}s  {:>6}  {:<8}  {}\n", m.name, width, m.steps * sim::kStepS,
               m.robots, sim::goal_name(m.goal), m.description);
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BadInput(fmt::format("cannot read {}: {}", path, std::strerror(errno)));
  std::ostringstream buf;
  buf << in.rdbuf();
  std::string bytes = buf.str();
  if (bytes.size() > kMaxControllerBytes) {
    throw BadInput(fmt::format("{}: larger than 1 MiB, not a controller", path));
  }
  return bytes;
}

std::vector<uint8_t> encode(const pfsm::Controller& c, const std::string& name) {
  std::vector<uint8_t> blob(pfsm::kMaxBlobSize);
  pfsm::EncodeResult r = pfsm::encode(c, blob.data(), blob.size());
  if (r.status != pfsm::EncodeStatus::kOk) {
    throw BadInput(fmt::format("{}: the controller does not validate ({})", name,
                               pfsm::describe(pfsm::validate(c))));
  }
  blob.resize(r.size);
  return blob;
}

// A blob file, an AutoMoDe description (file starting with "--", or tokens after `--`) or JSON.
std::vector<uint8_t> controller_blob(const std::string& path,
                                     const std::vector<std::string>& tokens) {
  if (!tokens.empty()) {
    if (!path.empty()) throw BadInput("give either --controller FILE or -- TOKENS, not both");
    pfsm::text::ParseResult r = pfsm::text::parse_automode(tokens);
    if (!r.ok()) throw BadInput(r.error);
    return encode(r.controller, "command line");
  }
  if (path.empty()) {
    throw BadInput(
        "no controller: pass --controller FILE or -- followed by an AutoMoDe description");
  }
  std::string bytes = read_file(path);
  size_t first = bytes.find_first_not_of(" \t\r\n");
  bool is_json = first != std::string::npos && bytes[first] == '{';
  bool is_automode = first != std::string::npos && bytes.compare(first, 2, "--") == 0;
  if (is_json || is_automode) {
    pfsm::text::ParseResult r =
        is_json ? pfsm::text::parse_json(bytes) : pfsm::text::parse_automode(bytes);
    if (!r.ok()) throw BadInput(fmt::format("{}: {}", path, r.error));
    return encode(r.controller, path);
  }
  std::vector<uint8_t> blob(bytes.begin(), bytes.end());
  pfsm::Controller c{};
  pfsm::DecodeResult d = pfsm::decode(blob.data(), blob.size(), c);
  if (d.status != pfsm::DecodeStatus::kOk) {
    throw BadInput(fmt::format("{}: not a valid controller blob: {} at byte {}", path,
                               pfsm::describe(d.status), d.offset));
  }
  return blob;
}

// Quantile with linear interpolation between order statistics (R's type 7).
double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  double h = (static_cast<double>(v.size()) - 1) * q;
  size_t lo = static_cast<size_t>(std::floor(h));
  size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

struct SimulateArgs {
  std::string mission, controller, seeds = "1", render, video;
  std::vector<std::string> tokens;
  int threads = 0;
  double time_s = -1;
  int every = 1;
  bool no_noise = false;
  bool cost = false;
};

std::vector<sim::Result> run_seeds(const std::shared_ptr<const sim::CompiledMission>& m,
                                   const std::vector<uint8_t>& blob,
                                   const std::vector<uint64_t>& seeds, int threads, bool noise) {
  std::vector<sim::Result> results(seeds.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t k = next++; k < seeds.size(); k = next++) {
      results[k] = sim::evaluate(m, blob.data(), blob.size(), seeds[k], nullptr,
                                 sim::EvalOptions{noise, true});
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return results;
}

void print_summary(const sim::Mission& m, const std::vector<double>& scores) {
  fmt::print(
      "# {} runs of {} ({}): median {:.1f}  quartiles {:.1f} .. {:.1f}  min {:.1f}  "
      "max {:.1f}\n",
      scores.size(), m.name, sim::goal_name(m.goal), quantile(scores, 0.5), quantile(scores, 0.25),
      quantile(scores, 0.75), *std::min_element(scores.begin(), scores.end()),
      *std::max_element(scores.begin(), scores.end()));
}

void render_outputs(const sim::Mission& m, const std::vector<uint8_t>& blob, uint64_t seed,
                    const SimulateArgs& a) {
  sim::Trace trace;
  sim::evaluate(m, blob.data(), blob.size(), seed, &trace, sim::EvalOptions{!a.no_noise, true});
  try {
    if (!a.render.empty()) {
      int step = a.time_s < 0 ? trace.steps : static_cast<int>(std::lround(a.time_s / sim::kStepS));
      if (step > trace.steps) {
        throw BadInput(fmt::format("--time {}: the mission lasts {:.1f} s", a.time_s,
                                   trace.steps * sim::kStepS));
      }
      sim::write_image(sim::render_frame(m, trace, step), a.render);
      fmt::print("# wrote {} (seed {}, t = {:.1f} s)\n", a.render, seed, step * sim::kStepS);
    }
    if (!a.video.empty()) {
      sim::write_video(m, trace, a.video, 10.0 / a.every, a.every);
      fmt::print("# wrote {} (seed {})\n", a.video, seed);
    }
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const BadInput*>(&e) != nullptr) throw;
    throw BadInput(e.what());
  }
}

// What irace minimises (docs/design.md, "irace interop"): the score, negated when the mission
// maximises. Printed alone, with every digit of the double, so irace ranks exactly what the
// simulator computed.
void print_cost(const sim::Mission& m, double score) {
  double cost = m.goal == sim::Goal::kMaximise ? -score : score;
  if (cost == 0) cost = 0;  // no "-0" for a maximised score of 0
  fmt::print("{}\n", cost);
}

void check_simulate_args(const SimulateArgs& a, size_t seed_count) {
  if (a.time_s >= 0 && a.render.empty()) throw BadInput("--time needs --render");
  if (a.every < 1) throw BadInput("--every: expected at least 1");
  if (!a.cost) return;
  if (seed_count != 1) {
    throw BadInput(fmt::format("--cost: expected exactly one seed, got {} from --seeds {}",
                               seed_count, a.seeds));
  }
  if (!a.render.empty() || !a.video.empty()) {
    throw BadInput("--cost prints one number; it cannot be combined with --render or --video");
  }
}

void run_simulate(const SimulateArgs& a) {
  sim::Mission mission = mission_or_bad_input(a.mission);
  std::vector<uint8_t> blob = controller_blob(a.controller, a.tokens);
  std::vector<uint64_t> seeds = parse_seeds(a.seeds);
  check_simulate_args(a, seeds.size());
  int threads = a.threads > 0 ? a.threads : static_cast<int>(std::thread::hardware_concurrency());
  auto compiled = sim::compile(mission);
  std::vector<sim::Result> results =
      run_seeds(compiled, blob, seeds, std::max(threads, 1), !a.no_noise);
  std::vector<double> scores;
  for (size_t k = 0; k < seeds.size(); ++k) {
    if (results[k].status != sim::Status::kOk) {
      throw BadInput(
          fmt::format("{} seed {}: {}", mission.name, seeds[k], sim::describe(results[k].status)));
    }
  }
  if (a.cost) {
    print_cost(mission, results[0].score);
    return;
  }
  fmt::print("seed\tscore\n");
  for (size_t k = 0; k < seeds.size(); ++k) {
    scores.push_back(results[k].score);
    fmt::print("{}\t{}\n", seeds[k], results[k].score);
  }
  print_summary(mission, scores);
  if (!a.render.empty() || !a.video.empty()) render_outputs(mission, blob, seeds[0], a);
}

}  // namespace

void register_sim_commands(CLI::App& app) {
  CLI::App* missions = app.add_subcommand("missions", "List the built-in missions");
  missions->footer("Example:\n  phormica missions");
  missions->callback(run_missions);

  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sim = app.add_subcommand(
      "simulate", "Run a controller on a mission for a set of seeds; print the scores");
  sim->add_option("--mission,-m", args->mission, "Built-in mission name or path to a .json file")
      ->required();
  sim->add_option("--controller,-c", args->controller,
                  "Controller: blob file, AutoMoDe text file or JSON file");
  sim->add_option("--seeds,-s", args->seeds, "Seeds: N, A..B or a list (1,4,9); default 1");
  sim->add_option("--threads,-j", args->threads, "Worker threads (default: all cores)");
  sim->add_option("--render", args->render, "Write a top view of the first seed's run (PNG)");
  sim->add_option("--time", args->time_s, "Time of the rendered frame in seconds (default: end)");
  sim->add_option("--video", args->video, "Write the first seed's run as a video (.mp4 or .avi)");
  sim->add_option("--every", args->every, "Video: render every N-th step (default 1)");
  sim->add_flag("--no-noise", args->no_noise, "Switch off wheel, proximity and ground noise");
  sim->add_flag("--cost", args->cost,
                "Print only the cost irace minimises for the one seed: the score, negated "
                "when the mission maximises");
  sim->add_option("tokens", args->tokens, "AutoMoDe description after --");
  sim->footer(
      "Examples:\n"
      "  phormica simulate --mission decision_making --controller dm.blob --seeds 1..30\n"
      "  phormica simulate -m stop -s 1..30 -- --nstates 1 --s0 0 --rwm0 50 --phe0 0\n"
      "  phormica simulate -m aggregation -c agg.txt --render frame.png --time 60 "
      "--video run.mp4\n"
      "  phormica simulate -m decision_making -s 7 --cost -- --nstates 1 --s0 0 --rwm0 50 "
      "--phe0 0");
  sim->callback([args] { run_simulate(*args); });
}

}  // namespace phormica::cli
