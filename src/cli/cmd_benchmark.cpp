// `occnav benchmark [SCENARIO] [--planner A,B] [--repeat N] [--threads N] [--json FILE]`
// Times plan() of each planner on this machine, the way tests/bench/bench_planners does but
// without Google Benchmark: one episode of planner P records the Observation P is given before
// each plan() call; a fresh P then replays that sequence in order (warm starts evolve as in the
// episode), once untimed (warm-up) and N timed passes, reset() with the episode seed before each
// pass. Prints a Markdown table of plan() wall-time percentiles, the optimiser's median time,
// mean ADMM iterations and fallbacks, and the paper's 40.78 ms as a ratio of cmpc's median.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "output_staging.hpp"
#include "occnav/core/build_commit.hpp"
#include "occnav/core/error.hpp"
#include "occnav/episode/result_io.hpp"
#include "occnav/planners/registry.hpp"
#include "occnav/scenario/loader.hpp"

namespace occnav::cli {

namespace {

constexpr double kPaperCmpcMs = 40.78;  // the paper's reported CMPC computation time

struct BenchmarkOptions {
  std::string scenario;
  std::vector<std::string> planners;
  int repeat = 5;
  int threads = 0;  // 0: TBB's default; 1: branches solved serially
  std::string json;
  bool force = false;
};

struct PlannerTiming {
  std::string planner;
  int observations = 0;  // plan() calls in one episode pass
  int calls = 0;         // timed calls (repeat × observations)
  double p50 = 0, p90 = 0, p99 = 0, max = 0, mean = 0;  // plan() wall time, ms
  double solve_p50 = 0;  // optimiser time, ms
  double cpu_p50 = 0, cpu_p99 = 0;  // the calling thread's CPU time, ms
  double iterations_mean = 0;
  int fallbacks = 0;     // in one episode pass
  bool episode_collision = false;
  std::string episode_status;
};

// CPU time of the calling thread, ms (excludes time spent descheduled on a busy machine).
double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

double quantile_sorted(const std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())));
  return v[i];
}

std::string default_scenario() {
  if (std::filesystem::exists("scenarios/paper.yaml")) return "scenarios/paper.yaml";
  const std::string src = std::string(OCCNAV_SOURCE_DIR) + "/scenarios/paper.yaml";
  if (std::filesystem::exists(src)) return src;
  throw InputError("no SCENARIO given and scenarios/paper.yaml not found (give a scenario file)");
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  if (f >> a >> b >> c) return a + " " + b + " " + c;
  return "?";
}

PlannerTiming measure(const Scenario& scenario, const std::string& name, int repeat) {
  using Clock = std::chrono::steady_clock;
  PlannerTiming t;
  t.planner = name;

  // Record the planner's own observation sequence (outside any timing).
  std::vector<Observation> observations;
  EpisodeOptions eo;
  eo.planner = name;
  eo.on_observation = [&observations](const Observation& obs) { observations.push_back(obs); };
  const EpisodeResult episode = run_episode(scenario, eo);
  t.episode_collision = episode.metrics.collision;
  t.episode_status = episode.status;
  t.observations = static_cast<int>(observations.size());
  if (observations.empty()) return t;

  std::unique_ptr<Planner> planner = make_planner(name, scenario);
  // Warm-up pass (untimed); plans are deterministic, so it also counts one pass's fallbacks.
  planner->reset(episode.seed);
  for (const Observation& o : observations) {
    const Plan& p = planner->plan(o);
    if (p.telemetry.fallback || p.status == PlanStatus::kFallback) ++t.fallbacks;
  }

  std::vector<double> ms, solve, cpu;
  ms.reserve(observations.size() * static_cast<std::size_t>(repeat));
  solve.reserve(ms.capacity());
  cpu.reserve(ms.capacity());
  double its = 0.0;
  for (int r = 0; r < repeat; ++r) {
    planner->reset(episode.seed);
    for (const Observation& o : observations) {
      const double c0 = thread_cpu_ms();
      const auto t0 = Clock::now();
      const Plan& p = planner->plan(o);
      const auto t1 = Clock::now();
      const double c1 = thread_cpu_ms();
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      cpu.push_back(c1 - c0);
      solve.push_back(p.telemetry.solve_ms);
      its += p.telemetry.iterations;
    }
  }
  t.calls = static_cast<int>(ms.size());
  double sum = 0.0;
  for (double x : ms) sum += x;
  t.mean = sum / static_cast<double>(ms.size());
  std::sort(ms.begin(), ms.end());
  std::sort(solve.begin(), solve.end());
  std::sort(cpu.begin(), cpu.end());
  t.cpu_p50 = quantile_sorted(cpu, 0.50);
  t.cpu_p99 = quantile_sorted(cpu, 0.99);
  t.p50 = quantile_sorted(ms, 0.50);
  t.p90 = quantile_sorted(ms, 0.90);
  t.p99 = quantile_sorted(ms, 0.99);
  t.max = ms.back();
  t.solve_p50 = quantile_sorted(solve, 0.50);
  t.iterations_mean = its / static_cast<double>(ms.size());
  return t;
}

