#include "occnav/sweep/sweep.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>

#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include "occnav/core/process.hpp"
#include "occnav/episode/result_io.hpp"

namespace occnav {

namespace {

using Clock = std::chrono::steady_clock;

std::string ordered_params_text(const ParamSet& p) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, v] : p.values()) {
    if (const double* d = std::get_if<double>(&v)) j[k] = *d;
    else if (const auto* l = std::get_if<std::vector<double>>(&v)) j[k] = *l;
    else j[k] = std::get<std::string>(v);
  }
  return j.dump();
}

std::string grid_text(const SweepCase& c) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, v] : c.grid_point) j[k] = v;
  return j.dump();
}

EpisodeRow base_row(const SweepCase& c, double wall_s, const std::string& started_at) {
  EpisodeRow row;
  row.case_id = c.id;
  row.case_index = static_cast<std::int64_t>(c.index);
  row.planner = c.planner;
  row.scenario = c.scenario->name;
  row.family = c.family;
  row.scenario_hash = c.scenario_hash;
  row.seed = c.seed;
  row.params_json = ordered_params_text(c.params);
  row.grid_json = grid_text(c);
  row.wall_s = wall_s;
  row.started_at = started_at;
  row.finished_at = utc_now();
  return row;
}

}  // namespace

Shard Shard::parse(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&] {
    return InputError("--shard: '" + text + "' is not I/N with 0 <= I < N <= 100000 (I counts from 0)");
  };
  if (slash == std::string::npos) throw bad();
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 6 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (!digits(a) || !digits(b)) throw bad();
  Shard s;
  s.index = std::stoul(a);
  s.count = std::stoul(b);
  if (s.count == 0 || s.count > 100000 || s.index >= s.count) throw bad();
  return s;
}

nlohmann::json sweep_manifest() {
  nlohmann::json m = build_info();
  if (m.contains("cpu_model") && !m.contains("cpu")) m["cpu"] = m["cpu_model"];
  // Dirty flag of the source tree this binary was built from, at run time. The generated outputs
  // (results/, baselines/) do not count: a run that rewrites them is not a modified source.
  SpawnOptions quiet;
  quiet.stderr_to = SpawnOptions::Output::discard;
  const ProcessResult git = run_process({"git", "-C", OCCNAV_SOURCE_DIR, "status", "--porcelain", "--untracked-files=no",
                                         "--", ".", ":(exclude)results", ":(exclude)baselines"},
                                        quiet);
  if (git.exit_code == 0) m["git_dirty"] = !git.out.empty();
  else m["git_dirty"] = false, m["git_dirty_unknown"] = true;
  char host[256] = {0};
  if (gethostname(host, sizeof host - 1) == 0) m["host"] = host;
  return m;
}

EpisodeRow make_failed_row(const SweepCase& c, const std::string& reason, double wall_s, const std::string& started_at) {
  EpisodeRow row = base_row(c, wall_s, started_at);
  row.status = "failed";
  row.error = reason.empty() ? "unknown failure" : reason;
  return row;
}

EpisodeRow make_row(const SweepCase& c, const EpisodeResult& r, double wall_s, const std::string& started_at) {
  if (r.status != "ok") {
    std::string reason = r.status;
    if (reason.rfind("error: ", 0) == 0) reason = reason.substr(7);
    return make_failed_row(c, reason, wall_s, started_at);
  }
  if (c.wall_clock_limit_s > 0.0 && wall_s > c.wall_clock_limit_s) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "exceeded the wall-clock limit of %g s (took %.3g s)", c.wall_clock_limit_s, wall_s);
    return make_failed_row(c, buf, wall_s, started_at);
  }
  EpisodeRow row = base_row(c, wall_s, started_at);
  row.metrics = r.metrics.numeric();
  return row;
}

