// Page assembly of report.html and replay.html: tables, verdicts, SVG strip plots, replays.
#include "occnav/report/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "occnav/core/format.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/render/renderer.hpp"

namespace occnav {

namespace report_assets {
extern const char* const kReplayJs;
extern const char* const kReportCss;
}  // namespace report_assets

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// JSON inside <script>: "</" must not end the element.
std::string script_json(const json& j) {
  std::string s = j.dump();
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') out += "<\\";
    else out += s[i];
  }
  return out;
}

// The report sentences' Markdown (**bold**, `code`) as HTML.
std::string md_inline(const std::string& text) {
  const std::string t = html_escape(text);
  std::string out;
  bool bold = false, code = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!code && t.compare(i, 2, "**") == 0) {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else if (t[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else {
      out += t[i];
    }
  }
  if (bold) out += "</strong>";
  if (code) out += "</code>";
  return out;
}

// "**Supported**" → a class for colouring the claim.
std::string verdict_class(const std::string& s) {
  if (s.find("**Not supported") != std::string::npos || s.find("**not supported") != std::string::npos) return "verdict-no";
  if (s.find("**Supported") != std::string::npos || s.find("**supported") != std::string::npos) return "verdict-yes";
  return "verdict-mid";
}

std::string page_head(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
         "style-src 'unsafe-inline'; script-src 'unsafe-inline'; media-src 'self'\">"
         "<title>" + html_escape(title) + "</title><style>" + report_assets::kReportCss + "</style></head>\n<body>\n"
         "<div id=\"js-errors\"></div>\n";
}
std::string page_tail() { return std::string("<script>") + report_assets::kReplayJs + "</script>\n</body></html>\n"; }

// Head and tail of a page whose viewer lives in files under `prefix` (replay_page_linked).
std::string linked_page_head(const std::string& title, const std::string& prefix) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
         "style-src 'self' 'unsafe-inline'; script-src 'self'; media-src 'self'\">"
         "<title>" + html_escape(title) + "</title><link rel=\"stylesheet\" href=\"" + html_escape(prefix) +
         "report.css\"></head>\n<body>\n<div id=\"js-errors\"></div>\n";
}

// A cell of our table: the mean with its 95% interval (or the plain value for one episode).
std::string metric_cell(const Interval& iv, const std::string& metric, std::size_t episodes) {
  std::string s = "<td class=\"num\" data-metric=\"" + metric + "\" data-value=\"" + format_general(iv.estimate, 17) + "\"";
  if (episodes > 1) s += " data-lo=\"" + format_general(iv.lo, 17) + "\" data-hi=\"" + format_general(iv.hi, 17) + "\"";
  s += ">" + format_fixed(iv.estimate, 2);
  if (episodes > 1)
    s += " ± " + format_fixed(0.5 * (iv.hi - iv.lo), 2) + "<br><span class=\"iv\">[" + format_fixed(iv.lo, 2) + ", " +
         format_fixed(iv.hi, 2) + "]</span>";
  return s + "</td>";
}
std::string collision_cell(const TableRow& r) {
  std::string s = "<td class=\"num\" data-metric=\"collisions\" data-value=\"" + std::to_string(r.collisions) + "\">";
  if (r.episodes == 1) return s + (r.collisions ? "YES" : "NO") + "</td>";
  return s + std::to_string(r.collisions) + "/" + std::to_string(r.episodes) + " (" + format_fixed(100 * r.collision.estimate, 0) +
         "%)<br><span class=\"iv\">[" + format_fixed(100 * r.collision.lo, 0) + "%, " + format_fixed(100 * r.collision.hi, 0) +
         "%]</span></td>";
}
std::string paper_cell(const PaperRow* p, double PaperRow::*field) {
  return p ? "<td class=\"num paper\">" + format_fixed(p->*field, 2) + "</td>" : "<td class=\"paper\"></td>";
}

