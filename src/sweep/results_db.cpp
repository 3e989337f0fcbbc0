#include "occnav/sweep/results_db.hpp"

#include <sqlite3.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <limits>

#include "occnav/core/error.hpp"
#include "occnav/episode/metrics.hpp"

namespace occnav {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "occnav-results/1";

// Columns of `episodes` before the metric columns, in order.
const std::vector<std::string>& fixed_columns() {
  static const std::vector<std::string> cols = {
      "case_id", "case_index", "planner", "scenario", "family", "scenario_hash", "seed", "params_json",
      "grid_json", "status", "error", "wall_s", "started_at", "finished_at"};
  return cols;
}

std::string quote_ident(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// An SQLite failure as an exception: faults of the file (not a database, corrupt, truncated,
// locked, read-only, disk full, unreadable) are the input's, InputError naming the file; the rest
// are internal.
[[noreturn]] void fail(sqlite3* db, int rc, const std::string& what) {
  const char* file = db ? sqlite3_db_filename(db, "main") : nullptr;
  const std::string name = file && *file ? file : "results database";
  const std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  switch (rc & 0xff) {
    case SQLITE_NOTADB:
    case SQLITE_CORRUPT:
      throw InputError(name + ": not a readable results database (" + msg + ")");
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      throw InputError(name + ": locked by another process (" + msg + ")");
    case SQLITE_FULL:
      throw InputError(name + ": cannot write, the disk is full (" + msg + ")");
    case SQLITE_READONLY:
    case SQLITE_PERM:
    case SQLITE_CANTOPEN:
    case SQLITE_IOERR:
    case SQLITE_AUTH:
      throw InputError(name + ": cannot access the database (" + msg + ")");
    default:
      throw InternalError("sqlite: " + msg + " (" + name + ") in: " + what);
  }
}

// Statement wrapper that finalises itself.
class Stmt {
 public:
  Stmt(sqlite3* db, const std::string& sql) : db_(db) {
    const int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr);
    if (rc != SQLITE_OK) fail(db, sqlite3_extended_errcode(db), sql);
  }
  ~Stmt() { sqlite3_finalize(s_); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  void bind(int i, const std::string& v) { sqlite3_bind_text(s_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT); }
  void bind(int i, std::int64_t v) { sqlite3_bind_int64(s_, i, v); }
  void bind(int i, double v) {
    if (std::isfinite(v)) sqlite3_bind_double(s_, i, v);
    else sqlite3_bind_null(s_, i);
  }
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail(db_, sqlite3_extended_errcode(db_), sqlite3_sql(s_) ? sqlite3_sql(s_) : "");
  }
  std::string text(int i) const {
    const unsigned char* t = sqlite3_column_text(s_, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::int64_t integer(int i) const { return sqlite3_column_int64(s_, i); }
  double real(int i) const {
    return sqlite3_column_type(s_, i) == SQLITE_NULL ? std::numeric_limits<double>::quiet_NaN()
                                                     : sqlite3_column_double(s_, i);
  }
  int columns() const { return sqlite3_column_count(s_); }
  std::string name(int i) const { return sqlite3_column_name(s_, i); }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

void exec(sqlite3* db, const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    sqlite3_free(err);
    fail(db, sqlite3_extended_errcode(db), sql);
  }
}

// Read-write (created when `create`) for sweeps and merges; read-only for readers, so `table`,
// `check` and `merge` inputs work on read-only media.
sqlite3* open_db(const std::string& path, bool create, bool read_only = false) {
  sqlite3* db = nullptr;
  const int flags = (read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0)) |
                    SQLITE_OPEN_FULLMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    throw InputError(path + ": cannot open results database: " + msg);
  }
  sqlite3_busy_timeout(db, 10000);
  return db;
}

// A file that is not empty and does not start with SQLite's header is not a database at all
// (a text file given by mistake): refused before SQLite touches it.
void check_sqlite_header(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return;  // open_db reports it
  char head[16] = {0};
  const std::size_t n = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  if (n == 0) return;
  if (n < sizeof head || std::memcmp(head, "SQLite format 3", 16) != 0)
    throw InputError(path + ": not an SQLite database (and so not an occnav results database)");
}

bool has_table(sqlite3* db, const std::string& name) {
  Stmt s(db, "SELECT 1 FROM sqlite_master WHERE type='table' AND name=?");
  s.bind(1, name);
  return s.step();
}

void create_schema(sqlite3* db, const std::string& suite_name, const std::string& suite_hash, std::size_t cases) {
  std::string cols = "case_id TEXT PRIMARY KEY, case_index INTEGER NOT NULL, planner TEXT NOT NULL, "
                     "scenario TEXT NOT NULL, family TEXT NOT NULL, scenario_hash TEXT NOT NULL, seed INTEGER NOT NULL, "
                     "params_json TEXT NOT NULL, grid_json TEXT NOT NULL, status TEXT NOT NULL, error TEXT NOT NULL, "
                     "wall_s REAL, started_at TEXT, finished_at TEXT";
  for (const auto& [key, value] : EpisodeMetrics{}.numeric()) cols += ", " + quote_ident(key) + " REAL";
  exec(db, "BEGIN");
  exec(db, "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
  exec(db, "CREATE TABLE episodes (" + cols + ")");
  exec(db, "CREATE INDEX episodes_planner ON episodes(planner)");
  exec(db,
       "CREATE TABLE experiment (id INTEGER PRIMARY KEY AUTOINCREMENT, suite_name TEXT, suite_hash TEXT, "
       "shard TEXT, git_commit TEXT, git_dirty INTEGER, build_type TEXT, compiler TEXT, cpu TEXT, "
       "occnav_version TEXT, host TEXT, jobs INTEGER, start_time TEXT, end_time TEXT, manifest_json TEXT, "
       "summary_json TEXT)");
  for (const auto& [k, v] : std::vector<std::pair<std::string, std::string>>{
           {"format", kFormat}, {"suite_name", suite_name}, {"suite_hash", suite_hash}, {"case_count", std::to_string(cases)}}) {
    Stmt s(db, "INSERT INTO meta(key, value) VALUES (?, ?)");
    s.bind(1, k);
    s.bind(2, v);
    s.step();
  }
  exec(db, "COMMIT");
}

std::string json_text(const nlohmann::json& j, const char* key) {
  if (!j.contains(key)) return "";
  const auto& v = j.at(key);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

}  // namespace

double EpisodeRow::metric(const std::string& key) const {
  for (const auto& [k, v] : metrics)
    if (k == key) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

bool is_timing_metric(const std::string& key) {
  return key.rfind("solve_ms", 0) == 0 || key.rfind("plan_ms", 0) == 0;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

ResultsDb::ResultsDb(sqlite3* db, std::string path)
    : db_(db), path_(std::move(path)), mutex_(std::make_unique<std::mutex>()) {}
ResultsDb::ResultsDb(ResultsDb&& o) noexcept : db_(o.db_), path_(std::move(o.path_)), mutex_(std::move(o.mutex_)) {
  o.db_ = nullptr;
}
ResultsDb& ResultsDb::operator=(ResultsDb&& o) noexcept {
  if (this != &o) {
    if (db_) sqlite3_close(db_);
    db_ = o.db_;
    o.db_ = nullptr;
    path_ = std::move(o.path_);
    mutex_ = std::move(o.mutex_);
  }
  return *this;
}
ResultsDb::~ResultsDb() {
  if (db_) sqlite3_close(db_);
}

ResultsDb ResultsDb::open_for_suite(const std::string& path, const std::string& suite_name,
                                    const std::string& suite_hash, std::size_t case_count) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a results database");
  const bool existed = fs::exists(path, ec) && fs::file_size(path, ec) > 0;
  if (existed) check_sqlite_header(path);
  ResultsDb db(open_db(path, true), path);
  // Anything in an existing file that is not occnav's schema: refused, never added to.
  if (existed && !has_table(db.db_, "meta")) {
    Stmt any(db.db_, "SELECT name FROM sqlite_master WHERE type='table' LIMIT 1");
    if (any.step())
      throw InputError(path + ": an SQLite database that is not occnav's (it has a table '" + any.text(0) +
                       "' and no occnav meta table); refusing to add to it, use another --out");
  }
  if (existed && has_table(db.db_, "meta") && db.meta("format") != kFormat)
    throw InputError(path + ": not an occnav results database (format '" + db.meta("format") + "')");
  // Another suite's database is refused before anything (not even the journal mode) changes.
  if (existed && has_table(db.db_, "meta") && db.suite_hash() != suite_hash)
    throw InputError(path + ": holds results of suite '" + db.suite_name() + "' (hash " + db.suite_hash() +
                     "), not of this suite '" + suite_name + "' (hash " + suite_hash +
                     "); use another --out folder or remove the database");
  // WAL while the sweep runs: readers do not block the writer; with synchronous=NORMAL a
  // committed episode survives a killed process (only a power loss can drop the last commits).
  exec(db.db_, "PRAGMA journal_mode=WAL");
  exec(db.db_, "PRAGMA synchronous=NORMAL");
  if (!existed || !has_table(db.db_, "meta")) {
    create_schema(db.db_, suite_name, suite_hash, case_count);
    return db;
  }
  if (db.meta("format") != kFormat) throw InputError(path + ": not an occnav results database (format '" + db.meta("format") + "')");
  if (db.suite_hash() != suite_hash)
    throw InputError(path + ": holds results of suite '" + db.suite_name() + "' (hash " + db.suite_hash() +
                     "), not of this suite '" + suite_name + "' (hash " + suite_hash +
                     "); use another --out folder or remove the database");
  return db;
}

ResultsDb ResultsDb::open_existing(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": no such results database");
  if (fs::file_size(path, ec) == 0) throw InputError(path + ": an empty file, not a results database");
  check_sqlite_header(path);
  ResultsDb db(open_db(path, false, true), path);
  if (!has_table(db.db_, "meta") || db.meta("format") != kFormat)
    throw InputError(path + ": not an occnav results database");
  if (!has_table(db.db_, "episodes") || !has_table(db.db_, "experiment"))
    throw InputError(path + ": not a complete occnav results database (a table is missing)");
  // Reading every page once finds a truncated or corrupt file here, as bad input.
  Stmt check(db.db_, "PRAGMA quick_check");
  if (check.step() && check.text(0) != "ok")
    throw InputError(path + ": the results database is damaged (" + check.text(0) + ")");
  return db;
}

void ResultsDb::finish_writing() {
  std::lock_guard lock(*mutex_);
  exec(db_, "PRAGMA journal_mode=DELETE");
}

DatabaseLock::DatabaseLock(const std::string& db_path) : path_(db_path + ".lock") {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(db_path + ": cannot create the lock file '" + path_ + "': " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char buf[512] = {0};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    ::close(fd_);
    fd_ = -1;
    std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("another process");
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    throw InputError(db_path + ": in use by another sweep (" + holder +
                     "); wait for it to finish or give another --out");
  }
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  const std::string who = "pid " + std::to_string(static_cast<long>(::getpid())) + " on " + host + " since " + utc_now() + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, who.data(), who.size(), 0) < 0) {
    // The lock is held all the same; only the holder's description is missing.
  }
}