namespace {

// The shard's cases, produced one at a time in index order (k = I, I + N, ...), skipping the
// finished ones: what run_sweep iterates, whatever the suite's size.
struct CaseStream {
  std::uint64_t total = 0;
  std::function<SweepCase(std::uint64_t)> at;
  std::string hash;
};

SweepSummary run_stream(const Suite& suite, const CaseStream& cases, const std::string& db_path,
                        const SweepOptions& options) {
  const auto t0 = Clock::now();
  // One sweep per database: a second one is refused (naming the holder) before anything runs.
  const DatabaseLock db_lock(db_path);
  ResultsDb db = ResultsDb::open_for_suite(db_path, suite.name, cases.hash, static_cast<std::size_t>(cases.total));

  // The finished cases (the database's own size in memory, not the suite's).
  const std::set<std::string> done = db.finished_case_ids(!options.retry_failed);
  const Shard& shard = options.shard;
  SweepSummary summary;
  summary.cases = static_cast<std::size_t>(cases.total);
  summary.db_path = db_path;
  summary.in_shard = cases.total > shard.index ? static_cast<std::size_t>((cases.total - shard.index - 1) / shard.count + 1) : 0;

  const int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(tbb::info::default_concurrency());
  nlohmann::json manifest = sweep_manifest();
  manifest["suite_name"] = suite.name;
  manifest["suite_file"] = suite.file;
  manifest["suite_hash"] = cases.hash;
  manifest["shard"] = shard.text();
  manifest["jobs"] = jobs;
  manifest["start_time"] = utc_now();
  manifest["cases"] = summary.cases;
  manifest["cases_in_shard"] = summary.in_shard;
  const std::int64_t experiment = db.begin_experiment(manifest);

  std::mutex progress_mutex;
  SweepProgress progress;
  // Expected work: the shard's cases minus its finished rows (known from their stored indices).
  const std::size_t done_in_shard = db.finished_in_shard(shard.count, shard.index, !options.retry_failed);
  progress.todo = summary.in_shard - std::min(summary.in_shard, done_in_shard);
  std::size_t started = 0, skipped = 0, decoded = 0;
  std::atomic<bool> interrupted{false};
  const EpisodeFunction episode = options.episode ? options.episode : EpisodeFunction(run_episode);

  auto run_one = [&](const SweepCase& c) {
    const std::string started_at = utc_now();
    const auto e0 = Clock::now();
    EpisodeRow row;
    try {
      EpisodeOptions eo;
      eo.planner = c.planner;
      eo.overrides = c.overrides;
      eo.params = c.params;  // resolved once, when the case was decoded; stored in the row as it ran
      eo.seed = c.seed;
      eo.wall_clock_limit_s = c.wall_clock_limit_s;
      eo.cancel = options.stop;  // a signal stops in-flight episodes at their next control step
      const EpisodeResult r = episode(*c.scenario, eo);
      if (options.stop && options.stop->load()) {
        // Cut short by the signal: not stored, so the resumed sweep runs it whole.
        interrupted = true;
        return;
      }
      row = make_row(c, r, std::chrono::duration<double>(Clock::now() - e0).count(), started_at);
    } catch (const std::exception& e) {
      if (options.stop && options.stop->load()) {
        interrupted = true;
        return;
      }
      row = make_failed_row(c, std::string("exception: ") + e.what(),
                            std::chrono::duration<double>(Clock::now() - e0).count(), started_at);
    } catch (...) {
      row = make_failed_row(c, "exception of unknown type", std::chrono::duration<double>(Clock::now() - e0).count(),
                            started_at);
    }
    db.insert(row);
    std::lock_guard lock(progress_mutex);
    ++progress.done;
    if (row.status != "ok") ++progress.failed;
    progress.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
    progress.last_case = c.planner + " on " + c.scenario->name + " (seed " + std::to_string(c.seed) + ")";
    if (options.on_progress) options.on_progress(progress);
  };

  // A pipeline: one serial stage decodes the shard's next unfinished case (in index order, one at
  // a time), the parallel stage runs it. At most 2·jobs cases exist at once.
  std::uint64_t next = shard.index;
  auto produce = [&](tbb::flow_control& fc) -> std::shared_ptr<const SweepCase> {
    while (true) {
      if (next >= cases.total) {
        fc.stop();
        return nullptr;
      }
      if ((options.stop && options.stop->load()) || started >= options.max_episodes) {
        interrupted = true;
        fc.stop();
        return nullptr;
      }
      const std::uint64_t k = next;
      next += shard.count;
      auto c = std::make_shared<const SweepCase>(cases.at(k));
      ++decoded;
      if (done.count(c->id)) {
        ++skipped;
        continue;
      }
      ++started;
      return c;
    }
  };
  std::exception_ptr failure;
  try {
    tbb::task_arena arena(jobs);
    arena.execute([&] {
      tbb::parallel_pipeline(
          static_cast<std::size_t>(2 * jobs),
          tbb::make_filter<void, std::shared_ptr<const SweepCase>>(tbb::filter_mode::serial_in_order, produce) &
              tbb::make_filter<std::shared_ptr<const SweepCase>, void>(
                  tbb::filter_mode::parallel, [&](const std::shared_ptr<const SweepCase>& c) { run_one(*c); }));
    });
  } catch (...) {
    failure = std::current_exception();  // a case that cannot be decoded (InputError): stop cleanly
  }

  summary.skipped = skipped;
  summary.decoded = decoded;
  summary.ran = progress.done;
  summary.failed = progress.failed;
  summary.interrupted = interrupted.load();
  summary.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
  db.end_experiment(experiment, utc_now(),
                    {{"ran", summary.ran}, {"failed", summary.failed}, {"skipped", summary.skipped},
                     {"interrupted", summary.interrupted}, {"elapsed_s", summary.elapsed_s}});
  // Out of WAL mode: the database is one self-contained file again, readable on read-only media.
  db.finish_writing();
  if (failure) std::rethrow_exception(failure);
  return summary;
}

}  // namespace

SweepSummary run_sweep(const Suite& suite, const SuiteCases& cases, const SuiteIdentity& identity,
                       const std::string& db_path, const SweepOptions& options) {
  CaseStream stream;
  stream.total = cases.size();
  stream.at = [&cases](std::uint64_t k) { return cases.at(k); };
  stream.hash = identity.hash;
  return run_stream(suite, stream, db_path, options);
}

SweepSummary run_sweep(const Suite& suite, const std::vector<SweepCase>& cases, const std::string& db_path,
                       const SweepOptions& options) {
  CaseStream stream;
  stream.total = cases.size();
  stream.at = [&cases](std::uint64_t k) { return cases[static_cast<std::size_t>(k)]; };
  stream.hash = suite_hash(cases);
  return run_stream(suite, stream, db_path, options);
}

}  // namespace occnav