// Our table with the paper's value beside each of our cells.
std::string section_table(const ReportSection& sec) {
  const bool t1 = sec.layout == TableLayout::kComparison;
  std::string h = "<table class=\"ours\" data-part=\"" + sec.part + "\" data-family=\"" + html_escape(sec.family) + "\">\n<tr><th>" +
                  std::string(t1 ? "Algorithm" : "T<sub>c</sub> (s)") + "</th>";
  if (t1) h += "<th>Collision</th><th>paper</th>";
  h += "<th>Max Lat. Vel. Variance (m/s)</th><th>paper</th><th>Peak Lat. Acc. (m/s²)</th><th>paper</th>"
       "<th>Avg. Solving Time (ms)</th><th>paper</th><th>Episodes</th></tr>\n";
  for (const TableRow& r : sec.table.rows) {
    const PaperRow* p = nullptr;
    for (const PaperRow& pr : paper_rows(sec.layout)) {
      if (t1 && r.variant.empty() && pr.planner == r.planner) p = &pr;
      if (!t1 && std::abs(std::atof(pr.algorithm.c_str()) - r.t_c) < 1e-9) p = &pr;
    }
    const std::string key = t1 ? r.planner + (r.variant.empty() ? "" : "[" + r.variant + "]") : format_general(r.t_c, 6);
    h += "<tr class=\"ours\" data-row=\"" + html_escape(key) + "\"><td>" + md_inline(t1 ? r.algorithm : format_general(r.t_c, 6)) + "</td>";
    if (t1) h += collision_cell(r) + (p ? "<td class=\"paper\">" + p->collision + "</td>" : "<td class=\"paper\"></td>");
    h += metric_cell(r.lat_vel_range, "lat_vel_range", r.episodes) + paper_cell(p, &PaperRow::lat_vel_range);
    h += metric_cell(r.peak_lat_acc, "peak_lat_acc", r.episodes) + paper_cell(p, &PaperRow::peak_lat_acc);
    h += metric_cell(r.solve_ms_mean, "solve_ms_mean", r.episodes) + paper_cell(p, &PaperRow::solve_ms);
    h += "<td class=\"num\" data-metric=\"episodes\" data-value=\"" + std::to_string(r.episodes) + "\">" +
         std::to_string(r.episodes) + (r.failed ? " (" + std::to_string(r.failed) + " failed)" : "") + "</td></tr>\n";
  }
  return h + "</table>\n";
}

