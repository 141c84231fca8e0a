// Byte identity of the flight's outputs: three flights of the swarmsim binary, their
// summary.json and flight.csv compared byte for byte with the files under tests/golden/,
// written by the binary of the commit before the flight was split into its stages. A change
// meant to keep behaviour (a refactor) must keep these bytes.
//
//   paper      `fly scenes/paper.toml`: the default planner (iSCA) and seed, default flight
//              options; drones that touch the ground and an obstacle, flip and crash (~25 s).
//   crash      `fly crash.toml --paths crash_paths.json --max-time 60`: a head-on obstacle hit,
//              a leg on the ground, two drones flown into each other; every contact kind, the
//              crash rule's flip and 1 s cases, and the verdict's rules and sentences.
//   disturbed  `fly scene.toml --paths paths.json --turbulence light --disturbance-seed 7`: a
//              generated scene with every disturbance on (wind, turbulence, gusts, motor lag,
//              thrust and mass scatter, sensor noise, ISA air).
//
// Left out of the comparison, and only these: summary.json's "wall_seconds" and
// "real_time_factor" (wall time of the stepping loop, and simulated time over it: they change
// from run to run) and "plan"."paths" (the path of the paths file, which names this machine's
// directories). Their values are replaced by "(left out)" on both sides; every other byte,
// the lines holding them included, is compared.
//
// The paper flight's flight.csv is 46 MB, too large to keep: tests/golden/paper/flight.csv.blocks
// holds the FNV-1a 64 hash of every block of kBlockLines lines instead (and the line count), so
// a difference is still found to the block, and the test names its first line.
//
// SWARMSIM_GOLDEN_UPDATE=1 writes the golden files from the binary instead of comparing (and
// SWARMSIM_GOLDEN_BINARY=PATH runs that binary instead of the built one): only for a change
// that means to change the outputs, with the reason in its commit.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kBlockLines = 2000;  // Lines of flight.csv a block hash covers.

bool updating() {
  const char* u = std::getenv("SWARMSIM_GOLDEN_UPDATE");
  return u && std::string(u) == "1";
}

std::string binary() {
  const char* b = std::getenv("SWARMSIM_GOLDEN_BINARY");
  return b && *b ? b : SWARMSIM_BINARY;
}

std::string golden(const std::string& rel) { return testing::source_path("tests/golden/" + rel); }

// summary.json with the run-dependent values (wall times, the paths file's path) replaced.
std::string normalised_summary(const std::string& text) {
  static const std::regex kLeftOut(
      R"re(^(  "wall_seconds": |  "real_time_factor": |    "paths": )[^,\n]*(,?)$)re",
      std::regex::multiline);
  return std::regex_replace(text, kLeftOut, "$1\"(left out)\"$2");
}

// FNV-1a 64 of `text` as 16 hex digits.
std::string fnv1a64(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;  // The FNV-1a 64 offset basis.
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// The lines of `text`, each with its '\n'.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::size_t next = end == std::string::npos ? text.size() : end + 1;
    out.push_back(text.substr(at, next - at));
    at = next;
  }
  return out;
}

// One line a block: "lines FIRST-LAST HASH", numbered from 1, the header line 1.
std::string block_hashes(const std::string& csv) {
  const std::vector<std::string> lines = lines_of(csv);
  std::ostringstream out;
  out << "flight.csv: " << lines.size() << " lines, " << csv.size() << " bytes; FNV-1a 64 of "
      << "every " << kBlockLines << " lines\n";
  for (std::size_t first = 0; first < lines.size(); first += kBlockLines) {
    const std::size_t last = std::min(lines.size(), first + kBlockLines);
    std::string block;
    for (std::size_t k = first; k < last; ++k) block += lines[k];
    out << "lines " << first + 1 << "-" << last << " " << fnv1a64(block) << "\n";
  }
  return out.str();
}

// The first line where `a` and `b` differ, numbered from 1, with both lines; "" when equal.
std::string first_difference(const std::string& a, const std::string& b) {
  const std::vector<std::string> la = lines_of(a), lb = lines_of(b);
  for (std::size_t k = 0; k < std::max(la.size(), lb.size()); ++k) {
    const std::string x = k < la.size() ? la[k] : "(none)\n";
    const std::string y = k < lb.size() ? lb[k] : "(none)\n";
    if (x != y) return "line " + std::to_string(k + 1) + ":\n  golden: " + x + "  now:    " + y;
  }
  return "";
}

