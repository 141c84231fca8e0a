// Reading jobs.log: complete blocks kept, whatever else it holds dropped and said.
#include "experiment/campaign_log.h"

#include <cstdlib>
#include <sstream>

namespace swarmsim {
namespace {

struct Line {
  std::string text;
  std::size_t number = 0;  // 1-based.
  bool ended = true;       // It has its line break.
};

std::vector<Line> lines_of(const std::string& log) {
  std::vector<Line> out;
  std::size_t pos = 0;
  while (pos < log.size()) {
    const std::size_t eol = log.find('\n', pos);
    Line l;
    l.number = out.size() + 1;
    l.ended = eol != std::string::npos;
    l.text = log.substr(pos, l.ended ? eol - pos : std::string::npos);
    out.push_back(l);
    pos = l.ended ? eol + 1 : log.size();
  }
  return out;
}

// The job number of a "#job N KEY" or "#done N" line, its key; 0 when the line is neither.
int block_number(const std::string& text, const char* tag, std::string* key = nullptr) {
  const std::string t = tag;
  if (text.compare(0, t.size(), t) != 0) return 0;
  std::istringstream in(text.substr(t.size()));
  int n = 0;
  std::string k, extra;
  in >> n;
  if (key) in >> k;
  if (!in || (in >> extra)) return 0;
  if (key) *key = k;
  return n;
}

void drop(JobLog& out, const Line& l) {
  if (out.dropped_lines++ == 0)
    out.first_dropped_line = l.number, out.first_dropped_text = l.text.substr(0, 60);
}

}  // namespace

JobLog read_job_log(const std::string& log, const std::vector<CampaignJob>& jobs) {
  JobLog out;
  const std::vector<Line> lines = lines_of(log);
  std::size_t last_kept = 0;  // Lines up to the end of the last complete block.
  for (std::size_t i = 0; i < lines.size();) {
    std::string key;
    const int n = lines[i].ended ? block_number(lines[i].text, "#job ", &key) : 0;
    if (n == 0) {  // Not the start of a block.
      drop(out, lines[i++]);
      continue;
    }
    // The block's rows, up to its #done or the next #job.
    std::size_t j = i + 1;
    while (j < lines.size() && lines[j].ended && lines[j].text.rfind("#", 0) != 0) ++j;
    const bool done = j < lines.size() && lines[j].ended && block_number(lines[j].text, "#done ") == n;
    const bool ours = n >= 1 && n <= static_cast<int>(jobs.size()) && jobs[n - 1].key == key &&
                      !out.rows.count(n - 1);
    if (!done || !ours) {  // Cut short, or not a job of this campaign: its lines are dropped.
      const std::size_t end = done ? j + 1 : j;
      for (; i < end; ++i) drop(out, lines[i]);
      continue;
    }
    std::vector<std::string>& rows = out.rows[n - 1];
    for (std::size_t k = i; k <= j; ++k) {
      if (k > i && k < j) rows.push_back(lines[k].text);
      out.kept += lines[k].text + "\n";
    }
    i = j + 1;
    last_kept = i;
  }
  // Everything dropped after the last complete block, starting with a #job: a torn last block.
  out.torn_tail_only = out.dropped_lines > 0 && out.first_dropped_line == last_kept + 1 &&
                       lines[last_kept].text.rfind("#job ", 0) == 0;
  return out;
}

std::string job_log_notice(const JobLog& log, const std::string& path) {
  if (log.dropped_lines == 0) return "";
  if (log.torn_tail_only)
    return "swarmsim campaign: " + path + ": dropping an unfinished last record (" +
           std::to_string(log.dropped_lines) + " line(s)); that job runs again; " +
           std::to_string(log.rows.size()) + " finished job(s) kept";
  return "swarmsim campaign: " + path + ": " + std::to_string(log.rows.size()) +
         " finished job(s) kept; dropped " + std::to_string(log.dropped_lines) +
         " line(s) that belong to no complete job record (the first, line " +
         std::to_string(log.first_dropped_line) + ": '" + log.first_dropped_text +
         "'); a job whose record was dropped runs again";
}

}  // namespace swarmsim
