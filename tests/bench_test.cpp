// swarmsim bench end to end on reduced budgets: outputs checked against each other and the
// rules of the protocol (seeds, failures, AFV), thread-count independence, reproduction by
// `plan`, Ctrl-C, bad input; and the segment-crossing check on hand-made geometry.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/numbering.h"
#include "common/palette.h"
#include "common/rng.h"
#include "experiment/protocol.h"
#include "experiment/segment_check.h"
#include "experiment/summary.h"
#include "experiment/tables.h"
#include "planners/registry.h"
#include "test_util.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::run_swarmsim;

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_text(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// The column of a CSV header row named `name` (fails the test when there is none).
std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  EXPECT_NE(it, header.end()) << "no column " << name;
  return static_cast<std::size_t>(it - header.begin());
}

// The file's text without its last column (the wall time).
std::string without_last_column(const std::string& path) {
  std::istringstream in(read_text(path));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

const std::string kPaper = testing::source_path("scenes/paper.toml");
// N = 12, T = 25: 12 x 26 evaluations a drone for the SCA family and PSO.
const std::string kBudget = " --population 12 --iterations 25 ";

TEST(SegmentCheckTest, CountsSegmentsThroughSpheresOnly) {
  const Scene scene = parse_scene(testing::small_scene(), "small");  // sphere (500,500,500) R 100
  // Straight through the centre: one segment, crossing.
  EXPECT_EQ(segment_crossings(scene, {{100, 500, 500}, {900, 500, 500}}), 1);
  // Detour through (500, 700, 500): the centre is 400 * 200 / |(400, 200)| = 178.9 m from each
  // segment, outside R = 100.
  EXPECT_EQ(segment_crossings(scene, {{100, 500, 500}, {500, 700, 500}, {900, 500, 500}}), 0);
  // Waypoints 150 m either side of the sphere, segment through it: counted although neither
  // waypoint is inside (the paper's cost would not see it).
  EXPECT_EQ(segment_crossings(scene, {{100, 500, 500}, {350, 500, 500}, {650, 500, 500},
                                      {900, 500, 500}}),
            1);
  // Passing at exactly R (tangent) is not inside.
  EXPECT_EQ(segment_crossings(scene, {{100, 600, 500}, {900, 600, 500}}), 0);
  EXPECT_EQ(segment_crossings(scene, {{100, 599, 500}, {900, 599, 500}}), 1);
}

TEST(SegmentCheckTest, SegmentThroughTwoSpheresCountsOnce) {
  Scene scene = parse_scene(testing::small_scene(), "small");
  scene.obstacles.push_back({{300, 500, 500}, 50});
  EXPECT_EQ(segment_crossings(scene, {{100, 500, 500}, {900, 500, 500}}), 1);
  EXPECT_EQ(segment_crossings(scene, {{100, 500, 500}, {400, 500, 500}, {900, 500, 500}}), 2);
}

// A hand-made protocol result: one drone, T = 30, two runs of "sca" and "isca".
RunRecord record(int algorithm, int run, double fv, std::vector<double> curve, double seconds,
                 int crossings) {
  RunRecord r;
  r.done = true;
  r.algorithm = algorithm;
  r.run = run;
  DronePlan dp;
  dp.cost.total = fv;
  dp.curve = std::move(curve);
  dp.seconds = seconds;
  dp.evaluations = 100;
  r.plan.drones.push_back(dp);
  r.plan.seconds = seconds;
  r.crossings = {crossings};
  return r;
}

TEST(SummaryTest, AggregatesMatchHandValues) {
  const Scene scene = parse_scene(testing::small_scene(), "small");  // one drone, threshold 1.13
  ProtocolConfig config;
  config.algorithms = {"sca", "isca"};
  config.runs = 2;
  // sca: run 1 at 2.0 until t = 4 then 1.2 (fails), run 2 flat at 1.0; AFV 1.5 then 1.1 from
  // t = 5, so |AFV(t-20) - AFV(t)| < 0.001 first at t = 25.
  std::vector<double> step(31, 1.2), flat(31, 1.0), slope(31), bump(31);
  for (int t = 0; t < 5; ++t) step[t] = 2.0;
  // isca: both runs fall 0.01 an iteration to 1.7 (0.2 per 20: never converged); run 2's
  // answer is worse at t = 1 (a curve that rises, as cmaes-shortcut's can), and AFV
  // averages the curves as recorded.
  for (int t = 0; t <= 30; ++t) slope[t] = bump[t] = 2.0 - 0.01 * t;
  bump[1] = 5.0;
  ProtocolResult result;
  result.records = {record(0, 1, 1.2, step, 0.1, 2), record(0, 2, 1.0, flat, 0.3, 1),
                    record(1, 1, 1.7, slope, 0.2, 0), record(1, 2, 1.7, bump, 0.2, 0)};
  const auto s = summarize(scene, config, result);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].formation_afv, 1.1);
  EXPECT_EQ(s[0].ami[0], 25);
  EXPECT_DOUBLE_EQ(s[0].formation_ami, 25.0);
  EXPECT_FALSE(s[0].formation_ami_censored);
  EXPECT_EQ(s[0].failure_total, 1);
  EXPECT_DOUBLE_EQ(s[0].failure_rate, 0.5);
  EXPECT_DOUBLE_EQ(s[0].mean_seconds, 0.2);
  EXPECT_EQ(s[0].crossing_segments[0], 3);
  EXPECT_EQ(s[0].paths_crossing, 2);
  EXPECT_EQ(s[0].paths_crossing_passed, 1);  // run 2: FV 1.0 passes, 1 segment crosses
  EXPECT_DOUBLE_EQ(s[0].afv_curve[0][4], 1.5);
  EXPECT_DOUBLE_EQ(s[0].afv_curve[0][5], 1.1);
  EXPECT_EQ(s[1].ami[0], -1);
  EXPECT_DOUBLE_EQ(s[1].formation_ami, 30.0);  // counted as T
  EXPECT_TRUE(s[1].formation_ami_censored);
  EXPECT_DOUBLE_EQ(s[1].afv_curve[0][1], 3.495);  // (1.99 + 5.0) / 2
  EXPECT_DOUBLE_EQ(s[1].afv_curve[0][30], 1.7);   // the mean final FV
  EXPECT_DOUBLE_EQ(s[1].run1_curve[0][1], 1.99);
  EXPECT_EQ(s[1].last_iteration, 30);
  EXPECT_EQ(s[1].failure_total, 2);

  // Not the paper's scene: our columns only, no paper values beside them.
  const std::string t = tables_markdown(scene, config, s, {"swarmsim bench x", 1.0, 2});
  EXPECT_NE(t.find("| sca | 25 | 25.0 |\n"), std::string::npos) << t;
  EXPECT_NE(t.find("| isca | >30 | >=30.0 |\n"), std::string::npos) << t;
  // iSCA vs SCA: 100 (1.7 - 1.1) / 1.1 = +54.545 %; failure rate 1.0 vs 0.5: -100 %; iSCA vs
  // itself 0.
  EXPECT_NE(t.find("| isca | 1.7000 | 1.7000 | +54.545 | +0.000 |\n"), std::string::npos) << t;
  EXPECT_NE(t.find("| isca | 2 | 2 | 1.000 | 100.00 | -100.000 | +0.000 |\n"), std::string::npos)
      << t;
  for (const char* paper : {"34.2", "62.8", "-2.076", "+84.057", "paper FAMI", "MATLAB", "SCENARIO"})
    EXPECT_EQ(t.find(paper), std::string::npos) << paper;
  EXPECT_NE(t.find("Not the paper's scene"), std::string::npos) << t;
  EXPECT_NE(t.find("(1 drone planned in order"), std::string::npos) << t;
}

