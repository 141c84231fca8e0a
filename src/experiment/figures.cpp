#include "experiment/figures.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>

#include "common/atomic_file.h"
#include "common/number_format.h"
#include "common/numbering.h"
#include "common/palette.h"
#include "experiment/paper_values.h"

namespace swarmsim {
namespace {

namespace fs = std::filesystem;


// The paper's spelling of its algorithms' names; the others as the command line spells them.
std::string display_name(const std::string& n) {
  if (n == "isca") return "iSCA";
  static const char* const paper[] = {"sca", "rcn", "cl", "pso", "ipso", "abc"};
  if (std::find(std::begin(paper), std::end(paper), n) == std::end(paper)) return n;
  std::string u = n;
  for (auto& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

// Single-quoted gnuplot string.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// Panels of a figure, one per algorithm: one row up to 3, else two.
struct Grid {
  int rows, cols;
};
Grid grid(int panels) {
  const int rows = panels <= 3 ? 1 : 2;
  return {rows, (panels + rows - 1) / rows};
}

// A two-line gnuplot title.
std::string two_lines(const std::string& first, const std::string& second) {
  return quoted(first) + ".\"\\n\"." + quoted(second);
}

// 1 - Data files.
// curves.dat: one block per algorithm: t, run-1 FV of each drone, AFV of each drone.
std::string curves_dat(const std::vector<AlgorithmSummary>& s) {
  std::string o = "# t  fv_run1[drone 1..D]  afv[drone 1..D]; one block per algorithm\n";
  for (const auto& a : s) {
    o += "# " + a.name + "\n";
    for (std::size_t t = 0; t < a.afv_curve[0].size(); ++t) {
      o += std::to_string(t);
      for (int d = 0; d < a.drones; ++d) o += " " + significant(a.run1_curve[d][std::min(t, a.run1_curve[d].size() - 1)], 10);
      for (int d = 0; d < a.drones; ++d) o += " " + significant(a.afv_curve[d][t], 10);
      o += "\n";
    }
    o += "\n\n";
  }
  return o;
}

// paths.dat: one block per (algorithm, drone) of run 1: x y z (m).
// crossings.dat: one block per algorithm: the segments of run 1 through an obstacle, each as
// two rows and a blank line; a NaN row keeps empty blocks in place.
void path_data(const Scene& scene, const ProtocolConfig& config, const ProtocolResult& result,
               std::string& paths, std::string& crossings) {
  paths = "# x y z (m) of run 1; one block per algorithm and drone\n";
  crossings = "# x y z (m): run-1 segments that pass through an obstacle; one block per algorithm\n";
  for (int a = 0; a < static_cast<int>(config.algorithms.size()); ++a) {
    const RunRecord& rec = result.records[result.index(a, 1, config.runs)];
    crossings += "NaN NaN NaN\n";
    for (const auto& dp : rec.plan.drones) {
      for (const Vec3& w : dp.path) paths += significant(w.x, 10) + " " + significant(w.y, 10) + " " + significant(w.z, 10) + "\n";
      paths += "\n\n";
      for (std::size_t j = 0; j + 1 < dp.path.size(); ++j) {
        bool through = false;
        for (const Obstacle& o : scene.obstacles)
          through |= point_segment_distance(o.center, dp.path[j], dp.path[j + 1]) < o.radius;
        if (!through) continue;
        for (const Vec3& w : {dp.path[j], dp.path[j + 1]})
          crossings += significant(w.x, 10) + " " + significant(w.y, 10) + " " + significant(w.z, 10) + "\n";
        crossings += "\n";
      }
    }
    crossings += "\n\n";
  }
}

// bars.dat: name, our FAMI, paper FAMI, our failure number, our time (s), paper time (s).
std::string bars_dat(const std::vector<AlgorithmSummary>& s) {
  std::string o = "# name fami paper_fami failures seconds paper_seconds ('?' = not in the paper)\n";
  auto val = [](double v) { return std::isnan(v) ? std::string("?") : significant(v, 10); };
  for (const auto& a : s) {
    const PaperValues p = paper_values(a.name);
    o += "\"" + display_name(a.name) + "\" " + significant(a.formation_ami, 10) + " " + val(p.formation_ami) +
         " " + std::to_string(a.failure_total) + " " + significant(a.mean_seconds, 10) + " " +
         val(p.formation_seconds) + "\n";
  }
  return o;
}

// 2 - The gnuplot script.

// Drone d's (0-based) colour in the palette the video uses, as gnuplot's '#rrggbb'.
std::string drone_rgb(int d) {
  const DroneColour c = drone_palette(d);
  char buf[16];
  auto byte = [](float v) {
    return static_cast<int>(std::lround(255 * std::clamp(v, 0.0f, 1.0f)));
  };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

// The video's ground (the mean of its checker, src/model/mjcf.cpp), the plot area of every
// figure that draws drones: the palette is chosen to stand out on it, white and yellow included.
const char* const kGround = "#63785e";
const char* const kObstacleFill = "fc rgb '#999999' fs solid 0.5 border lc rgb '#333333'";

// A round tick step, 1, 2 or 5 x 10^k: the smallest that gives at most `intervals` intervals
// over `extent`.
double tick_step(double extent, int intervals) {
  if (!(extent > 0)) return 1;
  const double raw = extent / intervals, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

// A plot box fixed on the canvas (screen fractions, 0 at the bottom left).
struct Box {
  double left, bottom, right, top;
};
std::string margins(const Box& b) {
  return "set lmargin at screen " + significant(b.left, 10) + "\nset rmargin at screen " + significant(b.right, 10) +
         "\nset bmargin at screen " + significant(b.bottom, 10) + "\nset tmargin at screen " + significant(b.top, 10) + "\n";
}

// The terminal line for a canvas of w x h pixels (pngcairo when there, else png).
std::string terminal(int w, int h) {
  const std::string size = std::to_string(w) + "," + std::to_string(h);
  return "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) { set terminal pngcairo size " + size +
         " font 'Sans,11' } else { set terminal png size " + size + " }\n";
}

// Settings every figure starts from (after `reset`, which keeps terminal, output and linetypes).
const char* const kCommon = "reset\nset datafile missing '?'\nset grid\n";

// The one legend of a figure of drone paths, drawn last in its multiplot: drones 1..D (as the
// terminal numbers them), the crossing segments and the obstacles, in a strip across the bottom
// of the canvas (height `strip`, screen fraction) on the ground colour like the plot areas.
std::string path_legend(double strip, bool crossings, bool obstacles) {
  std::string o = "unset parametric\nunset object\nunset label\nset origin 0,0\nset size 1,1\n" +
                  margins({0.01, 0, 0.99, strip}) +
                  "unset border\nunset tics\nunset xlabel\nunset ylabel\nunset title\n"
                  "unset grid\nset xrange [0:1]\nset yrange [0:1]\n"
                  "set key inside center center horizontal opaque fc rgb '" + std::string(kGround) +
                  "' box samplen 2\n";
  o += "plot NaN notitle, for [d=1:D] keyentry with linespoints lt d ps 0.5 title "
       "sprintf('drone %d', d)";
  if (crossings) o += ", keyentry with lines lw 5 lc rgb 'red' title 'through an obstacle'";
  if (obstacles) o += ", keyentry with boxes " + std::string(kObstacleFill) + " title 'obstacle'";
  return o + "\n";
}

// The cost the curves and the tables are in, said once for the figures.
std::string cost_words(const Scene& scene) {
  return scene.planner.cost == CostModel::kPaper
             ? "cost paper (eqs 6-11, on the waypoints)"
             : "cost segment (the segment-aware variant)";
}

// What every part of the script reads: the run and the panel grid, one panel per algorithm.
struct ScriptInput {
  const Scene& scene;
  const ProtocolConfig& config;
  const std::vector<AlgorithmSummary>& s;
  const ProtocolResult& result;
  int n, drones;     // Algorithms, drones.
  std::string thr;   // The failure threshold as written.
  int rows, cols;
};

// 2a - The header: D and the drones' linetypes.
std::string script_header(const ScriptInput& in) {
  std::string o;
  o += "# Generated by swarmsim bench; run `gnuplot figures.gp` in this folder.\n";
  o += "D = " + std::to_string(in.drones) + "\n";
  // Linetype k is drone k (1-based) in the video's palette, which repeats after 8 drones.
  for (int k = 0; k < 8; ++k)
    o += "set linetype " + std::to_string(k + 1) + " lc rgb '" + drone_rgb(k) + "' lw 2 pt 7\n";
  o += "set linetype cycle 8\n";
  return o;
}

// 2b - Figs 5, 11 (which = 0: run 1) and 8, 12 (which = 1: AFV): one panel per algorithm, one
// line per drone.
std::string curve_figure(const ScriptInput& in, int which) {
  bool shortcut = false;
  int last_iteration = 0;  // The longest curve's last index: the x range shows every iteration.
  for (const auto& a : in.s) {
    shortcut |= a.name == "cmaes-shortcut";
    last_iteration = std::max(last_iteration, a.last_iteration);
  }
  const std::string cost_line =
      "FV: " + cost_words(in.scene) + " of the path each algorithm would return after iteration t" +
      (shortcut ? "; cmaes-shortcut optimises the segment-aware cost, so its curve (its "
                  "shortcut path's FV) can rise"
                : "");
  const std::string file = which == 0 ? "fv_run1" : "afv";
  std::string o = "\n" + terminal(1600, 900) + kCommon;
  o += "set output '" + file + ".png.part'\n";
  o += "set object 1 rectangle from graph 0,0 to graph 1,1 behind fc rgb '" +
       std::string(kGround) + "' fs solid 1.0 noborder\nset grid lc rgb '#d0d0d0'\n";
  o += "set multiplot layout " + std::to_string(in.rows) + "," + std::to_string(in.cols) + " title " +
       two_lines(which == 0 ? "FV over iterations, run 1 (Figs 5, 11)"
                            : "AFV over iterations, mean of " + std::to_string(in.config.runs) +
                                  " runs (Figs 8, 12)",
                 cost_line) +
       "\n";
  o += "set xlabel 'iteration'\nset ylabel '" + std::string(which == 0 ? "FV" : "AFV") +
       "'\nset logscale y\nset key top right\nset xrange [0:" + std::to_string(last_iteration) +
       "]\n";
  // FV >= 1 (F_pl >= 1): a floor just below it keeps a straight path's curve off the border.
  o += "set yrange [0.95:*]\n";
  for (int a = 0; a < in.n; ++a) {
    const int first = which == 0 ? 2 : 2 + in.drones;
    o += "set title " + quoted(display_name(in.s[a].name)) + "\n";
    o += "plot for [d=1:D] 'curves.dat' index " + std::to_string(a) + " using 1:(column(" +
         std::to_string(first - 1) + "+d)) with lines lt d title sprintf('drone %d', d), " +
         in.thr + " with lines dt 2 lw 1.5 lc rgb 'black' title 'failure " + in.thr + "'\n";
  }
  o += "unset multiplot\n";
  return o;
}

// The canvas of Figs 6, 9 in pixels, and where algorithm a's two views sit on it.
struct PathCanvas {
  const double width = 1600, height = 1000;
  const double title_px = 60, legend_px = 50;
  const double left_px = 78, right_px = 18, panel_title_px = 26, gap_px = 8, bottom_px = 46;
  double cell_w, cell_h, side_px, avail_w, box_w, box_h;
  PathCanvas(const ScriptInput& in) {
    cell_w = width / in.cols;
    cell_h = (height - title_px - legend_px) / in.rows;
    side_px = std::max(60.0, 0.2 * cell_h);
    const Vec3 extent = in.scene.upper - in.scene.lower;
    // The top view's box in pixels: as large as the cell allows with equal axes.
    avail_w = cell_w - left_px - right_px;
    const double avail_h = cell_h - panel_title_px - gap_px - side_px - bottom_px;
    box_w = std::min(avail_w, avail_h * extent.x / extent.y);
    box_h = box_w * extent.y / extent.x;
  }
  // Algorithm a's top view (`side` false) or side view, as screen fractions.
  Box view(const ScriptInput& in, int a, bool side) const {
    const int row = a / in.cols, col = a % in.cols;
    const double cell_left = col * cell_w + 0.5 * (avail_w - box_w);
    const double cell_top = height - title_px - row * cell_h;  // pixels from the bottom
    const Box top{(cell_left + left_px) / width, (cell_top - panel_title_px - box_h) / height,
                  (cell_left + left_px + box_w) / width, (cell_top - panel_title_px) / height};
    if (!side) return top;
    return {top.left, (cell_top - panel_title_px - box_h - gap_px - side_px) / height, top.right,
            (cell_top - panel_title_px - box_h - gap_px) / height};
  }
};

std::string ground_background() {
  return "set object 1 rectangle from graph 0,0 to graph 1,1 behind fc rgb '" + std::string(kGround) +
         "' fs solid 1.0 noborder\n";
}

// Algorithm a's top view: equal axes, obstacles to scale and numbered.
std::string top_view(const ScriptInput& in, const PathCanvas& c, int a) {
  const Scene& scene = in.scene;
  const double ystep = tick_step(scene.upper.y - scene.lower.y, 4);
  std::string o = margins(c.view(in, a, false)) + ground_background() + "set title " +
                  quoted(display_name(in.s[a].name)) + " offset 0,-0.6\nset yrange [" +
                  significant(scene.lower.y, 10) + ":" + significant(scene.upper.y, 10) + "]\nset ytics " +
                  significant(scene.lower.y + ystep, 10) + "," + significant(ystep, 10) +
                  "\nset format x ''\nunset xlabel\nset ylabel 'y (m)'\n";
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    const Obstacle& ob = scene.obstacles[k];
    o += "set object " + std::to_string(k + 2) + " ellipse at " + significant(ob.center.x, 10) + "," +
         significant(ob.center.y, 10) + " size " + significant(2 * ob.radius, 10) + "," + significant(2 * ob.radius, 10) + " " +
         kObstacleFill + " back\n";
    o += "set label " + std::to_string(k + 1) + " 'obs " + std::to_string(number_of(k)) + "' at " +
         significant(ob.center.x + 0.71 * ob.radius, 10) + "," + significant(ob.center.y + 0.71 * ob.radius, 10) +
         " left offset 0.2,0.2 font ',9' tc rgb 'white' front\n";
  }
  o += "plot for [d=0:D-1] 'paths.dat' index (" + std::to_string(a) +
       "*D+d) using 1:2 with linespoints lt (d+1) ps 0.5 notitle, 'crossings.dat' index " +
       std::to_string(a) + " using 1:2 with lines lw 5 lc rgb 'red' notitle\n";
  return o + "unset object\nunset label\n";
}

// Algorithm a's side view (x, z): where the paths leave the plane, up to the highest waypoint
// or obstacle of the panel, with headroom.
std::string side_view(const ScriptInput& in, const PathCanvas& c, int a) {
  const Scene& scene = in.scene;
  double top_z = scene.lower.z + 1;
  for (const Obstacle& ob : scene.obstacles) top_z = std::max(top_z, ob.center.z + ob.radius);
  for (const auto& dp : in.result.records[in.result.index(a, 1, in.config.runs)].plan.drones)
    for (const Vec3& w : dp.path) top_z = std::max(top_z, w.z);
  top_z = std::min(scene.upper.z, scene.lower.z + 1.08 * (top_z - scene.lower.z));
  const double zstep = tick_step(top_z - scene.lower.z, 4);
  std::string o = margins(c.view(in, a, true)) + ground_background() + "unset title\nset yrange [" +
                  significant(scene.lower.z, 10) + ":" + significant(top_z, 10) + "]\nset ytics " + significant(zstep, 10) +
                  "\nset format x '%g'\nset xlabel 'x (m)' offset 0,0.4\nset ylabel 'z (m)'\n";
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k) {
    const Obstacle& ob = scene.obstacles[k];
    o += "set object " + std::to_string(k + 2) + " ellipse at " + significant(ob.center.x, 10) + "," +
         significant(ob.center.z, 10) + " size " + significant(2 * ob.radius, 10) + "," + significant(2 * ob.radius, 10) + " " +
         kObstacleFill + " back\n";
  }
  o += "plot for [d=0:D-1] 'paths.dat' index (" + std::to_string(a) +
       "*D+d) using 1:3 with linespoints lt (d+1) ps 0.4 notitle, 'crossings.dat' index " +
       std::to_string(a) + " using 1:3 with lines lw 5 lc rgb 'red' notitle\n";
  return o + "unset object\n";
}

// 2c - Figs 6, 9: per algorithm a top view over a side view; one legend at the bottom.
std::string path_views(const ScriptInput& in) {
  const PathCanvas c(in);
  const Scene& scene = in.scene;
  std::string o = "\n" + terminal(static_cast<int>(c.width), static_cast<int>(c.height)) + kCommon;
  o += "set output 'paths_2d.png.part'\n";
  o += "set multiplot title " +
       two_lines("Planned paths of run 1 (Figs 6, 9): top view, equal axes, obstacles to scale "
                 "and numbered as on the terminal; below it the side view (x, z), z stretched",
                 "red: a segment through an obstacle") +
       "\n";
  o += "set key off\nset grid lc rgb '#d0d0d0'\nset xrange [" + significant(scene.lower.x, 10) + ":" +
       significant(scene.upper.x, 10) + "]\nset xtics " + significant(tick_step(scene.upper.x - scene.lower.x, 4), 10) + "\n";
  for (int a = 0; a < in.n; ++a)
    o += "# " + in.s[a].name + "\n" + top_view(in, c, a) + side_view(in, c, a);
  return o + path_legend(c.legend_px / c.height, true, !scene.obstacles.empty()) + "unset multiplot\n";
}

// 2d - Figs 7, 10: 3D view with equal axes, spheres as wire frames, one legend at the bottom.
std::string view_3d(const ScriptInput& in) {
  const Scene& scene = in.scene;
  const double title_frac = 0.06, legend_frac = 0.05;
  const double panel_w = 1.0 / in.cols, panel_h = (1 - title_frac - legend_frac) / in.rows;
  const double step = tick_step(std::max({scene.upper.x - scene.lower.x, scene.upper.y - scene.lower.y,
                                          scene.upper.z - scene.lower.z}), 4);
  std::string o = "\n" + terminal(1600, 950) + kCommon;
  o += "set output 'paths_3d.png.part'\n";
  o += "set multiplot title 'Planned paths of run 1, 3D view, equal axes (Figs 7, 10)'\n"
       "set key off\n";
  o += "set parametric\nset urange [0:2*pi]\nset vrange [-pi/2:pi/2]\nset isosamples 16,9\n";
  o += "set view 60,30\nset view equal xyz\nset border 4095\nset xyplane at " + significant(scene.lower.z, 10) +
       "\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nunset zlabel\n"
       "set format z '%g m'\nset xtics " + significant(step, 10) + "\nset ytics " + significant(step, 10) + "\nset ztics " +
       significant(step, 10) + "\n";
  o += "set xrange [" + significant(scene.lower.x, 10) + ":" + significant(scene.upper.x, 10) + "]\nset yrange [" +
       significant(scene.lower.y, 10) + ":" + significant(scene.upper.y, 10) + "]\nset zrange [" + significant(scene.lower.z, 10) + ":" +
       significant(scene.upper.z, 10) + "]\n";
  std::string spheres;
  for (const Obstacle& ob : scene.obstacles)
    spheres += significant(ob.center.x, 10) + "+" + significant(ob.radius, 10) + "*cos(u)*cos(v), " + significant(ob.center.y, 10) + "+" +
               significant(ob.radius, 10) + "*sin(u)*cos(v), " + significant(ob.center.z, 10) + "+" + significant(ob.radius, 10) +
               "*sin(v) with lines lc rgb '#c8c8c8' notitle, ";
  for (int a = 0; a < in.n; ++a) {
    const int row = a / in.cols, col = a % in.cols;
    const double x0 = col * panel_w, y0 = legend_frac + (in.rows - 1 - row) * panel_h;
    // The plot a little right of the panel's edge, so the z tick labels stay inside it.
    o += "set origin " + significant(x0 + 0.03 * panel_w, 10) + "," + significant(y0, 10) + "\nset size " + significant(0.97 * panel_w, 10) +
         "," + significant(panel_h, 10) + "\nset object 1 rectangle from screen " + significant(x0 + 0.004, 10) + "," +
         significant(y0 + 0.004, 10) + " to screen " + significant(x0 + panel_w - 0.004, 10) + "," + significant(y0 + panel_h - 0.004, 10) +
         " behind fc rgb '" + kGround + "' fs solid 1.0 noborder\n";
    o += "set title " + quoted(display_name(in.s[a].name)) + "\n";
    o += "splot " + spheres + "for [d=0:D-1] 'paths.dat' index (" + std::to_string(a) +
         "*D+d) using 1:2:3 with linespoints lt (d+1) ps 0.5 notitle\n";
    o += "unset object 1\n";
  }
  return o + path_legend(legend_frac, false, false) + "unset multiplot\n";
}

// 2e - Figs 13-15: bar charts.
std::string bar_charts(const ScriptInput& in) {
  std::string o = "\n" + terminal(900, 600) + kCommon;
  o += "set style data histograms\nset style histogram clustered gap 1\n"
       "set style fill solid 0.8 border -1\nset boxwidth 0.9\nset xrange [*:*]\nset yrange [0:*]\n"
       "set xlabel 'algorithm'\nunset grid\nset grid ytics\nset key top center horizontal\n"
       "set offsets 0, 0, graph 0.12, 0\n";
  o += "set output 'ami.png.part'\nset title 'Formation average minimum iterations (Fig. 13); a drone "
       "that never meets the criterion counts as T = " + std::to_string(in.scene.planner.iterations) +
       "'\n"
       "set ylabel 'FAMI (iterations)'\n"
       "plot 'bars.dat' using 2:xtic(1) title 'this run' lc rgb '#1f77b4' lw 1, '' using 3 title "
       "'paper' lc rgb '#ff7f0e' lw 1\n";
  o += "set output 'failures.png.part'\nset title 'Formation failure number over " +
       std::to_string(in.config.runs) + " runs, FV >= " + in.thr + " (Fig. 14)'\n"
       "set ylabel 'failed paths'\n"
       "plot 'bars.dat' using 4:xtic(1) title 'this run' lc rgb '#1f77b4' lw 1\n";
  o += "set output 'running_time.png.part'\nset title 'Formation running time (Fig. 15); paper: "
       "MATLAB, 3.7 GHz'\nset ylabel 'time (s)'\n"
       "plot 'bars.dat' using 5:xtic(1) title 'this run (C++, one thread a run)' lc rgb '#1f77b4' "
       "lw 1, '' using 6 title 'paper' lc rgb '#ff7f0e' lw 1\n";
  return o + "unset output\n";
}

std::string script(const Scene& scene, const ProtocolConfig& config,
                   const std::vector<AlgorithmSummary>& s, const ProtocolResult& result) {
  const int n = static_cast<int>(s.size());
  const Grid panels = grid(n);
  const ScriptInput in{scene, config, s, result, n, static_cast<int>(scene.drones.size()),
                       significant(scene.planner.failure_threshold, 10), panels.rows, panels.cols};
  return script_header(in) + curve_figure(in, 0) + curve_figure(in, 1) + path_views(in) +
         view_3d(in) + bar_charts(in);
}
}  // namespace

FigureOutcome write_figures(const Scene& scene, const ProtocolConfig& config,
                            const std::vector<AlgorithmSummary>& summaries,
                            const ProtocolResult& result, const std::string& dir) {
  ensure_output_dir(dir);
  const fs::path d(dir);
  std::string paths, crossings;
  path_data(scene, config, result, paths, crossings);
  write_file_atomic((d / "curves.dat").string(), curves_dat(summaries));
  write_file_atomic((d / "paths.dat").string(), paths);
  write_file_atomic((d / "crossings.dat").string(), crossings);
  write_file_atomic((d / "bars.dat").string(), bars_dat(summaries));
  write_file_atomic((d / "figures.gp").string(), script(scene, config, summaries, result));

  return run_gnuplot(dir, "figures.gp", {"fv_run1", "afv", "paths_2d", "paths_3d", "ami",
                                         "failures", "running_time"});
}

}  // namespace swarmsim