DatabaseLock::~DatabaseLock() {
  if (fd_ >= 0) {
    ::unlink(path_.c_str());
    ::close(fd_);
  }
}

std::string ResultsDb::meta(const std::string& key) const {
  Stmt s(db_, "SELECT value FROM meta WHERE key=?");
  s.bind(1, key);
  return s.step() ? s.text(0) : "";
}
std::string ResultsDb::suite_name() const { return meta("suite_name"); }
std::string ResultsDb::suite_hash() const { return meta("suite_hash"); }
std::size_t ResultsDb::case_count() const {
  const std::string text = meta("case_count");
  std::size_t n = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  return ec == std::errc() && ptr == text.data() + text.size() ? n : 0;  // absent or not a count: unknown
}

std::set<std::string> ResultsDb::finished_case_ids(bool include_failed) const {
  std::lock_guard lock(*mutex_);
  std::set<std::string> ids;
  Stmt s(db_, include_failed ? "SELECT case_id FROM episodes" : "SELECT case_id FROM episodes WHERE status='ok'");
  while (s.step()) ids.insert(s.text(0));
  return ids;
}

std::size_t ResultsDb::finished_in_shard(std::size_t count, std::size_t index, bool include_failed) const {
  std::lock_guard lock(*mutex_);
  const std::string sql = "SELECT count(*) FROM episodes WHERE case_index % " + std::to_string(count) +
                          " = " + std::to_string(index) + (include_failed ? "" : " AND status='ok'");
  Stmt s(db_, sql);
  return s.step() ? static_cast<std::size_t>(s.integer(0)) : 0;
}

