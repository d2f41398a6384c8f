#include "phormica/design/irace.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace phormica::design::irace {
namespace {

TEST(Irace, DefaultIterationsAreFloorOfTwoPlusLog2) {
  EXPECT_EQ(default_iterations(1), 2);    // 2 + log2(1) = 2
  EXPECT_EQ(default_iterations(3), 3);    // 2 + 1.58
  EXPECT_EQ(default_iterations(4), 4);    // 2 + 2 exactly
  EXPECT_EQ(default_iterations(105), 8);  // 2 + 6.71 (the Habanero grammar)
  EXPECT_EQ(default_iterations(1024), 12);
  EXPECT_EQ(default_survivors(105), 8);
  EXPECT_THROW(default_iterations(0), std::invalid_argument);
}

TEST(Irace, MinimumBudgetFollowsIracesFormula) {
  // One parameter: I = survivors = 2, (2 + 1) * 2 * (5 + 1 + 1) = 42, the number irace 3.5
  // itself prints for a one-parameter scenario with maxExperiments below it.
  EXPECT_EQ(minimum_budget(1, 0), 42u);
  // Habanero, 105 parameters: I = survivors = 8 > 5, 9 * 8 * (5 + 1 + 3 + 5) = 1008.
  EXPECT_EQ(minimum_budget(105, 0), 1008u);
  EXPECT_EQ(minimum_budget(105, 1), 54u);   // 9 * 1 * (5 + 1 + 0)
  EXPECT_EQ(minimum_budget(105, 2), 126u);  // 9 * 2 * (5 + 1 + 1)
  EXPECT_EQ(minimum_budget(105, 5), 450u);  // 9 * 5 * (5 + 1 + 4)
  EXPECT_EQ(minimum_budget(105, 6), 648u);  // 9 * 6 * (5 + 1 + 1 + 5)
  EXPECT_THROW(minimum_budget(105, -1), std::invalid_argument);
}

bool has_line(const std::string& text, const std::string& line) {
  return text.find("\n" + line + "\n") != std::string::npos;
}

TEST(Irace, ScenarioNamesEveryFileAndSetting) {
  const std::string s = scenario_file({"test", 1234, 2, 3, 4, 99});
  EXPECT_EQ(s.rfind("## irace 3.5 scenario: test\n", 0), 0u);
  for (const char* line :
       {"parameterFile = \"./parameters.txt\"", "targetRunner = \"./target-runner\"",
        "trainInstancesDir = \"\"", "trainInstancesFile = \"./instances.txt\"", "execDir = \"./\"",
        "logFile = \"./irace.Rdata\"", "deterministic = 1", "maxExperiments = 1234", "digits = 2",
        "nbIterations = 3", "parallel = 4", "seed = 99"})
    EXPECT_TRUE(has_line(s, line)) << line << " missing from\n" << s;
}

TEST(Irace, ScenarioLeavesDefaultsToIrace) {
  const std::string s = scenario_file({"test", 1008, 2, 0, 1, 1});
  EXPECT_EQ(s.find("nbIterations"), std::string::npos);
  EXPECT_EQ(s.find("parallel"), std::string::npos);
  EXPECT_NO_THROW(scenario_file({"test", 1008, 2, 0, 1, kMaxSeed}));
  EXPECT_THROW(scenario_file({"test", 1008, 2, 0, 1, kMaxSeed + 1}), std::invalid_argument);
}

TEST(Irace, InstancesAreOneSeedPerLineInOrder) {
  EXPECT_EQ(instances_file({7, 1, 30, 18446744073709551615u}), "7\n1\n30\n18446744073709551615\n");
  EXPECT_EQ(instances_file({}), "");
}

}  // namespace
}  // namespace phormica::design::irace