int run_benchmark(const BenchmarkOptions& o) {
  const std::string path = o.scenario.empty() ? default_scenario() : o.scenario;
  const Scenario scenario = load_scenario_file(path);
  std::vector<std::string> names = o.planners;
  if (names.empty())
    for (const auto& info : planner_registry()) names.push_back(info.name);
  for (const std::string& n : names) resolve_params(n, scenario);  // unknown name: InputError, before any run
  if (!o.json.empty()) {
    const std::filesystem::path parent = std::filesystem::path(o.json).parent_path();
    if (!parent.empty() && !std::filesystem::is_directory(parent))
      throw InputError("--json: folder '" + parent.string() + "' does not exist");
    if (std::filesystem::is_directory(o.json)) throw InputError("--json '" + o.json + "' is a folder; give a file name");
    check_replace(o.json, o.force, "--json");
    check_not_an_input(o.json, {o.scenario}, "--json");
  }

  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);
  const std::string load_before = load_average();
  std::vector<PlannerTiming> rows;
  for (const std::string& n : names) {
    std::cerr << "benchmark: " << n << " ...\n";
    rows.push_back(measure(scenario, n, o.repeat));
  }
  const std::string load_after = load_average();

  std::cout << "plan() wall time on " << path << " (" << o.repeat << " timed passes over each planner's own "
            << "recorded observations; build " << OCCNAV_BUILD_TYPE << ", " << std::thread::hardware_concurrency()
            << " hardware threads, " << (o.threads > 0 ? std::to_string(o.threads) : std::string("all"))
            << " used, load average " << load_before << " before, " << load_after << " after)\n\n";
  std::cout << "| planner | calls | plan p50 ms | plan p90 ms | plan p99 ms | plan max ms | solve p50 ms | "
               "iterations mean | fallbacks | cpu p50 ms | cpu p99 ms |\n";
  std::cout << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const PlannerTiming& t : rows)
    std::cout << "| " << t.planner << " | " << t.calls << " | " << fmt(t.p50, 4) << " | " << fmt(t.p90, 4) << " | "
              << fmt(t.p99, 4) << " | " << fmt(t.max, 4) << " | " << fmt(t.solve_p50, 4) << " | " << fmt(t.iterations_mean, 1)
              << " | " << t.fallbacks << " | " << fmt(t.cpu_p50, 4) << " | " << fmt(t.cpu_p99, 4) << " |\n";
  std::cout << "\nfallbacks: per episode pass; calls = passes × observations per episode. cpu: the calling "
               "thread's CPU time (excludes time descheduled on a busy machine; the whole call's work only with "
               "--threads 1).\n";
  for (const PlannerTiming& t : rows)
    if (t.planner == "cmpc" && t.p50 > 0.0)
      std::cout << "paper's CMPC time 40.78 ms / our cmpc median " << fmt(t.p50, 4) << " ms = "
                << fmt(kPaperCmpcMs / t.p50, 1) << "x\n";
  if (std::string(OCCNAV_BUILD_TYPE) != "Release")
    std::cout << "note: this binary is a " << OCCNAV_BUILD_TYPE
              << " build; configure with -DCMAKE_BUILD_TYPE=Release for representative times\n";

  if (!o.json.empty()) {
    nlohmann::json out;
    out["scenario"] = path;
    out["repeat"] = o.repeat;
    out["build_type"] = OCCNAV_BUILD_TYPE;
    out["git_commit"] = build_git_commit();
    out["hardware_threads"] = std::thread::hardware_concurrency();
    out["threads"] = o.threads;
    out["load_average_before"] = load_before;
    out["load_average_after"] = load_after;
    out["paper_cmpc_ms"] = kPaperCmpcMs;
    nlohmann::json list = nlohmann::json::array();
    for (const PlannerTiming& t : rows)
      list.push_back({{"planner", t.planner}, {"observations", t.observations}, {"calls", t.calls},
                      {"plan_ms_p50", t.p50}, {"plan_ms_p90", t.p90}, {"plan_ms_p99", t.p99},
                      {"plan_ms_max", t.max}, {"plan_ms_mean", t.mean}, {"solve_ms_p50", t.solve_p50},
                      {"cpu_ms_p50", t.cpu_p50}, {"cpu_ms_p99", t.cpu_p99},
                      {"iterations_mean", t.iterations_mean}, {"fallbacks", t.fallbacks},
                      {"episode_collision", t.episode_collision}, {"episode_status", t.episode_status}});
    out["planners"] = list;
    write_file_atomic(o.json, out.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

Command make_benchmark_command() {
  return {"benchmark", [](CLI::App& app) -> std::function<int()> {
            auto o = std::make_shared<BenchmarkOptions>();
            CLI::App* sub = app.add_subcommand(
                "benchmark", "Time plan() of each planner replaying its recorded observations; Markdown table");
            sub->add_option("scenario", o->scenario, "Scenario YAML file (default scenarios/paper.yaml)");
            sub->add_option("--planner,-p", o->planners, "Planners, comma-separated (default: all registered)")
                ->delimiter(',');
            sub->add_option("--repeat,-n", o->repeat, "Timed passes over each recorded episode (default 5)")
                ->check(CLI::Range(1, 1000000));
            sub->add_option("--threads", o->threads, "Limit TBB to this many threads (1: branches solved serially; 0: all)")
                ->check(CLI::Range(0, 1024));
            sub->add_option("--json", o->json, "Also write the numbers to this JSON file");
            sub->add_flag("--force", o->force, "Replace an existing --json file");
            return [o] { return run_benchmark(*o); };
          }};
}

}  // namespace occnav::cli