std::vector<std::string> ResultsDb::metric_columns() const {
  std::vector<std::string> cols;
  Stmt s(db_, "PRAGMA table_info(episodes)");
  const auto& fixed = fixed_columns();
  while (s.step()) {
    const std::string name = s.text(1);
    if (std::find(fixed.begin(), fixed.end(), name) == fixed.end()) cols.push_back(name);
  }
  return cols;
}

void ResultsDb::insert(const EpisodeRow& r) {
  std::lock_guard lock(*mutex_);
  const std::vector<std::string> metrics = metric_columns();
  std::string sql = "INSERT OR REPLACE INTO episodes (";
  std::string marks;
  std::vector<std::string> all = fixed_columns();
  all.insert(all.end(), metrics.begin(), metrics.end());
  for (std::size_t i = 0; i < all.size(); ++i) {
    sql += (i ? ", " : "") + quote_ident(all[i]);
    marks += i ? ", ?" : "?";
  }
  sql += ") VALUES (" + marks + ")";
  Stmt s(db_, sql);
  int i = 1;
  s.bind(i++, r.case_id);
  s.bind(i++, r.case_index);
  s.bind(i++, r.planner);
  s.bind(i++, r.scenario);
  s.bind(i++, r.family);
  s.bind(i++, r.scenario_hash);
  s.bind(i++, static_cast<std::int64_t>(r.seed));
  s.bind(i++, r.params_json);
  s.bind(i++, r.grid_json);
  s.bind(i++, r.status);
  s.bind(i++, r.error);
  s.bind(i++, r.wall_s);
  s.bind(i++, r.started_at);
  s.bind(i++, r.finished_at);
  for (const auto& key : metrics) s.bind(i++, r.metric(key));
  // One statement in autocommit mode is its own transaction.
  s.step();
}