TEST(TablesTest, PaperSceneIsTheStatedGeometryShiftedOrNot) {
  const Scene paper = load_scene(kPaper);
  EXPECT_TRUE(is_paper_scene(paper));
  EXPECT_TRUE(is_paper_scene(translated(paper, {1000, -500, 250})));
  Scene moved = paper;
  moved.drones[4].goal.y -= 1;
  EXPECT_FALSE(is_paper_scene(moved));
  Scene six = paper;
  six.drones.push_back({{200, 15000, 350}, {16000, 500, 350}});
  EXPECT_FALSE(is_paper_scene(six));
  EXPECT_FALSE(is_paper_scene(parse_scene(testing::small_scene(), "small")));
}

TEST(BenchCliTest, OutputsAgreeWithEachOtherAndTheProtocol) {
  const std::string out = testing::temp_dir("bench_out");
  const auto r = run_swarmsim("bench " + kPaper + kBudget +
                              "--runs 3 --algos sca,isca,pso --threads 2 --seed 5 --no-figures "
                              "--out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("seed 0x5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("runs 9/9"), std::string::npos) << r.output;

  // runs.csv: 3 algorithms x 3 runs x 5 drones, in job order.
  const auto rows = read_csv(out + "/runs.csv");
  ASSERT_EQ(rows.size(), 1u + 3 * 3 * 5);
  EXPECT_EQ(rows[0][0], "algorithm");
  EXPECT_EQ(rows[0].back(), "seconds");
  const std::vector<std::string> algos = {"sca", "isca", "pso"};
  std::map<std::string, double> fv;  // "algo/drone/run" -> FV
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& c = rows[i];
    ASSERT_EQ(c.size(), 13u);
    const std::size_t k = i - 1;
    EXPECT_EQ(c[0], algos[k / 15]);
    const int run = std::stoi(c[1]);
    EXPECT_EQ(run, static_cast<int>(k / 5 % 3) + 1);
    EXPECT_EQ(c[2], seed_text(derive_seed(5, run)));  // "0x...": survives spreadsheets
    EXPECT_EQ(std::stoi(c[3]), static_cast<int>(k % 5) + 1);
    EXPECT_TRUE(c[4] == "0" || c[4] == "1") << c[4];  // certified
    const double f = std::stod(c[5]);
    EXPECT_NEAR(f, std::stod(c[6]) + std::stod(c[7]) + std::stod(c[8]), 1e-8);
    EXPECT_GE(std::stod(c[6]), 1.0);  // path length ratio
    EXPECT_EQ(std::stoll(c[9]), 12 * 26);
    EXPECT_EQ(c[10], f < 1.13 ? "1" : "0");  // the paper's criterion
    const int crossings = std::stoi(c[11]);
    EXPECT_GE(crossings, 0);
    EXPECT_LE(crossings, 9);  // D - 1 segments
    fv[c[0] + "/" + c[3] + "/" + c[1]] = f;
  }

  // curves.csv: AFV(T) is the mean of the runs' final FV, fv_run1(T) run 1's.
  const auto curves = read_csv(out + "/curves.csv");
  ASSERT_EQ(curves.size(), 1u + 3 * 5 * 26);
  EXPECT_EQ(curves[0][3], "fv_run1");
  for (std::size_t i = 1; i < curves.size(); ++i) {
    const auto& c = curves[i];
    if (c[2] != "25") continue;
    const std::string key = c[0] + "/" + c[1] + "/";
    const double mean = (fv[key + "1"] + fv[key + "2"] + fv[key + "3"]) / 3;
    EXPECT_NEAR(std::stod(c[4]), mean, 1e-8) << key;
    EXPECT_NEAR(std::stod(c[3]), fv[key + "1"], 1e-8) << key;
  }
  // AFV never rises (a mean of running minima).
  for (std::size_t i = 2; i < curves.size(); ++i)
    if (curves[i][0] == curves[i - 1][0] && curves[i][1] == curves[i - 1][1])
      EXPECT_LE(std::stod(curves[i][4]), std::stod(curves[i - 1][4]) + 1e-12);

  // tables.md: every table, the paper's values beside ours.
  const std::string t = read_text(out + "/tables.md");
  for (const char* h : {"Tables 5, 9", "Tables 6, 11", "Tables 7, 10", "Tables 8, 12",
                        "rank-sum", "Segments through obstacles", "62.8", "34.2", "-2.076"})
    EXPECT_NE(t.find(h), std::string::npos) << h;
  EXPECT_TRUE(fs::exists(out + "/paths-run1-isca.json"));
  EXPECT_FALSE(fs::exists(out + "/figures"));
}

