// The smoke campaign's outputs against the ones of the build this redesign started from
// (tests/golden/campaign-smoke/, written by that build's binary with
// `swarmsim campaign campaigns/smoke.toml --threads 1 --out DIR` run in the source tree). A
// change to how the campaign is read, run or written must leave these bytes as they are, or
// change the golden files in the same commit and say why.
//
// Left out, as the only parts that depend on the machine: results.csv's plan_seconds and
// fly_seconds (its last two columns), campaign.dat's last field (median planning time, s) and
// summary.md's planning-time cells (columns headed "... (s)"). Everything else is compared byte
// for byte: every other column of results.csv, campaign.gp, manifest.json (hashes included).
#include <gtest/gtest.h>

#include <filesystem>

#include "campaign_outputs.h"
#include "test_util.h"

namespace swarmsim {
namespace {

using testing::read_text;
using testing::run_shell;
using testing::source_path;
using testing::temp_dir;
using testing::write_text;

// Runs the smoke campaign from the source tree (manifest.json records the campaign file's path
// as given) and compares each output, timings removed, with its golden copy. The masked outputs
// are left beside the run's own as FILE.golden: copying those over tests/golden/campaign-smoke/
// updates the golden files.
TEST(CampaignGolden, SmokeOutputsAreByteIdenticalToTheLandedBuild) {
  const std::string dir = temp_dir("campaign_golden");
  const auto r = run_shell("cd " + source_path("") + " && " SWARMSIM_BINARY
                           " campaign campaigns/smoke.toml --threads 1 --out " + dir + "/out 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  struct Output {
    const char* file;
    std::string (*masked)(const std::string&);
  };
  const Output outputs[] = {
      {"results.csv", testing::without_timings},
      {"summary.md", testing::summary_without_times},
      {"campaign.dat", testing::dat_without_times},
      {"campaign.gp", [](const std::string& s) { return s; }},
      {"manifest.json", [](const std::string& s) { return s; }}};
  for (const Output& o : outputs) {
    const std::string got = o.masked(read_text(dir + "/out/" + o.file));
    write_text(dir + "/out/" + o.file + ".golden", got);
    const std::string want = read_text(source_path("tests/golden/campaign-smoke/") + o.file);
    ASSERT_FALSE(want.empty()) << o.file;
    EXPECT_EQ(got, want) << o.file << " differs from tests/golden/campaign-smoke/" << o.file
                         << " (this run's, masked: " << dir << "/out/" << o.file << ".golden)";
  }
}

// The masks remove what they say and nothing else (hand-made inputs).
TEST(CampaignGolden, MasksRemoveOnlyTheTimings) {
  EXPECT_EQ(testing::without_timings("a,b,plan_seconds,fly_seconds\n1,\"x,y\",0.5,1.25\n"),
            "a,b\n1,\"x,y\"\n");
  EXPECT_EQ(testing::dat_without_times("# f p\n2 100 51 100 0.41\n\n"), "# f p\n2 100 51 100\n\n");
  EXPECT_EQ(testing::summary_without_times("text (s)\n\n| p | plan time p50 (s) | n |\n|---|---|---|\n"
                                           "| a | 0.494 | 3 |\n\nafter | 1 (s)"),
            "text (s)\n\n| p | plan time p50 (s) | n |\n|---|---|---|\n| a | ~ | 3 |\n\nafter | 1 (s)");
}

}  // namespace
}  // namespace swarmsim
