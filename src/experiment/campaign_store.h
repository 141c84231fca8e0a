// The output directory of a campaign, and how it survives being killed (docs/campaigns.md).
//
// DIR/campaign.toml   the campaign file's bytes, copied when the campaign first starts
// DIR/manifest.json   program version, jobs and each scene's id and hash: the campaign's identity
//                     (campaign_manifest.h)
// DIR/jobs.log        every finished job as one block, appended with a single write
//                     (campaign_log.h). What belongs to no complete block (a block cut short by
//                     a kill, a stray line) is dropped when the campaign starts again, and those
//                     jobs run again.
// DIR/results.csv, summary.md, *.png   rebuilt from jobs.log, in job order, at the end of each run.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "experiment/campaign_jobs.h"
#include "experiment/campaign_log.h"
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

  // Creates DIR, writes campaign.toml and manifest.json if new, drops from jobs.log what belongs
  // to no complete block and opens it for appending. Throws InputError when DIR cannot be written.
  void prepare();

  // Jobs already finished in DIR (by index).
  bool done(int index) const { return rows_.count(index) > 0; }
  int done_count() const { return static_cast<int>(rows_.size()); }

  // Appends a finished job (not a cancelled one) in one write. Throws OutputError when it
  // cannot (a full disk): the jobs appended before are kept, and the next start resumes.
  void append(const CampaignJob& job, const JobOutcome& outcome);

  // Every finished job's rows, in job order.
  std::vector<std::string> rows_in_order() const;

  const std::string& dir() const { return dir_; }

 private:
  void check_existing(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                      const std::vector<CampaignJob>& jobs);
  void open_log();

  std::string dir_, manifest_;
  const CampaignSpec& spec_;
  const std::vector<CampaignJob>& jobs_;
  std::map<int, std::vector<std::string>> rows_;  // Job index -> its rows.
  JobLog log_;      // jobs.log as read when the store opened.
  bool fresh_ = true;
  int fd_ = -1;
};

}  // namespace swarmsim
