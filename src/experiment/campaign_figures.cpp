// campaign.dat and campaign.gp, and the two PNGs gnuplot draws from them.
#include "experiment/campaign_figures.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "experiment/campaign_tally.h"
#include "experiment/statistics.h"

namespace swarmsim {
namespace {

// The jobs that did not fail, by (family, planner, drones); "all families" too when several.
struct FigureData {
  std::vector<std::string> planners, families;
  std::set<int> sizes;
  std::map<std::tuple<std::string, std::string, int>, JobTally> cells;
};

FigureData figure_data(std::vector<JobRow> jobs) {
  // Failed jobs count as neither success nor failure (as in summary.md): they are left out.
  jobs.erase(std::remove_if(jobs.begin(), jobs.end(), [](const JobRow& j) { return j.failed; }), jobs.end());
  FigureData d;
  for (const JobRow& j : jobs) {
    if (std::find(d.planners.begin(), d.planners.end(), j.planner) == d.planners.end())
      d.planners.push_back(j.planner);
    if (std::find(d.families.begin(), d.families.end(), j.family) == d.families.end())
      d.families.push_back(j.family);
    d.cells[{j.family, j.planner, j.drones}].add(j);
    d.sizes.insert(j.drones);
  }
  // One panel per family, then every family together (when there are several).
  const std::string all = "all families";
  if (d.families.size() > 1) {
    for (const JobRow& j : jobs) d.cells[{all, j.planner, j.drones}].add(j);
    d.families.push_back(all);
  }
  return d;
}

// One data block per (family, planner): drones, success %, its CI, median plan time.
std::string data_blocks(const FigureData& d, bool flown) {
  const double jitter = 0.012 * std::max(1, *d.sizes.rbegin() - *d.sizes.begin() + 2);
  std::ostringstream data;
  for (const std::string& f : d.families)
    for (std::size_t pi = 0; pi < d.planners.size(); ++pi) {
      const std::string& p = d.planners[pi];
      data << "# " << f << " " << p << "\n";
      int rows = 0;
      for (const auto& [k, v] : d.cells) {
        if (std::get<0>(k) != f || std::get<1>(k) != p) continue;
        ++rows;
        const long long kk = flown ? v.formation_pass : v.certified_formations;
        const long long nn = flown ? v.flights : v.jobs;
        const Interval ci = nn ? wilson_interval(kk, nn) : Interval{0, 0};
        // Planners side by side around each swarm size, so that their intervals do not hide
        // one another.
        const double shift = (static_cast<double>(pi) - (d.planners.size() - 1) / 2.0) * jitter;
        data << std::get<2>(k) + shift << " " << (nn ? 100.0 * kk / nn : 0) << " " << 100 * ci.lower << " "
             << 100 * ci.upper << " " << std::max(1e-3, median(v.plan_seconds)) << "\n";
      }
      // A planner with no row here (every job of it failed) still gets its block: gnuplot's
      // `index` does not count an empty block, and every later series would take the next one's
      // data under this one's name.
      if (rows == 0) data << "NaN NaN NaN NaN NaN\n";
      data << "\n\n";
    }
  return data.str();
}

// The script's layout: the panels, then one slot for the legend shared by all of them.
struct Layout {
  int cols = 1, rows = 1;
  std::string xtics;
};

Layout layout_of(const FigureData& d) {
  Layout l;
  const std::size_t slots = d.families.size() + 1;
  l.cols = static_cast<int>(std::min<std::size_t>(slots, 3));
  l.rows = static_cast<int>((slots + l.cols - 1) / l.cols);
  for (int n : d.sizes) l.xtics += (l.xtics.empty() ? "" : ", ") + std::to_string(n);
  return l;
}

// One figure: a panel per family, a line per planner, then the legend panel.
void panels(std::ostream& gp, const FigureData& d, const Layout& l, const std::string& name,
            const std::string& ylabel, const std::string& setup, const std::string& using_cols,
            const std::string& style) {
  gp << "set output '" << name << ".png.part'\n" << setup
     << "set multiplot layout " << l.rows << "," << l.cols << " title '" << ylabel << "'\n";
  for (std::size_t fi = 0; fi < d.families.size(); ++fi) {
    gp << "set title '" << d.families[fi] << "'\nset xlabel 'drones'\nplot ";
    for (std::size_t pi = 0; pi < d.planners.size(); ++pi) {
      const std::size_t index = fi * d.planners.size() + pi;
      gp << (pi ? ", " : "") << "'campaign.dat' index " << index << " using " << using_cols
         << " " << style << " lw 2 pt 7 lc " << pi + 1 << " title '" << d.planners[pi] << "'";
    }
    gp << "\n";
  }
  // The legend: the planners' styles, drawn with no data in a frameless panel.
  gp << "set key center center font ',11' spacing 1.4\nunset border\nunset tics\nunset grid\n"
        "unset title\nunset xlabel\nunset ylabel\nset yrange [0:1]\nunset logscale y\nplot ";
  for (std::size_t pi = 0; pi < d.planners.size(); ++pi)
    gp << (pi ? ", " : "") << "NaN with linespoints lw 2 pt 7 lc " << pi + 1 << " title '"
       << d.planners[pi] << "'";
  gp << "\nunset multiplot\nset output\nunset key\nset border\nset tics\nset grid\n"
     << "set xtics (" << l.xtics << ")\nset xlabel 'drones'\n";
}

std::string script(const FigureData& d) {
  const Layout l = layout_of(d);
  const int lo = *d.sizes.begin(), hi = *d.sizes.rbegin();
  std::ostringstream gp;
  gp << "# Generated by swarmsim campaign; run `gnuplot campaign.gp` in this folder.\n"
     << "set terminal pngcairo size " << 480 * l.cols << "," << 380 * l.rows + 40 << " font 'sans,10'\n"
     << "unset key\nset grid\nset xtics (" << l.xtics << ")\n"
     << "set xrange [" << lo - 0.5 - 0.05 * (hi - lo) << ":" << hi + 0.5 + 0.05 * (hi - lo) << "]\n";
  panels(gp, d, l, "success_vs_drones", "formation flown safe (certified when plan only), % with 95 % CI",
         "set yrange [0:105]\nunset logscale y\nset ylabel '%'\n", "1:2:3:4", "with yerrorlines");
  panels(gp, d, l, "plan_time_vs_drones", "median planning time per job (s)",
         "set autoscale y\nset logscale y\nset ylabel 's'\n", "1:5", "with linespoints");
  return gp.str();
}

}  // namespace

FigureOutcome write_campaign_figures(const CampaignSpec& spec, const std::vector<std::string>& rows,
                                     const std::string& dir) {
  const FigureData d = figure_data(read_jobs(rows));
  if (d.cells.empty()) return {false, {}, "no job finished without failing"};
  const bool flown = spec.action != CampaignAction::kPlan;
  // The figures are the last output: one that cannot be written is said, not thrown, so that
  // results.csv and summary.md, written before, stand.
  for (const auto& [name, text] : {std::pair<const char*, std::string>{"campaign.dat", data_blocks(d, flown)},
                                   {"campaign.gp", script(d)}}) {
    const std::filesystem::path path = std::filesystem::path(dir) / name;
    std::ofstream out(path);
    out << text;
    if (!out.flush()) return {false, {}, "cannot write " + path.string()};
  }
  return run_gnuplot(dir, "campaign.gp", {"success_vs_drones", "plan_time_vs_drones"});
}

}  // namespace swarmsim
