// The output directory of a campaign, and how it survives being killed (docs/campaigns.md).
//
// DIR/campaign.toml   the campaign file's bytes, copied when the campaign first starts
// DIR/manifest.json   program version, jobs and each scene's id and hash: the campaign's identity
// DIR/jobs.log        every finished job as one block, appended with a single write:
//                       #job <n> <key>
//                       <its results.csv rows>
//                       #done <n>
//                     A block without its #done line (the process died while writing it) is cut
//                     off when the campaign starts again, and the job runs again.
// DIR/results.csv, summary.md, *.png   rebuilt from jobs.log, in job order, at the end of each run.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "experiment/campaign_jobs.h"
#include "experiment/campaign_run.h"
#include "experiment/campaign_spec.h"

namespace swarmsim {

class CampaignStore {
 public:
  // Opens DIR for `spec`. A DIR holding another campaign (its campaign.toml differs, or a scene
  // or the job list changed) is refused with InputError naming --out; a DIR that exists and is
  // not a campaign's is refused too. Nothing is written until prepare().
  CampaignStore(std::string dir, const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                const std::vector<CampaignJob>& jobs, const std::string& version);
  ~CampaignStore();
  CampaignStore(const CampaignStore&) = delete;
  CampaignStore& operator=(const CampaignStore&) = delete;

  // Creates DIR, writes campaign.toml and manifest.json if new, cuts a torn last block off
  // jobs.log and opens it for appending. Throws InputError when DIR cannot be written.
  void prepare();

  // Jobs already finished in DIR (by index).
  bool done(int index) const { return rows_.count(index) > 0; }
  int done_count() const { return static_cast<int>(rows_.size()); }

  // Appends a finished job (not a cancelled one) in one write.
  void append(const CampaignJob& job, const JobOutcome& outcome);

  // Every finished job's rows, in job order.
  std::vector<std::string> rows_in_order() const;

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_, manifest_;
  const CampaignSpec& spec_;
  const std::vector<CampaignJob>& jobs_;
  std::map<int, std::vector<std::string>> rows_;  // Job index -> its rows.
  std::size_t log_valid_size_ = 0;  // Bytes of jobs.log up to the last complete block.
  bool fresh_ = true;
  int fd_ = -1;
};

}  // namespace swarmsim
