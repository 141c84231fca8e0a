// The campaign's directory: identity, the append-only job log, resumption.
#include "experiment/campaign_store.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "experiment/campaign_manifest.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

InputError out_error(const std::string& rule) { return InputError("command line", "--out", rule); }

}  // namespace

CampaignStore::CampaignStore(std::string dir, const CampaignSpec& spec,
                             const std::vector<CampaignScene>& scenes,
                             const std::vector<CampaignJob>& jobs, const std::string& version)
    : dir_(std::move(dir)), manifest_(campaign_manifest(spec, scenes, jobs, version)), spec_(spec),
      jobs_(jobs) {
  std::error_code ec;
  if (!fs::exists(dir_, ec)) return;
  if (!fs::is_directory(dir_, ec)) throw out_error(dir_ + " exists and is not a directory");
  if (!fs::exists(fs::path(dir_) / "campaign.toml", ec)) {
    if (!fs::is_empty(dir_, ec))
      throw out_error(dir_ + " is not empty and holds no campaign (no campaign.toml): choose an "
                      "empty or new directory");
    return;
  }
  fresh_ = false;
  check_existing(spec, scenes, jobs);
  // The finished jobs: the complete blocks of jobs.log.
  const std::string path = (fs::path(dir_) / "jobs.log").string();
  log_ = read_job_log(read_all(path), jobs);
  rows_ = log_.rows;
  const std::string notice = job_log_notice(log_, path);
  if (!notice.empty()) std::fprintf(stderr, "%s\n", notice.c_str());
}

// The same campaign file, scenes and jobs as the directory's. The manifest's hashes are
// compared by the standard FNV-1a basis or by the short one older manifests hold.
void CampaignStore::check_existing(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                                   const std::vector<CampaignJob>& jobs) {
  if (read_all(fs::path(dir_) / "campaign.toml") != spec.text)
    throw out_error(dir_ + " holds another campaign: its campaign.toml differs from " + spec.source +
                    " (use another --out, or remove " + dir_ + " to start again)");
  switch (manifest_matches(read_all(fs::path(dir_) / "manifest.json"), spec, scenes, jobs)) {
    case ManifestMatch::kSame: return;
    case ManifestMatch::kOther:
      throw out_error(dir_ + " holds the same campaign file but other scenes or jobs (a scene file "
                      "changed since it started): use another --out, or remove " + dir_ +
                      " to start again");
    case ManifestMatch::kUnreadable:
      throw out_error(dir_ + "/manifest.json is missing or unreadable: remove " + dir_ +
                      " to start again");
  }
}

CampaignStore::~CampaignStore() {
  if (fd_ >= 0) ::close(fd_);
}

// jobs.log open for appending and locked: one campaign process a directory, since a second one
// would run the same jobs into the same log.
void CampaignStore::open_log() {
  const std::string log = (fs::path(dir_) / "jobs.log").string();
  fd_ = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw out_error("cannot write " + log + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
    throw out_error("another swarmsim campaign is running in " + dir_ +
                    " (its jobs.log is locked): wait for it, or use another --out");
}

void CampaignStore::prepare() {
  ensure_output_dir(dir_);
  if (fresh_) {
    write_file_atomic((fs::path(dir_) / "manifest.json").string(), manifest_);
    write_file_atomic((fs::path(dir_) / "campaign.toml").string(), spec_.text);
  }
  open_log();
  const std::string log = (fs::path(dir_) / "jobs.log").string();
  if (fresh_ || log_.dropped_lines == 0 || log_.torn_tail_only) {
    // What follows the last complete block, if anything, is a torn write: cut it off.
    if (::ftruncate(fd_, static_cast<off_t>(fresh_ ? 0 : log_.kept.size())) != 0)
      throw out_error("cannot truncate " + log + ": " + std::strerror(errno));
    return;
  }
  // Lines dropped between complete blocks: the log is written again without them, whole, and
  // the new file opened and locked in place of the old one.
  write_file_atomic(log, log_.kept);
  ::close(fd_);
  open_log();
}

void CampaignStore::append(const CampaignJob& job, const JobOutcome& outcome) {
  std::string block = "#job " + std::to_string(job.index + 1) + " " + job.key + "\n" + outcome.rows +
                      "#done " + std::to_string(job.index + 1) + "\n";
  const char* p = block.data();
  std::size_t left = block.size();
  while (left > 0) {
    const ssize_t w = ::write(fd_, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0)
      throw OutputError("cannot append job " + std::to_string(job.index + 1) + " to " + dir_ +
                        "/jobs.log (" + std::strerror(w < 0 ? errno : ENOSPC) + "); the " +
                        std::to_string(rows_.size()) + " jobs finished before it are kept there: "
                        "make room and run the same command again to resume");
    p += w, left -= static_cast<std::size_t>(w);
  }
  // No fsync: a killed process loses nothing written; a power cut may lose the last blocks,
  // and a torn one is cut off at the next start.
  std::vector<std::string> rows;
  std::istringstream in(outcome.rows);
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  rows_[job.index] = std::move(rows);
}

std::vector<std::string> CampaignStore::rows_in_order() const {
  std::vector<std::string> out;
  for (const auto& [i, rows] : rows_) out.insert(out.end(), rows.begin(), rows.end());
  return out;
}

}  // namespace swarmsim