std::int64_t ResultsDb::begin_experiment(const nlohmann::json& m) {
  std::lock_guard lock(*mutex_);
  Stmt s(db_,
         "INSERT INTO experiment (suite_name, suite_hash, shard, git_commit, git_dirty, build_type, compiler, cpu, "
         "occnav_version, host, jobs, start_time, manifest_json) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)");
  s.bind(1, json_text(m, "suite_name"));
  s.bind(2, json_text(m, "suite_hash"));
  s.bind(3, json_text(m, "shard"));
  s.bind(4, json_text(m, "git_commit"));
  s.bind(5, static_cast<std::int64_t>(m.value("git_dirty", false) ? 1 : 0));
  s.bind(6, json_text(m, "build_type"));
  s.bind(7, json_text(m, "compiler"));
  s.bind(8, json_text(m, "cpu"));
  s.bind(9, json_text(m, "occnav_version"));
  s.bind(10, json_text(m, "host"));
  s.bind(11, static_cast<std::int64_t>(m.value("jobs", 0)));
  s.bind(12, json_text(m, "start_time"));
  s.bind(13, m.dump());
  s.step();
  return sqlite3_last_insert_rowid(db_);
}

void ResultsDb::end_experiment(std::int64_t id, const std::string& end_time, const nlohmann::json& summary) {
  std::lock_guard lock(*mutex_);
  Stmt s(db_, "UPDATE experiment SET end_time=?, summary_json=? WHERE id=?");
  s.bind(1, end_time);
  s.bind(2, summary.dump());
  s.bind(3, id);
  s.step();
}