// bench --fly flies each run's plan on its own schedule: two flows crossing at one level under
// deconfliction "time", where every certified plan delays one drone; flown with every drone
// leaving at once (as bench did), each of them met the other at the crossing and failed.
TEST(BenchCliTest, FlyFliesEachPlanOnItsSchedule) {
  const std::string dir = testing::temp_dir("bench_time");
  testing::write_text(dir + "/s.toml", testing::timed_crossing_scene());
  const auto r = run_swarmsim("bench " + dir + "/s.toml --runs 2 --algos pso,isca --fly none --threads 2 --no-figures --out " + dir + "/o");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string flown = testing::read_text(dir + "/o/flown.csv");
  int rows = 0, passed = 0;
  std::istringstream in(flown);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    ++rows;
    passed += line.find(",1,pass,") != std::string::npos;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(passed, 4) << flown;
}

TEST(BenchCliTest, IdenticalForAnyThreadCount) {
  std::string first_runs, first_curves;
  for (const char* threads : {"1", "2", "3"}) {
    const std::string out = testing::temp_dir(std::string("bench_threads_") + threads);
    const auto r = run_swarmsim("bench " + kPaper + kBudget + "--runs 4 --algos isca,abc,cl "
                                "--seed 11 --no-figures --threads " + threads + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string runs = without_last_column(out + "/runs.csv");
    const std::string curves = read_text(out + "/curves.csv");
    ASSERT_GT(runs.size(), 1000u);
    if (first_runs.empty()) {
      first_runs = runs, first_curves = curves;
      continue;
    }
    EXPECT_EQ(runs, first_runs) << "threads " << threads;
    EXPECT_EQ(curves, first_curves) << "threads " << threads;
  }
}

TEST(BenchCliTest, RowSeedReproducesTheRunWithPlan) {
  const std::string out = testing::temp_dir("bench_repro"), plan = testing::temp_dir("bench_plan");
  ASSERT_EQ(run_swarmsim("bench " + kPaper + kBudget +
                         "--runs 2 --algos ipso --seed 3 --no-figures --out " + out).exit_code, 0);
  const auto rows = read_csv(out + "/runs.csv");
  ASSERT_EQ(rows.size(), 11u);
  const std::string seed = rows[6][2];  // run 2, drone 1
  ASSERT_EQ(rows[6][1], "2");
  const auto r = run_swarmsim("plan " + kPaper + kBudget + "--algo ipso --seed " + seed +
                              " --out " + plan);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_text(plan + "/paths.json"));
  for (int d = 0; d < 5; ++d)
    EXPECT_NEAR(j["drones"][d]["cost"]["total"].get<double>(), std::stod(rows[6 + d][5]), 1e-9);
}

