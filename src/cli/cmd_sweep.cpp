// `occnav sweep SUITE [--jobs N] [--shard I/N] [--out DIR] [--notable N]`: runs a suite's cases in
// parallel into an SQLite results database (DIR/<suite>.db, or DIR/<suite>.shard-I-of-N.db for a
// shard), resuming where an earlier run stopped, then keeps the notable episodes with their steps
// in DIR/episodes/<case id>/ (notable.hpp; `occnav report DIR` links their replays). A progress
// bar on a terminal, periodic lines otherwise.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "signals.hpp"
#include "occnav/report/notable.hpp"
#include "occnav/sweep/sweep.hpp"

namespace occnav::cli {

namespace {

std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

}  // namespace

// Progress printer shared with `reproduce`: a bar with count, rate and ETA on a terminal
// (stderr), a plain line every 10 s and at the end otherwise.
std::function<void(const SweepProgress&)> make_progress_printer(const std::string& label) {
  const bool tty = isatty(STDERR_FILENO);
  auto last = std::make_shared<double>(-1e9);
  return [tty, last, label](const SweepProgress& p) {
    const bool final = p.done == p.todo;
    const double every = tty ? 0.1 : 10.0;
    if (!final && p.elapsed_s - *last < every) return;
    *last = p.elapsed_s;
    const double rate = p.elapsed_s > 0 ? p.done / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? (p.todo - p.done) / rate : -1.0;
    char line[256];
    if (tty) {
      const int width = 30;
      const int fill = p.todo ? static_cast<int>(width * p.done / p.todo) : width;
      std::string bar = std::string(fill, '#') + std::string(width - fill, '.');
      std::snprintf(line, sizeof line, "\r%s [%s] %zu/%zu  %.2f ep/s  ETA %s  failed %zu ", label.c_str(), bar.c_str(),
                    p.done, p.todo, rate, clock_text(eta).c_str(), p.failed);
      std::cerr << line << (final ? "\n" : "") << std::flush;
    } else {
      std::snprintf(line, sizeof line, "%s: %zu/%zu episodes done (%zu failed), %.2f ep/s, elapsed %s, ETA %s\n",
                    label.c_str(), p.done, p.todo, p.failed, rate, clock_text(p.elapsed_s).c_str(),
                    clock_text(eta).c_str());
      std::cerr << line << std::flush;
    }
  };
}

namespace {

struct SweepArgs {
  std::string suite;
  int jobs = 0;
  std::string shard = "0/1";
  std::string out;
  bool retry_failed = false;
  bool quiet = false;
  std::size_t notable = 1;  // per group and kind; 0: none
};

// At most this many notable episodes are re-run and kept by one sweep (each is a steps.json of
// about 1.5 MB for a 20 s episode), however many planners and grid points it has.
constexpr std::size_t kMaxSweepNotable = 24;

int sweep(const SweepArgs& a) {
  const Suite suite = load_suite_file(a.suite);
  SweepOptions so;
  so.jobs = a.jobs;
  so.shard = Shard::parse(a.shard);
  so.retry_failed = a.retry_failed;
  const CancelScope cancel;  // first SIGINT/SIGTERM: stop at the next control step; second: at once
  so.stop = &cancel.flag();
  if (!a.quiet) so.on_progress = make_progress_printer("sweep " + suite.name);
  // The cases are never expanded into memory: SuiteCases decodes case k from its index. Up to
  // kMaxResolvedSuiteCases they are resolved once here (the suite's identity and the check of
  // every parameter, before anything is written), with progress, and a signal stops it.
  const bool tty = isatty(STDERR_FILENO);
  const SuiteCases cases(suite);
  SuiteIdentity identity;
  try {
    identity = identify_suite(cases, [&](std::uint64_t done, std::uint64_t total) {
      if (!a.quiet && total >= 10000 && (done % 10000 == 0 || done == total))
        std::cerr << (tty ? "\r" : "") << "sweep " << suite.name << ": checking cases " << done << "/" << total
                  << (tty ? "" : "\n") << std::flush;
      return !cancel.requested();
    });
  } catch (const ExpansionStopped&) {
    std::fprintf(stderr, "\noccnav: sweep interrupted while checking the suite's cases; nothing was run\n");
    return 130;
  }
  if (!a.quiet && tty && identity.every_case_resolved && cases.size() >= 10000) std::cerr << "\n";
  const std::string dir = a.out.empty() ? "sweeps/" + suite.name : a.out;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create folder: " + ec.message());
  const std::string db = dir + "/" + suite.name +
                         (so.shard.count > 1 ? ".shard-" + std::to_string(so.shard.index) + "-of-" +
                                                   std::to_string(so.shard.count)
                                             : std::string()) +
                         ".db";
  const SweepSummary s = run_sweep(suite, cases, identity, db, so);
  std::printf("suite %s: %zu cases, %zu in shard %s, %zu already done, %zu run (%zu failed) in %.1f s\nresults: %s\n",
              suite.name.c_str(), s.cases, s.in_shard, so.shard.text().c_str(), s.skipped, s.ran, s.failed, s.elapsed_s,
              db.c_str());
  if (s.interrupted) {
    std::fprintf(stderr, "occnav: sweep interrupted; run the same command again to resume\n");
    return 130;
  }
  if (a.notable > 0) {
    // This database's episodes (this shard's, all of them when resumed), re-run with steps.
    const std::vector<EpisodeRow> rows = ResultsDb::open_existing(db).episodes();
    std::vector<NotableEpisode> picked = pick_notable(rows, cases, a.notable);
    if (picked.size() > kMaxSweepNotable) picked.resize(kMaxSweepNotable);
    const auto kept = record_notable(picked, cases, rows, dir + "/episodes");
    if (!a.quiet && !kept.empty())
      std::fprintf(stderr, "sweep %s: %zu notable episodes kept with their steps in %s/episodes (occnav report %s)\n",
                   suite.name.c_str(), kept.size(), dir.c_str(), dir.c_str());
  }
  return 0;
}

}  // namespace

Command make_sweep_command() {
  return {"sweep", [](CLI::App& app) -> std::function<int()> {
            auto a = std::make_shared<SweepArgs>();
            CLI::App* sub = app.add_subcommand("sweep", "Run a suite's episodes in parallel into a results database");
            sub->add_option("suite", a->suite, "Suite YAML file")->required();
            sub->add_option("--jobs,-j", a->jobs, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024));
            sub->add_option("--shard", a->shard, "Run shard I of N (I counts from 0), e.g. 3/8");
            sub->add_option("--out", a->out, "Output folder (default sweeps/<suite name>)");
            sub->add_flag("--retry-failed", a->retry_failed, "Run again the cases stored as failed");
            sub->add_flag("--quiet,-q", a->quiet, "No progress output");
            sub->add_option("--notable", a->notable,
                            "Keep up to N notable episodes of each kind per planner (collision, stall, failure, "
                            "fallbacks; plus the worst peak lateral acceleration) with their steps in DIR/episodes "
                            "(0: none; at most 24 in all)")
                ->check(CLI::Range(0, 100));
            return [a] { return sweep(*a); };
          }};
}

}  // namespace occnav::cli
