// manifest.json of a campaign's directory: the program, the campaign file's hash, the job keys'
// hash and each scene's id, origin and text hash (docs/formats.md). Two manifests that agree on
// the jobs and the scenes are the same campaign.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiment/campaign_jobs.h"
#include "experiment/campaign_spec.h"

namespace swarmsim {

// FNV-1a 64 of `s`: offset basis 14695981039346656037, prime 1099511628211
// (Fowler, Noll, Vo; draft-eastlake-fnv), as standard FNV tools compute it.
std::uint64_t fnv1a64(const std::string& s);

// The same with the offset basis 1469598103934665603 (a digit short), which manifests written
// before the standard basis was used hold; read only, to resume their directories.
std::uint64_t fnv1a64_short_basis(const std::string& s);

// manifest.json's text, its hashes by `hash`.
std::string campaign_manifest(const CampaignSpec& spec, const std::vector<CampaignScene>& scenes,
                              const std::vector<CampaignJob>& jobs, const std::string& version,
                              std::uint64_t (*hash)(const std::string&) = fnv1a64);

// Whether an existing manifest's text describes these jobs and scenes, its hashes by either
// basis.
enum class ManifestMatch { kSame, kOther, kUnreadable };
ManifestMatch manifest_matches(const std::string& existing, const CampaignSpec& spec,
                      const std::vector<CampaignScene>& scenes, const std::vector<CampaignJob>& jobs);

}  // namespace swarmsim
