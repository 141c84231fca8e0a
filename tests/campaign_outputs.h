// A campaign's outputs with their wall-time parts removed, so that two runs can be compared
// byte for byte (campaign_test.cpp, campaign_golden_test.cpp). Wall time is the one thing in a
// campaign's outputs that depends on the machine (docs/campaigns.md).
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace swarmsim::testing {

// Splits `text` at '\n' (a last line without one is kept, an empty last piece too).
inline std::vector<std::string> text_lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  for (std::size_t eol; (eol = text.find('\n', pos)) != std::string::npos; pos = eol + 1)
    out.push_back(text.substr(pos, eol - pos));
  out.push_back(text.substr(pos));
  return out;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) out += (i ? "\n" : "") + lines[i];
  return out;
}

// results.csv without its last two columns, plan_seconds and fly_seconds (wall time), every
// other byte kept. Those two are never quoted, so the cut is at the line's second-to-last comma.
inline std::string without_timings(const std::string& csv) {
  std::vector<std::string> lines = text_lines(csv);
  for (std::string& l : lines) {
    if (l.empty()) continue;
    const std::size_t last = l.rfind(',');
    const std::size_t cut = last == std::string::npos || last == 0 ? std::string::npos : l.rfind(',', last - 1);
    l = cut == std::string::npos ? "<fewer than 3 columns: " + l + ">" : l.substr(0, cut);
  }
  return join_lines(lines);
}

// campaign.dat without its last field, the median planning time (s).
inline std::string dat_without_times(const std::string& dat) {
  std::vector<std::string> lines = text_lines(dat);
  for (std::string& l : lines)
    if (!l.empty() && l[0] != '#') l = l.substr(0, l.rfind(' '));
  return join_lines(lines);
}

// summary.md with every table cell under a header that holds "(s)" (planning times, wall
// seconds) replaced by "~".
inline std::string summary_without_times(const std::string& md) {
  std::vector<std::string> lines = text_lines(md);
  std::vector<std::size_t> timed;  // Cell positions of the current table's timed columns.
  bool in_table = false;
  for (std::string& l : lines) {
    if (l.empty() || l[0] != '|') {
      in_table = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, '|');) cells.push_back(c);
    if (!in_table) {  // The header row.
      in_table = true;
      timed.clear();
      for (std::size_t j = 0; j < cells.size(); ++j)
        if (cells[j].find("(s)") != std::string::npos) timed.push_back(j);
      continue;
    }
    if (l.rfind("|---", 0) == 0) continue;
    for (std::size_t j : timed)
      if (j < cells.size()) cells[j] = " ~ ";
    std::string o;
    for (const std::string& c : cells) o += c + "|";
    if (l.back() != '|') o.pop_back();
    l = o;
  }
  return join_lines(lines);
}

}  // namespace swarmsim::testing