// Compares `now` with the golden file `rel` (or writes it when updating).
void expect_same_bytes(const std::string& rel, const std::string& now) {
  if (updating()) {
    testing::write_text(golden(rel), now);
    return;
  }
  ASSERT_TRUE(fs::exists(golden(rel))) << golden(rel);
  const std::string want = testing::read_text(golden(rel));
  EXPECT_TRUE(want == now) << rel << " differs at " << first_difference(want, now);
}

// Runs `fly ARGS --out DIR` in tests/golden/NAME and compares its summary.json and flight.csv
// (as block hashes when `hash_log`) with the golden files of NAME.
void check_flight(const std::string& name, const std::string& args, bool hash_log) {
  const std::string out = testing::temp_dir("golden_" + name);
  const testing::RunResult r = testing::run_shell("cd " + golden(name) + " && " + binary() +
                                                  " fly " + args + " --out " + out + " 2>&1");
  // 0 pass, 3 a failed verdict (the crash flights): both write every output.
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.exit_code << "\n" << r.output;
  const std::string summary = testing::read_text(out + "/summary.json");
  const std::string csv = testing::read_text(out + "/flight.csv");
  ASSERT_FALSE(summary.empty()) << r.output;
  ASSERT_FALSE(csv.empty()) << r.output;
  expect_same_bytes(name + "/summary.json", normalised_summary(summary));
  if (!hash_log) {
    expect_same_bytes(name + "/flight.csv", csv);
  } else {
    const std::string hashes = block_hashes(csv);
    expect_same_bytes(name + "/flight.csv.blocks", hashes);
    if (!updating() && testing::read_text(golden(name + "/flight.csv.blocks")) != hashes) {
      // Name the first block that differs by its first line, to find the simulated time.
      const std::vector<std::string> want = lines_of(testing::read_text(golden(name + "/flight.csv.blocks")));
      const std::vector<std::string> now = lines_of(hashes);
      const std::vector<std::string> rows = lines_of(csv);
      for (std::size_t k = 1; k < std::min(want.size(), now.size()); ++k)
        if (want[k] != now[k]) {
          const std::size_t first = (k - 1) * kBlockLines;
          ADD_FAILURE() << "first block that differs: " << now[k]
                        << "  its first line now: " << (first < rows.size() ? rows[first] : "");
          break;
        }
    }
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(out);
}

TEST(GoldenOutputTest, SummaryLeavesOutOnlyWallTimesAndThePathsFilesPath) {
  const std::string in =
      "{\n  \"plan\": {\n    \"paths\": \"/tmp/x/paths.json\",\n    \"algorithm\": \"isca\",\n"
      "  },\n  \"sim_time\": 5.5,\n  \"wall_seconds\": 47.45,\n  \"real_time_factor\": 112.1,\n"
      "  \"timestep\": 0.005,\n  \"drones\": [\n    {\n      \"wall_seconds\": 1\n    }\n  ]\n}\n";
  const std::string want =
      "{\n  \"plan\": {\n    \"paths\": \"(left out)\",\n    \"algorithm\": \"isca\",\n"
      "  },\n  \"sim_time\": 5.5,\n  \"wall_seconds\": \"(left out)\",\n"
      "  \"real_time_factor\": \"(left out)\",\n  \"timestep\": 0.005,\n  \"drones\": [\n    {\n"
      "      \"wall_seconds\": 1\n    }\n  ]\n}\n";
  EXPECT_EQ(normalised_summary(in), want);
  EXPECT_EQ(fnv1a64(""), "cbf29ce484222325");   // The FNV-1a 64 test vectors.
  EXPECT_EQ(fnv1a64("a"), "af63dc4c8601ec8c");
}

TEST(GoldenOutputTest, PaperFlightIsByteIdentical) {
  check_flight("paper", testing::source_path("scenes/paper.toml"), true);
}

TEST(GoldenOutputTest, CrashFlightIsByteIdentical) {
  check_flight("crash", "crash.toml --paths crash_paths.json --max-time 60", false);
}

TEST(GoldenOutputTest, DisturbedFlightIsByteIdentical) {
  check_flight("disturbed", "scene.toml --paths paths.json --turbulence light --disturbance-seed 7",
               false);
}

}  // namespace
}  // namespace swarmsim
