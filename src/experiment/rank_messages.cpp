#include "experiment/rank_messages.h"

#include <nlohmann/json.hpp>

namespace swarmsim {

std::string setup_message(const CampaignWork& work) {
  nlohmann::json j;
  j["source"] = work.spec.source;
  j["text"] = work.spec.text;
  auto& sc = j["scenes"] = nlohmann::json::array();
  for (const CampaignScene& s : work.scenes)
    sc.push_back({{"id", s.id}, {"family", s.family}, {"origin", s.origin}, {"seed", s.seed}, {"text", s.text}});
  return j.dump();
}

CampaignWork work_from_setup(const std::string& message) {
  const auto j = nlohmann::json::parse(message);
  CampaignWork w;
  w.spec = parse_campaign(j.at("text"), j.at("source"));
  for (const auto& s : j.at("scenes")) {
    CampaignScene cs;
    cs.id = s.at("id"), cs.family = s.at("family"), cs.origin = s.at("origin");
    cs.seed = s.at("seed"), cs.text = s.at("text");
    w.scenes.push_back(cs);
  }
  w.jobs = make_jobs(w.spec, w.scenes);
  return w;
}

std::string outcome_message(const JobOutcome& o) {
  return nlohmann::json{{"i", o.index}, {"c", o.cancelled}, {"f", o.failed}, {"r", o.reason},
                        {"rows", o.rows}, {"s", o.seconds}}.dump();
}

JobOutcome outcome_from_message(const std::string& message) {
  const auto j = nlohmann::json::parse(message);
  JobOutcome o;
  o.index = j.at("i"), o.cancelled = j.at("c"), o.failed = j.at("f");
  o.reason = j.at("r"), o.rows = j.at("rows"), o.seconds = j.at("s");
  return o;
}

}  // namespace swarmsim
