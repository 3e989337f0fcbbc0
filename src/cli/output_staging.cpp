#include "output_staging.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <filesystem>

#include "occnav/core/error.hpp"

namespace occnav::cli {

namespace {

namespace fs = std::filesystem;

// Atomically exchanges two existing paths (Linux renameat2); false when unsupported.
bool exchange(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  (void)a, (void)b;
  return false;
#endif
}

// Puts `from` where `to` is: a rename, or for an existing folder an exchange (falling back to
// moving the old one aside first). The old entry, if any, ends up at `from`.
void swap_in(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  const bool folder = fs::is_directory(fs::symlink_status(to, ec));
  if (folder) {
    if (exchange(from, to)) return;
    const fs::path aside = from.string() + ".old";
    fs::rename(to, aside, ec);
    if (ec) throw InputError("cannot replace '" + to.string() + "': " + ec.message());
    fs::rename(from, to, ec);
    if (ec) {
      std::error_code ec2;
      fs::rename(aside, to, ec2);
      throw InputError("cannot replace '" + to.string() + "': " + ec.message());
    }
    fs::rename(aside, from, ec);
    return;
  }
  fs::rename(from, to, ec);  // over a file: atomic
  if (ec) throw InputError("cannot write '" + to.string() + "': " + ec.message());
}

fs::path normal_absolute(const std::string& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  a = a.lexically_normal();
  if (!a.has_filename()) a = a.parent_path();  // "dir/" names dir
  return a;
}

}  // namespace

StagedFolder::StagedFolder(const std::string& target, const std::string& tag) {
  const fs::path t = normal_absolute(target);
  target_ = t.string();
  staging_ = target_ + ".tmp." + tag + "-" + std::to_string(static_cast<long>(::getpid()));
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directories(t.parent_path(), ec);
  if (ec) throw InputError("cannot create folder '" + t.parent_path().string() + "': " + ec.message());
  if (!fs::create_directory(staging_, ec) || ec)
    throw InputError("cannot write beside '" + target + "': cannot create '" + staging_ + "'" +
                     (ec ? ": " + ec.message() : std::string()));
}

StagedFolder::~StagedFolder() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::remove_all(staging_ + ".old", ec);
}

void StagedFolder::commit_folder() {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    fs::rename(staging_, target_, ec);
    if (ec) throw InputError("cannot write '" + target_ + "': " + ec.message());
  } else {
    if (!fs::is_directory(fs::symlink_status(target_, ec)))
      throw InputError("output path '" + target_ + "' exists and is not a folder");
    swap_in(staging_, target_);  // the old folder is now at staging_, removed by the destructor
  }
  done_ = true;
}

void StagedFolder::commit_entries(const std::vector<std::string>& stale) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    commit_folder();
    return;
  }
  if (!fs::is_directory(fs::symlink_status(target_, ec)))
    throw InputError("output path '" + target_ + "' exists and is not a folder");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(staging_)) names.push_back(e.path().filename().string());
  // Folders first, files last (a run's result.json is the final word).
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    const bool da = fs::is_directory(fs::path(staging_) / a), db = fs::is_directory(fs::path(staging_) / b);
    return da != db ? da : a < b;
  });
  for (const std::string& s : stale)
    if (std::find(names.begin(), names.end(), s) == names.end()) {
      const fs::path old = fs::path(target_) / s;
      if (fs::exists(fs::symlink_status(old, ec))) {
        // Moved into staging (removed with it), so a stale entry never outlives the new output.
        fs::rename(old, fs::path(staging_) / (s + ".stale"), ec);
        if (ec) throw InputError("cannot remove the old '" + old.string() + "': " + ec.message());
      }
    }
  for (const std::string& n : names) {
    const fs::path from = fs::path(staging_) / n;
    swap_in(from, fs::path(target_) / n);
  }
  done_ = true;
}

void check_replace(const std::string& path, bool force, const std::string& option) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st) || force) return;
  if (fs::is_directory(st)) {
    if (!fs::is_empty(path, ec))
      throw InputError(option + " '" + path + "' is a folder that is not empty (use --force to replace its content)");
    return;
  }
  throw InputError(option + " '" + path + "' exists (use --force to replace it)");
}

void check_not_an_input(const std::string& out, const std::vector<std::string>& inputs, const std::string& option) {
  std::error_code ec;
  const fs::path o = normal_absolute(out);
  for (const std::string& in : inputs) {
    if (in.empty()) continue;
    const bool same = fs::exists(out, ec) && fs::exists(in, ec) ? fs::equivalent(out, in, ec)
                                                                 : o == normal_absolute(in);
    if (same) throw InputError(option + " '" + out + "' is also an input ('" + in + "'); refusing to overwrite it");
  }
}

}  // namespace occnav::cli
