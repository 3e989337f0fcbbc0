// Fig. 4 through gnuplot and episode videos through ffmpeg, both started without a shell.
#include "occnav/render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "occnav/episode/result_io.hpp"
#include "occnav/render/snapshot.hpp"
#include "occnav/core/process.hpp"
#include "occnav/core/temp_dir.hpp"

namespace occnav {

namespace {

// A gnuplot single-quoted string. Inside single quotes gnuplot substitutes nothing (no backquote
// commands, no macros, no escapes) and only the quote itself is special (doubled); a line break
// would end the command, so every control character becomes a space. Text from input files
// (legend labels) therefore stays text. Labels are capped at 200 bytes.
std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (std::size_t i = 0; i < s.size() && i < 200; ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c == '\'') out += "''";
    else if (c < 0x20 || c == 0x7f) out += ' ';
    else out += static_cast<char>(c);
  }
  return out + "'";
}

// The fixed names gnuplot and ffmpeg see: they run inside a fresh temporary folder and read and
// write only these, so no path given on the command line or found in a file reaches their input.
constexpr const char* kScriptName = "fig4.gp";
constexpr const char* kRasterName = "fig4-out.png";
std::string series_name(std::size_t i) { return "series" + std::to_string(i) + ".dat"; }

std::string hex(Rgba c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// The two panels (longitudinal over lateral) for one terminal.
std::string velocity_plot_script(const std::string& terminal, const std::string& output,
                                 const std::vector<VelocitySeries>& series, const std::vector<double>& events,
                                 const VelocityFigureOptions& o, double t_max) {
  std::ostringstream s;
  s << terminal << "\n";
  s << "set output " << gp_quote(output) << "\n";
  s << "set encoding utf8\n";
  s << "set multiplot layout 2,1";
  if (!o.title.empty()) s << " title " << gp_quote(o.title) << " noenhanced";
  s << "\n";
  s << "set grid xtics ytics lc rgb '#dddddd' lw 1 dt 1\n";
  s << "set border lw 1.2\n";
  s << "set xrange [0:" << t_max << "]\n";
  s << "set key top right reverse Left opaque box lc rgb '#bbbbbb' samplen 2.5 spacing 1.1\n";
  s << "set offsets 0, 0, graph 0.08, graph 0.08\n";
  s << "set lmargin 12\nset rmargin 3\n";
  // Event markers: a dashed vertical line each; the first one labelled.
  int n = 0;
  for (double t : events) {
    s << "set arrow " << ++n << " from " << t << ", graph 0 to " << t
      << ", graph 1 nohead dt (6,4) lw 1.3 lc rgb '#7f7f7f' back\n";
  }
  if (!events.empty())
    s << "set label 1 " << gp_quote(o.event_label) << " at " << events.front() << ", graph 0.08 offset 0.6,0 left"
      << " tc rgb '#555555' noenhanced\n";
  const auto plot = [&](int column) {
    s << "plot ";
    for (std::size_t i = 0; i < series.size(); ++i) {
      s << (i ? ", \\\n     " : "") << gp_quote(series_name(i)) << " using 1:" << column << " with lines lw 2.2 lc rgb '"
        << hex(palette::branch_color(static_cast<int>(i))) << "' title " << gp_quote(series[i].label) << " noenhanced";
    }
    s << "\n";
  };
  s << "set ylabel 'longitudinal velocity (m/s)'\nunset xlabel\nset format x ''\n";
  plot(2);
  s << "unset label 1\nset key off\n";
  s << "set ylabel 'lateral velocity (m/s)'\nset xlabel 'time (s)'\nset format x '%g'\n";
  plot(3);
  s << "unset multiplot\nset output\n";
  return s.str();
}

}  // namespace

std::vector<double> hidden_mover_appearances(const Scenario& scenario, const EpisodeRecord& record) {
  std::vector<double> times;
  for (const EpisodeEvent& e : record.events)
    if (e.kind == EventKind::kFirstSeen && e.obstacle >= 0 && e.obstacle < static_cast<int>(scenario.obstacles.size()) &&
        scenario.obstacles[e.obstacle].is_mover())
      times.push_back(e.t);
  std::sort(times.begin(), times.end());
  return times;
}

