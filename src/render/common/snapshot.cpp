#include "occnav/render/snapshot.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace occnav {

int step_index_at(const EpisodeRecord& record, double t) {
  if (record.steps.empty()) return -1;
  // Steps are in time order: the last one at or before t (a small tolerance for 8 vs 7.9999).
  const auto it = std::upper_bound(record.steps.begin(), record.steps.end(), t + 1e-6,
                                   [](double time, const RecordedStep& s) { return time < s.t; });
  return it == record.steps.begin() ? 0 : static_cast<int>(it - record.steps.begin()) - 1;
}

std::vector<Vec2> driven_path_until(const EpisodeRecord& record, int index) {
  std::vector<Vec2> path;
  if (index < 0 || index >= static_cast<int>(record.steps.size())) return path;
  const double t = record.steps[index].t;
  if (!record.trace.empty() && record.trace.back().t >= t - 1e-6) {
    for (const TraceRow& row : record.trace) {
      if (row.t > t + 1e-6) break;
      path.push_back(row.pose.p);
    }
  } else {
    for (int i = 0; i <= index; ++i) path.push_back(record.steps[i].pose.p);
  }
  // End exactly at the robot drawn.
  if (path.empty() || path.back() != record.steps[index].pose.p) path.push_back(record.steps[index].pose.p);
  return path;
}

std::vector<SnapshotMoment> event_snapshot_times(const Scenario& scenario, const EpisodeRecord& record) {
  std::vector<SnapshotMoment> out;
  const auto name = [&](int i) {
    return i >= 0 && i < static_cast<int>(scenario.obstacles.size()) ? scenario.obstacles[i].name
                                                                     : "obstacle " + std::to_string(i);
  };
  bool collision = false;
  for (const EpisodeEvent& e : record.events) {
    const bool mover = e.obstacle >= 0 && e.obstacle < static_cast<int>(scenario.obstacles.size()) &&
                       scenario.obstacles[e.obstacle].is_mover();
    if (e.kind == EventKind::kFirstSeen && mover) out.push_back({e.t, "first sight of hidden mover " + name(e.obstacle)});
    if (e.kind == EventKind::kCollision && !collision) {
      out.push_back({e.t, "collision with " + name(e.obstacle)});
      collision = true;
    }
    if (e.kind == EventKind::kClosestApproach) out.push_back({e.t, "closest approach to " + name(e.obstacle)});
  }
  std::stable_sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.t < b.t; });
  return out;
}

void render_step_png(Renderer& renderer, const Scenario& scenario, const EpisodeRecord& record, int index,
                     const RenderOptions& options, const std::string& path) {
  OCCNAV_DEMAND(index >= 0 && index < static_cast<int>(record.steps.size()));
  const std::vector<Vec2> driven = driven_path_until(record, index);
  const SnapshotScene scene{scenario, record.steps[index], driven};
  write_png(path, renderer.render(scene, options));
}

std::vector<SnapshotFile> render_snapshots(const Scenario& scenario, const EpisodeRecord& record,
                                           const SnapshotOptions& options) {
  auto renderer = make_renderer();
  if (!renderer->available()) throw RenderUnavailable(renderer->description());
  if (record.steps.empty())
    throw InputError("no recorded steps to render (run the episode with step recording, or give a steps.json)");

  // Requested moments, merged per step drawn.
  std::map<int, std::string> wanted;
  const auto want = [&](double t, const std::string& reason) {
    std::string& r = wanted[step_index_at(record, t)];
    r += (r.empty() ? "" : "; ") + reason;
  };
  for (double t : options.times) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "t=%g", t);
    want(t, buf);
  }
  if (options.events)
    for (const SnapshotMoment& m : event_snapshot_times(scenario, record)) want(m.t, m.reason);

  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec) throw InputError("cannot create folder '" + options.out_dir + "': " + ec.message());
  std::vector<SnapshotFile> files;
  for (const auto& [index, reason] : wanted) {
    const double t = record.steps[index].t;
    char name[64];
    std::snprintf(name, sizeof name, "_t%06.2f.png", t);
    const std::string path = (std::filesystem::path(options.out_dir) / (options.prefix + name)).string();
    render_step_png(*renderer, scenario, record, index, options.render, path);
    files.push_back({t, path, reason});
  }
  return files;
}

std::vector<double> parse_time_list(const std::string& text) {
  std::vector<double> times;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    std::string item = text.substr(start, end - start);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    double t = 0.0;
    const auto [p, ec] = std::from_chars(item.data(), item.data() + item.size(), t);
    if (item.empty() || ec != std::errc() || p != item.data() + item.size() || !std::isfinite(t) || t < 0.0)
      throw InputError("bad time '" + item + "' in '" + text + "': expected comma-separated seconds ≥ 0, e.g. 8,10,13,17");
    times.push_back(t);
    start = end + 1;
  }
  return times;
}

void parse_image_size(const std::string& text, int& width, int& height) {
  const std::size_t x = text.find_first_of("xX");
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    const auto r1 = std::from_chars(text.data(), text.data() + x, w);
    const auto r2 = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
    ok = r1.ec == std::errc() && r1.ptr == text.data() + x && r2.ec == std::errc() &&
         r2.ptr == text.data() + text.size();
  }
  if (!ok || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw InputError("bad image size '" + text + "': expected WIDTHxHEIGHT in pixels, 16..8192, e.g. 1024x1024");
  width = w;
  height = h;
}

}  // namespace occnav