// Starts swarmsim with `args`, reading its stderr; returns the pid and the read end.
pid_t spawn(const std::vector<std::string>& args, int& err_fd) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], 2);
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    close(fds[0]);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(SWARMSIM_BINARY, argv.data());
    _exit(127);
  }
  close(fds[1]);
  err_fd = fds[0];
  return pid;
}

TEST(BenchCliTest, CtrlCKeepsFinishedRunsAndSaysItStopped) {
  const std::string out = testing::temp_dir("bench_sigint");
  int err = -1;
  const pid_t pid = spawn({SWARMSIM_BINARY, "bench", kPaper, "--population", "30", "--iterations",
                           "40", "--runs", "5000", "--algos", "sca", "--threads", "2", "--seed",
                           "8", "--no-figures", "--out", out},
                          err);
  ASSERT_GT(pid, 0);
  // 1 - Wait for the progress line to pass 10 % (stderr is a pipe: a line each 10 %), then
  // interrupt.
  std::string text;
  char buf[256];
  bool interrupted = false;
  while (ssize_t n = read(err, buf, sizeof buf)) {
    if (n < 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (!interrupted && text.find("(10 %)") != std::string::npos) {
      kill(pid, SIGINT);
      interrupted = true;
    }
  }
  close(err);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(interrupted) << text;
  ASSERT_TRUE(WIFEXITED(status)) << text;
  EXPECT_EQ(WEXITSTATUS(status), 130) << text;
  EXPECT_NE(text.find("stopped by Ctrl-C"), std::string::npos) << text;

  // 2 - The finished runs, a prefix 1..k in order, and nothing that looks complete.
  EXPECT_FALSE(fs::exists(out + "/runs.csv"));
  EXPECT_FALSE(fs::exists(out + "/tables.md"));
  const auto rows = read_csv(out + "/runs.partial.csv");
  ASSERT_GE(rows.size(), 1u + 500 * 5);  // at least 10 % of 5000 runs
  ASSERT_LT(rows.size(), 1u + 5000 * 5);
  ASSERT_EQ((rows.size() - 1) % 5, 0u);
  for (std::size_t i = 1; i < rows.size(); ++i)
    ASSERT_EQ(std::stoi(rows[i][1]), static_cast<int>((i - 1) / 5) + 1);
  // 3 - The same rows as a complete run of the first 3 runs.
  const std::string full = testing::temp_dir("bench_sigint_full");
  ASSERT_EQ(run_swarmsim("bench " + kPaper + " --population 30 --iterations 40 --runs 3 "
                         "--algos sca --seed 8 --no-figures --out " + full).exit_code, 0);
  std::string partial_head;
  std::istringstream in(without_last_column(out + "/runs.partial.csv"));
  std::string line;
  for (int i = 0; i < 1 + 15 && std::getline(in, line); ++i) partial_head += line + "\n";
  EXPECT_EQ(partial_head, without_last_column(full + "/runs.csv"));
}

TEST(BenchCliTest, FiguresAreWrittenAsPng) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string out = testing::temp_dir("bench_figures");
  const auto r = run_swarmsim("bench " + kPaper + " --population 10 --iterations 30 --runs 2 "
                              "--algos sca,isca --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  for (const char* name : {"fv_run1", "afv", "paths_2d", "paths_3d", "ami", "failures",
                           "running_time"}) {
    const std::string png = out + "/figures/" + name + ".png";
    const std::string bytes = read_text(png);
    ASSERT_GT(bytes.size(), 5000u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
    EXPECT_FALSE(fs::exists(png + ".part"));
  }
}