void write_velocity_figure(const std::vector<VelocitySeries>& series, const std::vector<double>& event_times,
                           const VelocityFigureOptions& o) {
  if (o.png_path.empty() && o.vector_path.empty())
    throw InputError("velocity figure: give a PNG path, a vector (SVG/PDF) path, or both");
  if (series.empty()) throw InputError("velocity figure: no series to plot");
  std::string vector_terminal;
  if (!o.vector_path.empty()) {
    const std::string ext = lower_extension(o.vector_path);
    const double w_in = o.width_px / 200.0, h_in = o.height_px / 200.0;  // 6 × 4 in for 1200 × 800
    char buf[160];
    if (ext == ".svg") {
      std::snprintf(buf, sizeof buf, "set terminal svg size %d,%d dynamic enhanced font 'DejaVu Sans,13' linewidth 1",
                    o.width_px * 3 / 4, o.height_px * 3 / 4);
    } else if (ext == ".pdf") {
      std::snprintf(buf, sizeof buf, "set terminal pdfcairo size %.2fin,%.2fin enhanced font 'DejaVu Sans,10' linewidth 0.8",
                    w_in, h_in);
    } else {
      throw InputError("velocity figure: vector output '" + o.vector_path + "' must end in .svg or .pdf");
    }
    vector_terminal = buf;
  }
  if (!program_on_path("gnuplot"))
    throw RenderUnavailable("figures unavailable: gnuplot is not on PATH (Debian: apt-get install gnuplot-nox)");

  // Data: one file per series, columns t, v_lon, v_lat.
  TempDir tmp("fig");
  double t_max = 0.0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string path = tmp.path() + "/" + series_name(i);
    std::ofstream out(path);
    out.precision(9);
    for (const TraceRow& r : series[i].trace) {
      // Only finite numbers reach gnuplot (a non-finite value would be read as a word).
      if (!std::isfinite(r.t) || !std::isfinite(r.v_lon) || !std::isfinite(r.v_lat)) continue;
      out << r.t << ' ' << r.v_lon << ' ' << r.v_lat << '\n';
      t_max = std::max(t_max, r.t);
    }
    if (!out) throw InputError("cannot write temporary data file '" + path + "'");
  }
  if (!(t_max > 0.0) || !std::isfinite(t_max)) t_max = 1.0;

  std::vector<double> finite_events;
  for (double t : event_times)
    if (std::isfinite(t)) finite_events.push_back(t);
  std::string script;
  if (!o.png_path.empty()) {
    char term[160];
    std::snprintf(term, sizeof term, "set terminal pngcairo size %d,%d enhanced font 'DejaVu Sans,%d' linewidth 1",
                  o.width_px, o.height_px, std::max(8, o.height_px / 55));
    script += velocity_plot_script(term, kRasterName, series, finite_events, o, t_max);
  }
  const std::string vector_name = "fig4-out" + (o.vector_path.empty() ? std::string() : lower_extension(o.vector_path));
  if (!vector_terminal.empty())
    script += velocity_plot_script(vector_terminal, vector_name, series, finite_events, o, t_max);
  std::ofstream(tmp.path() + "/" + kScriptName) << script;

  SpawnOptions spawn;
  spawn.cwd = tmp.path();  // the script names its outputs relative to the folder
  const ProcessResult r = run_process({"gnuplot", kScriptName}, spawn);
  if (r.exit_code != 0)
    throw InputError("gnuplot failed (exit " + std::to_string(r.exit_code) + "): " +
                     (r.started ? output_tail(r.out) : r.error));
  // Both outputs exist complete before either replaces anything.
  if (!o.png_path.empty()) install_file_atomic(tmp.path() + "/" + kRasterName, o.png_path);
  if (!o.vector_path.empty()) install_file_atomic(tmp.path() + "/" + vector_name, o.vector_path);
}

}  // namespace occnav
