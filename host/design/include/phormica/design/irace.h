// Interop with irace 3.5 (the R package, Debian r-cran-irace): the scenario and instances files
// of an irace tuning directory, and irace's own budget arithmetic, so that a directory exported
// for a grammar is accepted by irace as it is. The parameters file is
// Grammar::irace_parameters(); the target runner that calls the simulator is written by the
// `phormica irace-export` command (docs/design.md, "irace interop").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace phormica::design::irace {

// irace 3.5's number of iterations when the scenario does not fix nbIterations:
// floor(2 + log2(N_param)) (irace_run, computeNbIterations). 8 for the 105 free parameters of
// the Habanero grammar. Requires free_parameters >= 1.
int default_iterations(size_t free_parameters);

// irace 3.5's minimum survivors per race when minNbSurvival is 0: floor(2 + log2(N_param))
// (computeTerminationOfRace), the same number as default_iterations.
int default_survivors(size_t free_parameters);

// The smallest maxExperiments irace 3.5 accepts, which otherwise stops with "Insufficient
// budget: ... at least 'B'" (computeMinimumBudget) for irace's default scenario (elitist,
// mu = firstTest = 5, eachTest = 1, elitistNewInstances = 1), `iterations` iterations (0:
// default_iterations) and default_survivors:
//   (survivors + 1) * I * (5 + 1 + (I - 1))        when I <= 5,
//   (survivors + 1) * I * (5 + 1 + (I - 5) + 5)    when I > 5.
// Habanero: 9 * 8 * 14 = 1008 by default, 9 * 1 * 6 = 54 with one iteration.
uint64_t minimum_budget(size_t free_parameters, int iterations);

struct Scenario {
  std::string title;      // first comment line, e.g. the mission and its goal
  uint64_t budget = 0;    // maxExperiments: runs of the target runner
  int digits = 2;         // decimals of real parameters (Grammar::digits)
  int iterations = 0;     // nbIterations; 0 leaves irace's default
  unsigned parallel = 0;  // runs at once (irace's parallel; 0 or 1: one at a time)
  uint64_t seed = 1;      // irace's own random seed, 0 .. kMaxSeed
};

// irace passes its seed to R's set.seed, which takes a 32-bit signed integer.
inline constexpr uint64_t kMaxSeed = 2147483647;

// The scenario file (irace 3.5 syntax), with paths relative to its own directory, where irace
// resolves them: parameters.txt, instances.txt (trainInstancesDir empty, so each line is passed
// as it is), target-runner, execDir "./" and logFile irace.Rdata. deterministic = 1: the
// instance is the simulation seed and fixes the run completely, so irace never repeats one.
// Throws std::invalid_argument when the seed exceeds kMaxSeed.
std::string scenario_file(const Scenario& scenario);

// One simulation seed per line, in the given order.
std::string instances_file(const std::vector<uint64_t>& seeds);

}  // namespace phormica::design::irace