// The curve and the table describe one cost: for every algorithm the bench knows (cmaes-shortcut,
// which optimises another cost and shortcuts its path after the optimiser ends, and the
// peers included), the last point of each drone's AFV curve is the mean of its runs' final FV.
TEST(BenchCliTest, LastAfvPointIsTheMeanFinalFvForEveryAlgorithm) {
  std::vector<std::string> algos = algorithm_names();
  for (const auto& n : extra_algorithm_names()) algos.push_back(n);
  std::string list;
  for (const auto& n : algos) list += (list.empty() ? "" : ",") + n;
  const std::string out = testing::temp_dir("bench_curve_ends");
  const auto r = run_swarmsim("bench " + kPaper + kBudget + "--runs 3 --seed 4 --no-figures "
                              "--algos " + list + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // Mean final FV per algorithm and drone, from runs.csv.
  const auto rows = read_csv(out + "/runs.csv");
  ASSERT_GT(rows.size(), 1u);
  const std::size_t ra = column(rows[0], "algorithm"), rd = column(rows[0], "drone"),
                    rf = column(rows[0], "fv");
  std::map<std::string, double> sum;
  std::map<std::string, int> count;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::string key = rows[i][ra] + "/" + rows[i][rd];
    sum[key] += std::stod(rows[i][rf]);
    ++count[key];
  }
  // The AFV curve's last point per algorithm and drone, from curves.csv.
  const auto curves = read_csv(out + "/curves.csv");
  const std::size_t ca = column(curves[0], "algorithm"), cd = column(curves[0], "drone"),
                    ct = column(curves[0], "iteration"), cv = column(curves[0], "afv");
  std::map<std::string, std::pair<int, double>> last;  // key -> (iteration, afv)
  for (std::size_t i = 1; i < curves.size(); ++i) {
    const std::string key = curves[i][ca] + "/" + curves[i][cd];
    const int t = std::stoi(curves[i][ct]);
    if (!last.count(key) || t > last[key].first) last[key] = {t, std::stod(curves[i][cv])};
  }
  ASSERT_EQ(last.size(), algos.size() * 5);
  for (const auto& [key, n] : count) {
    ASSERT_EQ(n, 3) << key;
    ASSERT_TRUE(last.count(key)) << key;
    EXPECT_NEAR(last[key].second, sum[key] / n, 1e-9) << key << " at iteration " << last[key].first;
  }
}

