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

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

CampaignStore::CampaignStore(std::string dir, const CampaignSpec& spec,
                             const std::vector<CampaignScene>& scenes,
                             const std::vector<CampaignJob>& jobs, const std::string& version)
    : dir_(std::move(dir)), spec_(spec), jobs_(jobs) {
  namespace fs = std::filesystem;
  manifest_ = campaign_manifest(spec, scenes, jobs, version);
  std::error_code ec;
  if (!fs::exists(dir_, ec)) return;
  if (!fs::is_directory(dir_, ec))
    throw InputError("command line", "--out", dir_ + " exists and is not a directory");
  const fs::path copy = fs::path(dir_) / "campaign.toml";
  if (!fs::exists(copy, ec)) {
    if (!fs::is_empty(dir_, ec))
      throw InputError("command line", "--out", dir_ + " is not empty and holds no campaign "
                       "(no campaign.toml): choose an empty or new directory");
    return;
  }
  fresh_ = false;
  if (read_all(copy) != spec.text)
    throw InputError("command line", "--out", dir_ + " holds another campaign: its campaign.toml "
                     "differs from " + spec.source + " (use another --out, or remove " + dir_ +
                     " to start again)");
  // The manifest's hashes are compared by the standard FNV-1a basis or by the short one that
  // manifests written before it hold.
  switch (manifest_matches(read_all(fs::path(dir_) / "manifest.json"), spec, scenes, jobs)) {
    case ManifestMatch::kSame: break;
    case ManifestMatch::kOther:
      throw InputError("command line", "--out", dir_ + " holds the same campaign file but other "
                       "scenes or jobs (a scene file changed since it started): use another "
                       "--out, or remove " + dir_ + " to start again");
    case ManifestMatch::kUnreadable:
      throw InputError("command line", "--out", dir_ + "/manifest.json is missing or unreadable: "
                       "remove " + dir_ + " to start again");
  }

  // The finished jobs: complete blocks of jobs.log.
  const std::string log = read_all(fs::path(dir_) / "jobs.log");
  std::size_t pos = 0;
  while (pos < log.size()) {
    const std::size_t eol = log.find('\n', pos);
    if (eol == std::string::npos || log.compare(pos, 5, "#job ") != 0) break;
    std::istringstream head(log.substr(pos + 5, eol - pos - 5));
    int n = 0;
    std::string key;
    head >> n >> key;
    std::vector<std::string> rows;
    std::size_t p = eol + 1;
    bool complete = false;
    while (p < log.size()) {
      const std::size_t e = log.find('\n', p);
      if (e == std::string::npos) break;
      const std::string line = log.substr(p, e - p);
      p = e + 1;
      if (line.rfind("#done ", 0) == 0) {
        complete = std::atoi(line.c_str() + 6) == n;
        break;
      }
      rows.push_back(line);
    }
    if (!complete || n < 1 || n > static_cast<int>(jobs.size()) || jobs[n - 1].key != key) break;
    rows_[n - 1] = std::move(rows);
    pos = p;
  }
  // What follows the last complete block is a torn write: cut at prepare().
  if (pos < log.size()) std::fprintf(stderr, "swarmsim campaign: %s/jobs.log: dropping an "
                                     "unfinished last record (%zu bytes); that job runs again\n",
                                     dir_.c_str(), log.size() - pos);
  log_valid_size_ = pos;
}

CampaignStore::~CampaignStore() {
  if (fd_ >= 0) ::close(fd_);
}

void CampaignStore::prepare() {
  namespace fs = std::filesystem;
  ensure_output_dir(dir_);
  if (fresh_) {
    write_file_atomic((fs::path(dir_) / "manifest.json").string(), manifest_);
    write_file_atomic((fs::path(dir_) / "campaign.toml").string(), spec_.text);
  }
  const std::string log = (fs::path(dir_) / "jobs.log").string();
  fd_ = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError("command line", "--out", "cannot write " + log + ": " + std::strerror(errno));
  // One campaign process a directory: a second one would run the same jobs into the same log.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
    throw InputError("command line", "--out", "another swarmsim campaign is running in " + dir_ +
                     " (its jobs.log is locked): wait for it, or use another --out");
  if (::ftruncate(fd_, static_cast<off_t>(fresh_ ? 0 : log_valid_size_)) != 0)
    throw InputError("command line", "--out", "cannot truncate " + log + ": " + std::strerror(errno));
}

void CampaignStore::append(const CampaignJob& job, const JobOutcome& outcome) {
  std::string block = "#job " + std::to_string(job.index + 1) + " " + job.key + "\n" + outcome.rows +
                      "#done " + std::to_string(job.index + 1) + "\n";
  const char* p = block.data();
  std::size_t left = block.size();
  while (left > 0) {
    const ssize_t w = ::write(fd_, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::runtime_error("cannot append to " + dir_ + "/jobs.log: " + std::strerror(errno));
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
