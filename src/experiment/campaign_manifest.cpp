// manifest.json: the campaign's identity, and whether a directory holds the same campaign.
#include "experiment/campaign_manifest.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace swarmsim {
namespace {

constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

std::uint64_t fnv1a64_from(std::uint64_t basis, const std::string& s) {
  std::uint64_t h = basis;
  for (unsigned char c : s) h = (h ^ c) * kFnvPrime;
  return h;
}

std::string hex64(std::uint64_t h) {
  char b[24];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

}  // namespace

std::uint64_t fnv1a64(const std::string& s) { return fnv1a64_from(14695981039346656037ULL, s); }

std::uint64_t fnv1a64_short_basis(const std::string& s) {
  return fnv1a64_from(1469598103934665603ULL, s);
}

std::string campaign_manifest(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                              const std::vector<CampaignJob>& jobs, const std::string& version,
                              std::uint64_t (*hash)(const std::string&)) {
  // The identity: the campaign file, the scenes' texts, the job keys. The version is recorded,
  // not compared: a newer build may finish an older campaign.
  nlohmann::ordered_json m;
  m["program"] = "swarmsim";
  m["version"] = version;
  m["campaign"] = spec.name;
  m["campaign_file"] = spec.source;
  m["campaign_hash"] = hex64(hash(spec.text));
  m["jobs"] = jobs.size();
  std::string keys;
  for (const CampaignJob& j : jobs) keys += j.key + "\n";
  m["jobs_hash"] = hex64(hash(keys));
  nlohmann::ordered_json sc = nlohmann::ordered_json::array();
  for (const CampaignScene& s : scenes)
    sc.push_back({{"id", s.id}, {"family", s.family}, {"origin", s.origin}, {"hash", hex64(hash(s.text))}});
  m["scenes"] = sc;
  return m.dump(1) + "\n";
}

ManifestMatch manifest_matches(const std::string& existing, const CampaignSpec& spec,
                               const std::vector<CampaignScene>& scenes,
                               const std::vector<CampaignJob>& jobs) {
  try {
    const auto old = nlohmann::json::parse(existing);
    for (auto hash : {fnv1a64, fnv1a64_short_basis}) {
      const auto now = nlohmann::json::parse(campaign_manifest(spec, scenes, jobs, "", hash));
      if (old.at("jobs_hash") == now.at("jobs_hash") && old.at("scenes") == now.at("scenes"))
        return ManifestMatch::kSame;
    }
  } catch (const nlohmann::json::exception&) {
    return ManifestMatch::kUnreadable;
  }
  return ManifestMatch::kOther;
}

}  // namespace swarmsim
