// Fig. 4 through gnuplot and episode videos through ffmpeg, both started without a shell.
#include "occnav/render/figures.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "occnav/render/snapshot.hpp"
#include "process.hpp"

namespace occnav {

namespace {

// A gnuplot single-quoted string: quotes are doubled, nothing else is special.
std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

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
                                 const std::vector<std::string>& data_files,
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
      s << (i ? ", \\\n     " : "") << gp_quote(data_files[i]) << " using 1:" << column << " with lines lw 2.2 lc rgb '"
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
        scenario.obstacles[e.obstacle].motion)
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
  render_detail::TempDir tmp("fig");
  std::vector<std::string> data_files;
  double t_max = 0.0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string path = tmp.path() + "/series" + std::to_string(i) + ".dat";
    std::ofstream out(path);
    out.precision(9);
    for (const TraceRow& r : series[i].trace) {
      out << r.t << ' ' << r.v_lon << ' ' << r.v_lat << '\n';
      t_max = std::max(t_max, r.t);
    }
    if (!out) throw InputError("cannot write temporary data file '" + path + "'");
    data_files.push_back(path);
  }
  if (t_max <= 0.0) t_max = 1.0;

  std::string script;
  if (!o.png_path.empty()) {
    char term[160];
    std::snprintf(term, sizeof term, "set terminal pngcairo size %d,%d enhanced font 'DejaVu Sans,%d' linewidth 1",
                  o.width_px, o.height_px, std::max(8, o.height_px / 55));
    script += velocity_plot_script(term, o.png_path, data_files, series, event_times, o, t_max);
  }
  if (!vector_terminal.empty())
    script += velocity_plot_script(vector_terminal, o.vector_path, data_files, series, event_times, o, t_max);
  const std::string script_path = tmp.path() + "/fig4.gp";
  std::ofstream(script_path) << script;

  const render_detail::ProcessResult r = render_detail::run_program({"gnuplot", script_path});
  if (r.exit_code != 0) throw InputError("gnuplot failed (exit " + std::to_string(r.exit_code) + "): " + r.output);
}

}  // namespace occnav