// A strip plot of one metric across the episodes of a section: one column per table row (planner
// or grid point), a dot per episode (deterministic jitter), the mean as a bar, its 95% interval.
std::string strip_plot(const ReportSection& sec, const std::string& metric, const std::string& label) {
  std::vector<std::pair<std::string, std::vector<double>>> cols;
  for (const EpisodeRow& r : sec.rows) {
    if (r.status != "ok") continue;
    const std::string key = group_key(r);
    auto it = std::find_if(cols.begin(), cols.end(), [&](auto& c) { return c.first == key; });
    if (it == cols.end()) it = cols.insert(cols.end(), {key, {}});
    const double v = r.metric(metric);
    if (std::isfinite(v)) it->second.push_back(v);
  }
  if (cols.empty()) return "";
  double lo = 0.0, hi = 0.0;
  for (auto& c : cols)
    for (double v : c.second) hi = std::max(hi, v), lo = std::min(lo, v);
  if (hi <= lo) hi = lo + 1.0;
  hi += 0.05 * (hi - lo);
  const double W = 380, H = 250, X0 = 48, X1 = W - 8, Y0 = 14, Y1 = H - 62;
  const double cw = (X1 - X0) / cols.size();
  const auto Y = [&](double v) { return Y1 - (v - lo) / (hi - lo) * (Y1 - Y0); };
  std::ostringstream s;
  s << "<figure><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << ' ' << H << "\" data-metric=\"" << metric << "\" font-family=\"sans-serif\" font-size=\"10\">";
  s << "<rect x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H << "\" fill=\"#fff\"/>";
  // A 1, 2 or 5 × 10^k tick giving at most six labels.
  double tick = std::pow(10.0, std::floor(std::log10((hi - lo) / 6.0)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if ((hi - lo) / (m * tick) <= 6.0) {
      tick *= m;
      break;
    }
  for (double v = std::ceil(lo / tick) * tick; v <= hi; v += tick)
    s << "<line x1=\"" << X0 << "\" x2=\"" << X1 << "\" y1=\"" << Y(v) << "\" y2=\"" << Y(v)
      << "\" stroke=\"#e4e4e4\"/><text x=\"" << X0 - 4 << "\" y=\"" << Y(v) + 3 << "\" text-anchor=\"end\">"
      << format_fixed(v, tick < 1 ? 1 : 0) << "</text>";
  for (std::size_t i = 0; i < cols.size(); ++i) {
    const auto& [key, vals] = cols[i];
    const double cx = X0 + cw * (i + 0.5);
    const Rgba col = palette::branch_color(static_cast<int>(i));
    char colour[32];
    std::snprintf(colour, sizeof colour, "rgb(%d,%d,%d)", col.r, col.g, col.b);
    for (std::size_t k = 0; k < vals.size(); ++k) {
      const double jitter = (std::fmod(k * 0.6180339887, 1.0) - 0.5) * 0.55 * cw;  // golden-ratio spread
      s << "<circle cx=\"" << cx + jitter << "\" cy=\"" << Y(vals[k]) << "\" r=\"2.4\" fill=\"" << colour
        << "\" fill-opacity=\"0.55\"><title>" << html_escape(key) << ": " << format_fixed(vals[k], 3) << "</title></circle>";
    }
    if (!vals.empty()) {
      const Interval iv = vals.size() >= 2 ? mean_interval(vals) : Interval{vals[0], vals[0], vals[0], 1};
      s << "<line x1=\"" << cx << "\" x2=\"" << cx << "\" y1=\"" << Y(iv.lo) << "\" y2=\"" << Y(iv.hi)
        << "\" stroke=\"#111\" stroke-width=\"1.5\"/><line x1=\"" << cx - 0.32 * cw << "\" x2=\"" << cx + 0.32 * cw
        << "\" y1=\"" << Y(iv.estimate) << "\" y2=\"" << Y(iv.estimate) << "\" stroke=\"#111\" stroke-width=\"2.2\""
        << " data-mean=\"" << format_general(iv.estimate, 17) << "\"/>";
    }
    std::string shown = key;  // "cmpc[consensus_steps=8]" → "cmpc N_c=8", to fit under its column
    if (const auto p = shown.find("[consensus_steps="); p != std::string::npos)
      shown = shown.substr(0, p) + " N_c=" + shown.substr(p + 17, shown.size() - p - 18);
    s << "<text transform=\"translate(" << cx + 3 << ',' << Y1 + 8 << ") rotate(35)\">" << html_escape(shown) << "</text>";
  }
  s << "<line x1=\"" << X0 << "\" x2=\"" << X0 << "\" y1=\"" << Y0 << "\" y2=\"" << Y1 << "\" stroke=\"#333\"/>";
  s << "<line x1=\"" << X0 << "\" x2=\"" << X1 << "\" y1=\"" << Y1 << "\" y2=\"" << Y1 << "\" stroke=\"#333\"/>";
  s << "</svg><figcaption>" << html_escape(label) << " per episode (dots), mean (bar) and 95% interval (line)</figcaption></figure>";
  return s.str();
}

// The replay's element; its data inline (a JSON script element) or, with `linked`, from
// replay-data.js beside the page.
std::string replay_block(const ReplayEpisode& e, bool first, bool linked = false) {
  std::string h = "<div class=\"replay" + std::string(first ? " shot-keep" : "") + "\">\n";
  h += "<canvas class=\"scene\" width=\"960\" height=\"540\"></canvas>\n";
  h += "<div class=\"controls\"><button class=\"back\" title=\"previous step\">&#x25C0;&#x25C0;</button>"
       "<button class=\"play\">&#x25B6; play</button><button class=\"fwd\" title=\"next step\">&#x25B6;&#x25B6;</button>"
       "<input class=\"scrub\" type=\"range\" min=\"0\" max=\"0\" step=\"1\" value=\"0\">"
       "<select class=\"rate\"><option value=\"0.25\">0.25×</option><option value=\"0.5\">0.5×</option>"
       "<option value=\"1\">1×</option><option value=\"2\">2×</option><option value=\"4\">4×</option></select></div>\n";
  h += "<div class=\"time\"></div>\n";
  h += "<div class=\"legend\"><span><i style=\"background:rgb(245,151,35)\"></i>robot</span>"
       "<span><i style=\"background:rgb(85,85,85)\"></i>visible obstacle</span>"
       "<span><i style=\"background:rgb(205,205,205)\"></i>hidden obstacle</span>"
       "<span><i style=\"background:rgba(110,120,150,0.35)\"></i>occluded region</span>"
       "<span><i style=\"background:rgba(214,39,40,0.2);border-radius:6px\"></i>risk regions (branch colour)</span>"
       "<span><i style=\"background:rgb(31,119,180);height:3px\"></i><i style=\"background:rgb(214,39,40);height:3px\"></i>"
       "<i style=\"background:rgb(255,127,14);height:3px\"></i>branches</span>"
       "<span><i style=\"background:rgb(34,160,44);height:4px\"></i>consensus segment</span>"
       "<span><i style=\"border-style:dashed;height:0\"></i>guidance path</span>"
       "<span><i style=\"background:rgb(25,25,25);height:2px\"></i>driven path</span></div>\n";
  h += "<canvas class=\"plot\" width=\"960\" height=\"200\"></canvas>\n";
  h += "<pre class=\"replay-state\"></pre>\n";
  if (linked) h += "<script src=\"replay-data.js\"></script>\n";
  else h += "<script type=\"application/json\" class=\"occnav-replay-data\">" + script_json(replay_data(e)) + "</script>\n";
  return h + "</div>\n";
}

std::string metrics_table(const json& result) {
  std::string h = "<table class=\"metrics\"><tr><th>metric</th><th>value</th></tr>\n";
  const json metrics = result.is_object() ? result.value("metrics", json::object()) : json::object();
  for (const auto& [k, v] : metrics.items())
    h += "<tr><td>" + html_escape(k) + "</td><td class=\"num\" data-metric=\"" + html_escape(k) + "\">" +
         html_escape(v.is_number_float() ? format_general(v.get<double>(), 4) : v.dump()) + "</td></tr>\n";
  return h + "</table>\n";
}

std::string read_binary(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string base64(const std::string& data) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(data[i]) << 16) | (static_cast<unsigned char>(data[i + 1]) << 8) |
                       static_cast<unsigned char>(data[i + 2]);
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == data.size()) {
    const unsigned v = static_cast<unsigned char>(data[i]) << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == data.size()) {
    const unsigned v = (static_cast<unsigned char>(data[i]) << 16) | (static_cast<unsigned char>(data[i + 1]) << 8);
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string replay_page(const ReplayEpisode& e) {
  std::string h = page_head("occnav replay: " + e.title);
  h += "<h1>" + html_escape(e.title) + "</h1>\n<p class=\"meta\">status " + html_escape(e.result.is_object() ? e.result.value("status", std::string("?")) : "?") +
       "; play, pause, step or drag the slider; click the plot to jump. URL options: <code>#t=10</code>, "
       "<code>#play</code>, <code>#view=X,Y,WIDTH</code>.</p>\n";
  h += replay_block(e, true);
  h += metrics_table(e.result);
  return h + page_tail();
}

std::string replay_page_linked(const ReplayEpisode& e, const std::string& prefix) {
  std::string h = linked_page_head("occnav replay: " + e.title, prefix);
  h += "<h1>" + html_escape(e.title) + "</h1>\n<p class=\"meta\">status " + html_escape(e.result.is_object() ? e.result.value("status", std::string("?")) : "?") +
       "; play, pause, step or drag the slider; click the plot to jump. URL options: <code>#t=10</code>, "
       "<code>#play</code>, <code>#view=X,Y,WIDTH</code>.</p>\n";
  h += replay_block(e, true, true);
  h += metrics_table(e.result);
  return h + "<script src=\"" + html_escape(prefix) + "replay.js\"></script>\n</body></html>\n";
}

std::string replay_data_script(const ReplayEpisode& e) {
  // The data element the viewer reads: the script element that loaded this file.
  return "(function (s) { s.occnavReplayData = " + script_json(replay_data(e)) + "; })(document.currentScript);\n";
}

void write_viewer_files(const std::string& dir) {
  write_file_atomic((fs::path(dir) / "replay.js").string(), report_assets::kReplayJs);
  write_file_atomic((fs::path(dir) / "report.css").string(), report_assets::kReportCss);
}

std::string report_page(const ReportInput& in) {
  std::string h = page_head(in.title);
  h += "<h1>" + html_escape(in.title) + "</h1>\n<p class=\"meta\">" + md_inline(in.header) + "</p>\n";
  h += "<p>Contents: <a href=\"#table1\">Table I</a> · <a href=\"#table2\">Table II</a> · <a href=\"#claims\">claims</a> · "
       "<a href=\"#fig3\">Fig. 3 replay</a> · <a href=\"#fig4\">Fig. 4</a> · <a href=\"#dist\">distributions</a> · "
       "<a href=\"#notable\">notable episodes</a></p>\n";
  for (int part = 0; part < 2; ++part) {
    const auto& secs = part == 0 ? in.table1 : in.table2;
    h += part == 0 ? "<h2 id=\"table1\">Table I — comparison of approaches</h2>\n"
                   : "<h2 id=\"table2\">Table II — consensus segment length</h2>\n";
    if (secs.empty()) h += "<p>Not run.</p>\n";
    for (const ReportSection& sec : secs) {
      h += "<h3>Ours on " + md_inline(sec.scope) + ", the paper's numbers beside them</h3>\n" + section_table(sec);
      h += "<p class=\"meta\">" + md_inline(sec.goal_reached) +
           " Means ± half-width of the 95% Student-t interval [bounds]; collisions as episodes with a collision / "
           "episodes (rate, Wilson 95% interval). The paper's numbers come from its single Gazebo scenario.</p>\n";
      if (!sec.encounters.empty()) h += "<p class=\"meta\">" + md_inline(sec.encounters) + "</p>\n";
      if (!sec.collision_causes.empty()) h += "<p class=\"meta\">" + md_inline(sec.collision_causes) + "</p>\n";
    }
  }
  h += "<h2 id=\"claims\">The paper's claims, checked against our run</h2>\n";
  for (const FamilyClaims& fc : claims_by_family(in.table1, in.table2)) {
    h += "<h3>On " + md_inline(fc.scope) + "</h3>\n<ul class=\"claims\">\n";
    for (const auto& s : fc.claims.sentences) h += "<li class=\"" + verdict_class(s) + "\">" + md_inline(s) + "</li>\n";
    h += "</ul>\n";
  }
  h += "<h2 id=\"fig3\">Fig. 3 — replay</h2>\n";
  if (in.fig3) {
    h += "<p>" + html_escape(in.fig3->title) + ": the paper's Fig. 3 moments are t = 8, 10, 13, 17 s (links: " +
         "<a href=\"#t=8\">8</a>, <a href=\"#t=10\">10</a>, <a href=\"#t=13\">13</a>, <a href=\"#t=17\">17</a>)." + (in.fig3_video.empty() ? "" : " Video: <a href=\"" + html_escape(in.fig3_video) + "\">" +
                                                              html_escape(in.fig3_video) + "</a>.") + "</p>\n";
    h += replay_block(*in.fig3, true);
  } else {
    h += "<p>Not available (the Fig. 3 episode was not recorded).</p>\n";
  }
  h += "<h2 id=\"fig4\">Fig. 4 — velocity profiles</h2>\n";
  if (!in.fig4_png.empty() && fs::exists(in.fig4_png))
    h += "<img class=\"fig\" alt=\"Fig. 4: longitudinal and lateral velocity\" src=\"data:image/png;base64," +
         base64(read_binary(in.fig4_png)) + "\">\n";
  else
    h += "<p>Not available (gnuplot missing when the figures were made).</p>\n";
  h += "<h2 id=\"dist\">Distributions across scenes</h2>\n";
  for (const auto* secs : {&in.table1, &in.table2})
    for (const ReportSection& sec : *secs) {
      if (sec.rows.size() < 2 * sec.table.rows.size()) continue;  // one episode per row: nothing to distribute
      h += "<h3>" + std::string(sec.part == "table1" ? "Table I" : "Table II") + " planners on " + md_inline(sec.scope) +
           "</h3>\n<div class=\"dist\">" + strip_plot(sec, "lat_vel_range", "lat_vel_range (m/s)") +
           strip_plot(sec, "peak_lat_acc", "peak_lat_acc (m/s²)") + strip_plot(sec, "solve_ms_mean", "solve_ms_mean (ms)") +
           "</div>\n";
    }
  h += "<h2 id=\"notable\">Notable episodes</h2>\n";
  if (in.notable.empty()) {
    h += "<p>None kept (no collision, stall, failure or fallback; or the sweep kept no steps).</p>\n";
  } else {
    h += "<p>Failed episodes, collisions, stalls and fallbacks (the first of each kind per planner) and each planner's worst "
         "peak lateral acceleration, re-run with their steps recorded.</p>\n<table class=\"notable\"><tr><th>planner</th>"
         "<th>family</th><th>seed</th><th>why</th><th>replay</th><th>same metrics as the sweep</th></tr>\n";
    for (const NotableEpisode& n : in.notable) {
      std::string why;
      for (const auto& r : n.reasons) why += (why.empty() ? "" : ", ") + r;
      h += "<tr><td>" + html_escape(n.group) + "</td><td>" + html_escape(n.family) + "</td><td class=\"num\">" +
           std::to_string(n.seed) + "</td><td>" + html_escape(why) + "</td><td><a class=\"ep\" href=\"" +
           html_escape(n.dir + "/replay.html") + "\">" + html_escape(n.case_id) + "</a></td><td>" +
           (n.metrics_match ? "yes" : "<strong>no</strong>") + "</td></tr>\n";
    }
    h += "</table>\n";
  }
  return h + page_tail();
}

}  // namespace occnav
