#include "phormica/compare/report.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "fake_scenario.h"
#include "hand_results.h"
#include "phormica/compare/figures.h"
#include "phormica/design/stats.h"
#include "phormica/pfsm/codec.h"
#include "xml_check.h"

namespace phormica::compare {
namespace {

namespace fs = std::filesystem;
namespace stats = design::stats;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path fresh_dir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  return dir;
}

// A small comparison on the fake missions, all three methods, written to `dir`.
Results tiny_compare(const fs::path& dir) {
  const std::vector<Scenario> s = {testing::fake_scenario("aggregation", Sense::kMinimise),
                                   testing::fake_scenario("stop", Sense::kMinimise),
                                   testing::fake_scenario("decision_making", Sense::kMaximise)};
  design::ThreadPoolBackend backend(multiplexed(s), 2);
  Options o;
  o.methods = {Method::kHabanero, Method::kEvoPheromone, Method::kRandomWalk};
  o.designs = 4;
  o.budget = 1100;
  o.eval_seeds = 3;
  o.seed = 2;
  const Results r = run_compare(s, o, backend, 2);
  write_report(r, analyse(r), dir.string());
  return r;
}

class Report : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fresh_dir("phormica_compare_report_test"));
    results_ = new Results(tiny_compare(*dir_));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete results_;
  }
  static fs::path* dir_;
  static Results* results_;
};
fs::path* Report::dir_ = nullptr;
Results* Report::results_ = nullptr;

TEST_F(Report, WritesEveryFile) {
  for (const char* f :
       {"results.csv", "designs.csv", "usage.csv", "summary.md", "ranks.png", "ranks.svg",
        "usage.png", "usage.svg", "box-aggregation.png", "box-aggregation.svg", "box-stop.png",
        "box-stop.svg", "box-decision_making.png", "box-decision_making.svg"})
    EXPECT_TRUE(fs::is_regular_file(*dir_ / f)) << f;
  size_t blobs = 0;
  for (const auto& e : fs::directory_iterator(*dir_ / "controllers")) {
    const std::string bytes = slurp(e.path());
    pfsm::Controller c{};
    EXPECT_EQ(pfsm::decode(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), c).status,
              pfsm::DecodeStatus::kOk)
        << e.path();
    ++blobs;
  }
  EXPECT_EQ(blobs, 3u * 3u * 4u);
  EXPECT_TRUE(fs::is_regular_file(*dir_ / "controllers" / "stop-evopheromone-04.blob"));
}

TEST_F(Report, ResultsCsvReadsBackExactly) {
  const std::vector<ResultRow> rows = read_results_csv((*dir_ / "results.csv").string());
  ASSERT_EQ(rows.size(), 3u * 3u * 4u * 3u);
  size_t i = 0;
  for (const DesignRecord& d : results_->designs)
    for (size_t j = 0; j < d.scores.size(); ++j, ++i) {
      EXPECT_EQ(rows[i].mission, results_->missions[d.mission].name);
      EXPECT_EQ(rows[i].method, design::method_name(results_->methods[d.method]));
      EXPECT_EQ(rows[i].design, d.design + 1);
      EXPECT_EQ(rows[i].seed_index, j);
      EXPECT_EQ(rows[i].eval_seed, results_->missions[d.mission].eval_seeds[d.design * 3 + j]);
      EXPECT_EQ(rows[i].score, d.scores[j]);  // bit for bit
    }
}

TEST_F(Report, DesignsAndUsageCsv) {
  std::stringstream designs(slurp(*dir_ / "designs.csv"));
  std::string line;
  std::getline(designs, line);
  EXPECT_EQ(line,
            "mission,method,design,design_seed,design_runs,design_score,score,design_seconds,"
            "description");
  size_t n = 0;
  while (std::getline(designs, line)) ++n;
  EXPECT_EQ(n, 36u);
  EXPECT_NE(slurp(*dir_ / "designs.csv").find(",\"perceptron, 427 weights\"\n"), std::string::npos);
  std::stringstream usage(slurp(*dir_ / "usage.csv"));
  std::getline(usage, line);
  EXPECT_EQ(line, "mission,design,EXP,STP,GTC,AVC,WGL,GTP,AVP");
  n = 0;
  while (std::getline(usage, line)) ++n;
  EXPECT_EQ(n, 3u * 4u);  // Habanero designs only
}

