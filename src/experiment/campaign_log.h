// jobs.log read back: the complete job blocks it holds, and what else it holds.
//
//   #job <n> <key>
//   <its results.csv rows>
//   #done <n>
//
// A block is complete when its #done names its own job and its job number and key are the
// campaign's. Everything else (a block cut short by a kill, a stray or repeated line, a block of
// a job already read) belongs to no complete block and is dropped; the complete blocks after it
// are kept.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "experiment/campaign_jobs.h"

namespace swarmsim {

struct JobLog {
  std::map<int, std::vector<std::string>> rows;  // Job index -> its rows, for complete blocks.
  std::string kept;             // The complete blocks, in the log's order: the log as it should be.
  std::size_t dropped_lines = 0;  // Lines (a last one without its line break counted) dropped.
  std::size_t first_dropped_line = 0;  // 1-based; 0 when nothing was dropped.
  std::string first_dropped_text;      // That line (at most 60 characters).
  bool torn_tail_only = false;  // What was dropped is one block cut short at the end of the log.
};

JobLog read_job_log(const std::string& log, const std::vector<CampaignJob>& jobs);

// The line the campaign prints about what it dropped (empty when nothing was): a torn last
// block, or lines that belong to no complete block.
std::string job_log_notice(const JobLog& log, const std::string& path);

}  // namespace swarmsim