std::vector<EpisodeRow> ResultsDb::episodes() const {
  std::lock_guard lock(*mutex_);
  std::vector<EpisodeRow> rows;
  Stmt s(db_, "SELECT * FROM episodes ORDER BY case_index, case_id");
  const auto& fixed = fixed_columns();
  while (s.step()) {
    EpisodeRow r;
    for (int c = 0; c < s.columns(); ++c) {
      const std::string n = s.name(c);
      if (n == "case_id") r.case_id = s.text(c);
      else if (n == "case_index") r.case_index = s.integer(c);
      else if (n == "planner") r.planner = s.text(c);
      else if (n == "scenario") r.scenario = s.text(c);
      else if (n == "family") r.family = s.text(c);
      else if (n == "scenario_hash") r.scenario_hash = s.text(c);
      else if (n == "seed") r.seed = static_cast<std::uint64_t>(s.integer(c));
      else if (n == "params_json") r.params_json = s.text(c);
      else if (n == "grid_json") r.grid_json = s.text(c);
      else if (n == "status") r.status = s.text(c);
      else if (n == "error") r.error = s.text(c);
      else if (n == "wall_s") r.wall_s = s.real(c);
      else if (n == "started_at") r.started_at = s.text(c);
      else if (n == "finished_at") r.finished_at = s.text(c);
      else if (std::find(fixed.begin(), fixed.end(), n) == fixed.end()) r.metrics.emplace_back(n, s.real(c));
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

nlohmann::json ResultsDb::experiments() const {
  std::lock_guard lock(*mutex_);
  nlohmann::json out = nlohmann::json::array();
  Stmt s(db_, "SELECT * FROM experiment ORDER BY id");
  while (s.step()) {
    nlohmann::json row;
    for (int c = 0; c < s.columns(); ++c) row[s.name(c)] = s.text(c);
    out.push_back(row);
  }
  return out;
}

std::size_t merge_databases(const std::string& out, const std::vector<std::string>& inputs, bool force) {
  if (inputs.empty()) throw InputError("merge: no input databases");
  std::error_code ec;
  for (const auto& in : inputs)
    if (fs::exists(out, ec) && fs::exists(in, ec) && fs::equivalent(out, in, ec))
      throw InputError("merge: output " + out + " is also an input");
  // Every input must be a database of the same suite.
  std::string hash, name;
  std::size_t cases = 0;
  for (const auto& in : inputs) {
    ResultsDb db = ResultsDb::open_existing(in);
    if (hash.empty()) {
      hash = db.suite_hash();
      name = db.suite_name();
      cases = db.case_count();
    } else if (db.suite_hash() != hash) {
      throw InputError("merge: " + in + " holds suite '" + db.suite_name() + "' (hash " + db.suite_hash() +
                       "), but " + inputs.front() + " holds suite '" + name + "' (hash " + hash +
                       "); refusing to merge different suites");
    }
  }
  const bool replacing = fs::exists(out, ec);
  if (replacing && !force) throw InputError("merge: " + out + " exists (use --force to replace it)");
  if (replacing && fs::is_directory(out, ec)) throw InputError("merge: " + out + " is a folder");
  // Build the complete merged database aside, then rename it over OUT: a failure (a bad input,
  // a full disk, a signal) leaves an existing OUT as it was and removes the temporary file.
  const std::string tmp = out + ".tmp.merge-" + std::to_string(static_cast<long>(::getpid()));
  struct Cleanup {
    std::string path;
    bool keep = false;
    ~Cleanup() {
      if (keep) return;
      std::error_code e;
      for (const char* suffix : {"", "-journal", "-wal", "-shm"}) fs::remove(path + suffix, e);
    }
  } cleanup{tmp};
  fs::remove(tmp, ec);
  std::size_t total = 0;
  std::set<std::string> ids;
  {
    ResultsDb dst = ResultsDb::open_for_suite(tmp, name, hash, cases);
    exec(dst.db_, "PRAGMA journal_mode=DELETE");
    const std::vector<std::string> dst_cols = dst.metric_columns();
    for (const auto& in : inputs) {
      ResultsDb src = ResultsDb::open_existing(in);
      for (const auto& row : src.episodes()) {
        (void)dst_cols;
        dst.insert(row);
        ids.insert(row.case_id);
      }
      for (const auto& e : src.experiments()) {
        Stmt s(dst.db_,
               "INSERT INTO experiment (suite_name, suite_hash, shard, git_commit, git_dirty, build_type, compiler, "
               "cpu, occnav_version, host, jobs, start_time, end_time, manifest_json, summary_json) "
               "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
        int i = 1;
        for (const char* k : {"suite_name", "suite_hash", "shard", "git_commit", "git_dirty", "build_type", "compiler",
                              "cpu", "occnav_version", "host", "jobs", "start_time", "end_time", "manifest_json",
                              "summary_json"})
          s.bind(i++, e.value(k, std::string()));
        s.step();
      }
    }
    total = dst.episodes().size();
  }
  if (replacing) {
    // An old OUT still in WAL mode keeps part of its content in OUT-wal, which must not be
    // replayed into the new file: fold it into OUT first (OUT stays complete until the rename).
    std::error_code e;
    if (fs::exists(out + "-wal", e)) {
      ResultsDb old(open_db(out, false), out);
      exec(old.db_, "PRAGMA journal_mode=DELETE");
    }
  }
  fs::rename(tmp, out, ec);
  if (ec) throw InputError("merge: cannot write " + out + ": " + ec.message());
  cleanup.keep = true;
  if (cases && ids.size() < cases)
    std::fprintf(stderr, "occnav: warning: merge: %s holds %zu of the suite's %zu cases (a shard missing or "
                         "unfinished?)\n", out.c_str(), ids.size(), cases);
  return total;
}

}  // namespace occnav