TEST_F(Report, SvgFilesAreWellFormed) {
  for (const auto& e : fs::directory_iterator(*dir_)) {
    if (e.path().extension() != ".svg") continue;
    const std::string svg = slurp(e.path());
    EXPECT_EQ(testing::xml_problem(svg), "") << e.path();
    EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
#ifdef PHORMICA_XMLLINT
    const std::string cmd = fmt::format("{} --noout '{}'", PHORMICA_XMLLINT, e.path().string());
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
#endif
  }
}

TEST_F(Report, BoxPlotShowsTheMissionItsSenseAndEveryMethod) {
  const std::string svg = slurp(*dir_ / "box-decision_making.svg");
  for (const char* s : {">DECISION MAKING<", "maximise", ">Habanero<", ">EvoPheromone<",
                        ">Random-Walk<", "notch: 95% interval of the median"})
    EXPECT_NE(svg.find(s), std::string::npos) << s;
  EXPECT_NE(slurp(*dir_ / "box-stop.svg").find("minimise"), std::string::npos);
}

TEST_F(Report, PngsDecodeAtTwiceTheSvgSize) {
  for (const char* stem : {"ranks", "usage", "box-stop"}) {
    const cv::Mat img = cv::imread((*dir_ / (std::string(stem) + ".png")).string());
    ASSERT_FALSE(img.empty()) << stem;
    const std::string svg = slurp(*dir_ / (std::string(stem) + ".svg"));
    const size_t w = svg.find("width=\"") + 7;
    EXPECT_EQ(img.cols, 2 * std::stoi(svg.substr(w))) << stem;
  }
}

// Every statistic in summary.md, recomputed with stats.h from results.csv alone.
TEST_F(Report, SummaryStatisticsMatchStatsOnTheCsvData) {
  const std::vector<ResultRow> rows = read_results_csv((*dir_ / "results.csv").string());
  std::map<std::string, std::map<std::string, std::vector<double>>> sums;  // mission, method
  for (const ResultRow& r : rows) {
    std::vector<double>& v = sums[r.mission][r.method];
    if (v.size() < r.design) v.resize(r.design, 0.0);
    v[r.design - 1] += r.score / 3;  // 3 evaluation seeds: the design score is the mean
  }
  const std::string md = slurp(*dir_ / "summary.md");
  auto g = [](double v) { return fmt::format("{:.6g}", v); };
  // Wilcoxon Habanero vs EvoPheromone on STOP.
  const stats::WilcoxonResult w =
      stats::wilcoxon_signed_rank(sums["stop"]["habanero"], sums["stop"]["evopheromone"]);
  EXPECT_NE(md.find(fmt::format("| Habanero | EvoPheromone | {} | {} | {} |", w.n, g(w.statistic),
                                g(w.p_value))),
            std::string::npos);
  // Box statistics of Random-Walk on AGGREGATION.
  const stats::BoxStats b = stats::box_stats(sums["aggregation"]["random-walk"]);
  EXPECT_NE(md.find(fmt::format("| Random-Walk | 4 | {} | {} .. {} |", g(b.median),
                                g(b.notch_lower), g(b.notch_upper))),
            std::string::npos);
  // Friedman over (mission, design) blocks, costs negated for the maximising mission.
  std::vector<double> costs;
  for (const char* m : {"aggregation", "stop", "decision_making"})
    for (size_t d = 0; d < 4; ++d)
      for (const char* k : {"habanero", "evopheromone", "random-walk"})
        costs.push_back(std::string(m) == "decision_making" ? -sums[m][k][d] : sums[m][k][d]);
  const stats::FriedmanResult f = stats::friedman(costs, 12, 3);
  EXPECT_NE(
      md.find(fmt::format("Friedman chi2 = {}, df = 2, p = {};", g(f.statistic), g(f.p_value))),
      std::string::npos);
  const std::vector<stats::RankInterval> iv = stats::average_rank_intervals(f, 0.05);
  EXPECT_NE(md.find(fmt::format("| EvoPheromone | {} | {} .. {} |", g(iv[1].average_rank),
                                g(iv[1].lower), g(iv[1].upper))),
            std::string::npos);
  for (const char* link : {"(ranks.png)", "(usage.png)", "(box-stop.png)", "(box-stop.svg)",
                           "(results.csv)", "(designs.csv)", "(usage.csv)"})
    EXPECT_NE(md.find(link), std::string::npos) << link;
}

