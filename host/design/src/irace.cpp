#include "phormica/design/irace.h"

#include <bit>
#include <stdexcept>

namespace phormica::design::irace {

int default_iterations(size_t free_parameters) {
  if (free_parameters == 0) throw std::invalid_argument("irace: a grammar without free parameters");
  // floor(2 + log2(n)) computed exactly on integers: floor(log2(n)) = bit_width(n) - 1.
  return 1 + static_cast<int>(std::bit_width(free_parameters));
}

int default_survivors(size_t free_parameters) {
  return default_iterations(free_parameters);
}

uint64_t minimum_budget(size_t free_parameters, int iterations) {
  if (iterations < 0) throw std::invalid_argument("irace: negative number of iterations");
  const uint64_t i = iterations == 0 ? static_cast<uint64_t>(default_iterations(free_parameters))
                                     : static_cast<uint64_t>(iterations);
  const uint64_t survivors = static_cast<uint64_t>(default_survivors(free_parameters));
  // irace 3.5 defaults: mu = firstTest = 5, eachTest = 1, elitistNewInstances = 1.
  const uint64_t mu = 5, each_test = 1, new_instances = 1;
  const uint64_t per_race = i > 5 ? mu + each_test + (i - 5) * new_instances + 5 * each_test
                                  : mu + each_test + (i - 1) * each_test;
  return (survivors + 1) * i * per_race;
}

std::string scenario_file(const Scenario& s) {
  if (s.seed > kMaxSeed) throw std::invalid_argument("irace: the seed must be at most 2^31 - 1");
  std::string text =
      "## irace 3.5 scenario: " + s.title +
      "\n"
      "## Run: Rscript -e 'irace::irace.cmdline()' --scenario scenario.txt (README.md)\n"
      "## Relative paths are relative to this file's directory.\n"
      "parameterFile = \"./parameters.txt\"\n"
      "execDir = \"./\"\n"
      "targetRunner = \"./target-runner\"\n"
      "## Each line of instances.txt is a simulation seed, passed as it is.\n"
      "trainInstancesDir = \"\"\n"
      "trainInstancesFile = \"./instances.txt\"\n"
      "logFile = \"./irace.Rdata\"\n"
      "## The seed fixes the run: one evaluation per configuration and instance.\n"
      "deterministic = 1\n";
  text += "maxExperiments = " + std::to_string(s.budget) + "\n";
  text += "digits = " + std::to_string(s.digits) + "\n";
  if (s.iterations > 0) text += "nbIterations = " + std::to_string(s.iterations) + "\n";
  if (s.parallel > 1) text += "parallel = " + std::to_string(s.parallel) + "\n";
  text += "seed = " + std::to_string(s.seed) + "\n";
  return text;
}

std::string instances_file(const std::vector<uint64_t>& seeds) {
  std::string text;
  for (uint64_t seed : seeds) text += std::to_string(seed) + "\n";
  return text;
}

}  // namespace phormica::design::irace
