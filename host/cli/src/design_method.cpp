#include "design_method.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "commands.h"
#include "phormica/compare/compare.h"
#include "phormica/design/stats.h"
#include "phormica/pfsm/codec.h"
#include "phormica/pfsm/text/automode.h"
#include "phormica/pfsm/text/json.h"
#include "phormica/sim/evaluate.h"
#include "phormica/sim/render.h"
#include "progress_line.h"

namespace phormica::cli {

namespace {

namespace fs = std::filesystem;
namespace d = phormica::design;

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
}

pfsm::Controller decoded(const std::vector<uint8_t>& blob) {
  pfsm::Controller c{};
  if (pfsm::decode(blob.data(), blob.size(), c).status != pfsm::DecodeStatus::kOk)
    throw std::logic_error("the designed blob does not decode");
  return c;
}

std::vector<double> held_out(d::Backend& backend, const std::vector<uint8_t>& blob,
                             const std::vector<uint64_t>& seeds) {
  std::vector<d::Job> jobs;
  for (uint64_t s : seeds) jobs.push_back({blob, s});
  std::vector<double> scores(jobs.size());
  backend.evaluate_batch(jobs, scores);
  return scores;
}

std::string held_out_text(const std::vector<double>& s) {
  if (s.empty()) return "no held-out runs (--test-runs 0)";
  double mean = 0;
  for (double v : s) mean += v / static_cast<double>(s.size());
  const d::stats::BoxStats b = d::stats::box_stats(s);
  return fmt::format(
      "{} runs on seeds no design uses: mean {:.4g}, median {:.4g}, quartiles "
      "{:.4g} .. {:.4g}",
      s.size(), mean, b.median, b.lower_hinge, b.upper_hinge);
}

std::string generations_tsv(const d::EvoResult& r) {
  std::string t = "generation\tindividuals\truns\tbest\tmedian\tworst\n";
  for (const d::EvoGeneration& g : r.generations)
    t += fmt::format("{}\t{}\t{}\t{:.6g}\t{:.6g}\t{:.6g}\n", g.generation, g.evaluated, g.runs,
                     g.best, g.median, g.worst);
  return t;
}

void write_controller(const fs::path& dir, const std::vector<uint8_t>& blob) {
  write_file(dir / "best.blob", std::string(blob.begin(), blob.end()));
  const pfsm::Controller c = decoded(blob);
  const pfsm::text::PrintResult json = pfsm::text::print_json(c);
  if (json.ok()) write_file(dir / "best.json", json.text);
  const pfsm::text::PrintResult automode = pfsm::text::print_automode(c);
  if (automode.ok()) write_file(dir / "best.txt", automode.text + "\n");
}

void write_frame(const fs::path& dir, const sim::Mission& mission, const std::vector<uint8_t>& blob,
                 uint64_t seed) {
  sim::Trace trace;
  const sim::Result r = sim::evaluate(mission, blob.data(), blob.size(), seed, &trace);
  if (r.status == sim::Status::kOk)
    sim::write_image(sim::render_frame(mission, trace, trace.steps),
                     (dir / "best-run.png").string());
}

void write_report(const fs::path& dir, d::Method method, const MethodDesignArgs& a,
                  const d::MethodResult& r, const sim::Mission& m,
                  const std::vector<double>& test) {
  std::string md =
      fmt::format("# Design: {} ({})\n\n{}\n\n", m.name, d::method_title(method), m.description);
  md += fmt::format(
      "| | |\n|---|---|\n| method | {} |\n| mission | {} ({} the score) |\n"
      "| budget | {} runs ({} used) |\n| design seed | {} |\n| controller | {} |\n"
      "| held-out | {} |\n\n",
      d::method_name(method), m.name, sim::goal_name(m.goal), a.budget, r.runs, a.seed,
      r.description, held_out_text(test));
  md += "Files: `best.blob` (the controller), `best.json`";
  md += method == d::Method::kRandomWalk ? ", `best.txt` (AutoMoDe)" : "";
  md += ", `best-run.png` (the last step of a held-out run)";
  if (r.evopheromone) {
    md +=
        ", `generations.tsv`.\n\n| generation | individuals | runs | best | median |\n"
        "|---|---|---|---|---|\n";
    for (const d::EvoGeneration& g : r.evopheromone->generations)
      md += fmt::format("| {} | {} | {} | {:.5g} | {:.5g} |\n", g.generation, g.evaluated, g.runs,
                        g.best, g.median);
  } else {
    md += ".\n\nRandom-Walk is not designed: it is the fixed controller above (docs/compare.md).\n";
  }
  write_file(dir / "report.md", md);
}

}  // namespace

d::Method method_of(const std::string& name) {
  const std::optional<d::Method> m = d::parse_method(name);
  if (!m)
    throw BadInput(
        fmt::format("--method: unknown method \"{}\" (habanero, evopheromone, "
                    "random-walk)",
                    name));
  return *m;
}

void design_with_method(d::Method method, d::Backend& backend, const MethodDesignArgs& a,
                        const sim::Mission& mission) {
  const d::Sense sense =
      mission.goal == sim::Goal::kMaximise ? d::Sense::kMaximise : d::Sense::kMinimise;
  ProgressLine line(a.quiet);
  d::MethodResult r;
  try {
    r = d::run_method(method, backend, {a.budget, a.seed, sense}, [&line](const d::Progress& p) {
      show_design_progress(line, p, "generation");
    });
  } catch (const std::invalid_argument& e) {
    line.done();
    throw BadInput(e.what());
  }
  line.done();
  // Held-out seeds in [2^31, 2^32): never one of the design's instance seeds.
  const std::vector<uint64_t> seeds =
      compare::evaluation_seeds(a.seed, mission.name, static_cast<size_t>(a.test_runs));
  const std::vector<double> test = held_out(backend, r.blob, seeds);
  const fs::path dir = a.output;
  write_controller(dir, r.blob);
  if (!seeds.empty()) write_frame(dir, mission, r.blob, seeds[0]);
  if (r.evopheromone) write_file(dir / "generations.tsv", generations_tsv(*r.evopheromone));
  write_report(dir, method, a, r, mission, test);
  if (!a.quiet)
    std::fprintf(stderr, "design (%s): %s; held-out %s\n%s/report.md\n", d::method_name(method),
                 r.description.c_str(), held_out_text(test).c_str(), a.output.c_str());
}

}  // namespace phormica::cli