// cmaes-shortcut's curve is its answer's FV: it reaches the path's FV only at its end,
// and is in the scene's cost (paper) although the optimiser runs on the segment cost.
TEST(BenchCliTest, ShortcutCurveEndsAtThePlannedFv) {
  const std::string out = testing::temp_dir("bench_shortcut_plan");
  const auto r = run_swarmsim("plan " + kPaper + " --algo cmaes-shortcut --seed 2 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(read_text(out + "/paths.json"));
  const auto rows = read_csv(out + "/convergence.csv");
  std::map<int, double> end;  // drone number -> last FV of its curve
  for (std::size_t i = 1; i < rows.size(); ++i) end[std::stoi(rows[i][0])] = std::stod(rows[i][2]);
  ASSERT_EQ(end.size(), 5u);
  for (int d = 0; d < 5; ++d) {
    const double fv = j["drones"][d]["cost"]["total"].get<double>();
    EXPECT_NEAR(end[d + 1], fv, 1e-9 * fv) << "drone " << d + 1;
  }
}

// afv.png and fv_run1.png show every iteration of the longest curve: cmaes-shortcut runs
// planner.recommended_iterations (150) while the others run --iterations 20. The figures draw
// drones in the video's palette, with a legend numbering them from 1, the obstacles numbered and
// a side view (x, z) under each top view.
TEST(BenchCliTest, FiguresShowEveryIterationInThePalette) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string out = testing::temp_dir("bench_figures_range");
  const auto r = run_swarmsim("bench " + kPaper + " --population 10 --iterations 20 --runs 2 "
                              "--algos pso,cmaes-shortcut --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string gp = read_text(out + "/figures/figures.gp");
  for (const std::string name : {"fv_run1", "afv"}) {
    const std::size_t figure = gp.find("set output '" + name + ".png.part'");
    ASSERT_NE(figure, std::string::npos) << name;
    const std::size_t range = gp.find("set xrange [", figure);
    ASSERT_NE(range, std::string::npos) << name;
    EXPECT_EQ(gp.substr(range, 19), "set xrange [0:150]\n") << name;
  }
  // curves.dat: block 0 (pso) has t = 0..20, block 1 (cmaes-shortcut) t = 0..150.
  std::istringstream dat(read_text(out + "/figures/curves.dat"));
  std::vector<int> last_t(1, -1);
  std::string line;
  int blanks = 0;
  while (std::getline(dat, line)) {
    if (line.empty()) {
      if (++blanks == 2) last_t.push_back(-1);
      continue;
    }
    blanks = 0;
    if (line[0] == '#') continue;
    const int t = std::stoi(line);
    EXPECT_EQ(t, last_t.back() + 1);  // every iteration, in order
    last_t.back() = t;
  }
  ASSERT_GE(last_t.size(), 2u);
  EXPECT_EQ(last_t[0], 20);
  EXPECT_EQ(last_t[1], 150);
  // Linetype k is drone k in the palette of the video (src/common/palette.h).
  for (int k = 0; k < 8; ++k) {
    const DroneColour c = drone_palette(k);
    char want[64];
    auto byte = [](float v) { return static_cast<int>(std::lround(255 * v)); };
    std::snprintf(want, sizeof want, "set linetype %d lc rgb '#%02x%02x%02x'", k + 1, byte(c.r),
                  byte(c.g), byte(c.b));
    EXPECT_NE(gp.find(want), std::string::npos) << want;
  }
  // The legend numbers drones from 1.
  EXPECT_NE(gp.find("for [d=1:D] keyentry with linespoints lt d ps 0.5 title "
                    "sprintf('drone %d', d)"),
            std::string::npos);
  for (const char* obs : {"'obs 1'", "'obs 2'", "'obs 3'", "'obs 4'"})
    EXPECT_NE(gp.find(obs), std::string::npos) << obs;
  EXPECT_EQ(gp.find("'obs 0'"), std::string::npos);
  EXPECT_NE(gp.find("using 1:3 with linespoints"), std::string::npos);  // the side view
  EXPECT_NE(gp.find("cost paper"), std::string::npos);                  // the curves' cost
  for (const char* name : {"fv_run1", "afv", "paths_2d", "paths_3d"})
    EXPECT_TRUE(fs::exists(out + "/figures/" + name + ".png")) << name;
}

struct BadCase {
  const char* name;
  std::string args;
  const char* expect;
};

class BenchCliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BenchCliBadInput, ExitsTwoWithOneLineAndNoOutput) {
  const BadCase& c = GetParam();
  const std::string out = testing::temp_dir(std::string("bench_bad_") + c.name);
  const auto r = run_swarmsim("bench " + c.args + " --out " + out + "/o");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(c.expect), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(out + "/o"));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BenchCliBadInput,
    ::testing::Values(
        BadCase{"algo", kPaper + " --algos sca,foo", "'--algos': unknown algorithm 'foo'"},
        BadCase{"twice", kPaper + " --algos sca,sca", "listed twice"},
        BadCase{"runs", kPaper + " --runs 0", "--runs"},
        BadCase{"threads", kPaper + " --threads x", "--threads"},
        BadCase{"scene", "/nonexistent/scene.toml", "/nonexistent/scene.toml"},
        BadCase{"flag", kPaper + " --bogus 1", "--bogus"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace swarmsim