TEST(ReportCsv, MalformedRowsAreNamed) {
  const fs::path p = fs::temp_directory_path() / "phormica_bad_results.csv";
  auto write = [&](const std::string& text) { std::ofstream(p) << text; };
  const std::string header = "mission,method,design,seed_index,eval_seed,score\n";
  write(header + "stop,habanero,1,0,2147483649,12.5\nstop,habanero,x,0,1,2\n");
  try {
    read_results_csv(p.string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "results.csv line 3: design \"x\" is not a whole number");
  }
  write(header + "stop,habanero,1,0,5\n");
  EXPECT_THROW(read_results_csv(p.string()), std::runtime_error);
  write(header + "stop,habanero,1,0,5,1.5e\n");
  EXPECT_THROW(read_results_csv(p.string()), std::runtime_error);
  write("mission,score\n");
  EXPECT_THROW(read_results_csv(p.string()), std::runtime_error);
  write(header + "stop,habanero,1,0,5,-0.25\n");
  EXPECT_EQ(read_results_csv(p.string()).at(0).score, -0.25);
  fs::remove(p);
  EXPECT_THROW(read_results_csv(p.string()), std::runtime_error);
}

TEST(ReportCsv, NumbersReadBackExactly) {
  for (double v : {0.1, -1234.5678901234567, 1e-300, 4968.0, 2.0 / 3.0}) {
    const std::string s = csv_number(v);
    EXPECT_EQ(std::stod(s), v) << s;
  }
}

TEST(ReportSummary, HandResultsTables) {
  const Results r = testing::hand_results();
  const std::string md = summary_markdown(r, analyse(r));
  // The hand-computed values of analysis_test.cpp, as the summary prints them.
  EXPECT_NE(md.find("Friedman chi2 = 18, df = 2, p = 0.00012341;"), std::string::npos);
  EXPECT_NE(md.find("| Habanero | EvoPheromone | 6 | 0 | 0.03125 | yes |"), std::string::npos);
  EXPECT_NE(md.find("| Habanero better |"), std::string::npos);
  EXPECT_NE(md.find("| Habanero | 6 | 3.5 | 1.5649 .. 5.4351 | 2 .. 5 | 1 .. 6 | 0 | 3.5 |"),
            std::string::npos);
  EXPECT_NE(md.find("| time | 1:02:05 |"), std::string::npos);  // 3725 s
  // Module usage: design d spends d / 10 exploring: mean over 0..5 = 25%.
  EXPECT_NE(md.find("| AGGREGATION | 25.0 | 75.0 | 0.0 |"), std::string::npos);
}

}  // namespace
}  // namespace phormica::compare

namespace phormica::compare {
namespace {

// A mission name wider than its group of bars is broken in two lines at the space nearest its
// middle; one that fits stays whole. With 6 designs a group is wide enough for "DECISION
// MAKING"; with 2 designs it is not.
TEST(Figures, UsagePlotBreaksMissionNamesWiderThanTheirGroup) {
  Results wide = testing::hand_results();
  const std::string wide_svg = figures::usage_plot(wide).svg();
  EXPECT_NE(wide_svg.find(">DECISION MAKING</text>"), std::string::npos);

  Results narrow = testing::hand_results();
  narrow.options.designs = 2;
  std::vector<DesignRecord> kept;
  for (const DesignRecord& d : narrow.designs)
    if (d.design < 2) kept.push_back(d);
  narrow.designs = kept;
  narrow.missions[0].title = "RENDEZVOUS POINT";
  const std::string svg = figures::usage_plot(narrow).svg();
  EXPECT_EQ(svg.find(">DECISION MAKING</text>"), std::string::npos);
  EXPECT_NE(svg.find(">DECISION</text>"), std::string::npos);
  EXPECT_NE(svg.find(">MAKING</text>"), std::string::npos);
  EXPECT_NE(svg.find(">RENDEZVOUS</text>"), std::string::npos);
  EXPECT_NE(svg.find(">POINT</text>"), std::string::npos);
}

}  // namespace
}  // namespace phormica::compare
