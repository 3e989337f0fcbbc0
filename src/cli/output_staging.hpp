// Replacing an existing output without ever losing it: the complete new output is built aside
// (a staging folder beside the target, on the same file system) and swapped in last. A failure
// or a signal before the swap leaves the old output as it was and removes the staging folder.
// Also the checks every writing command shares: an output is not replaced without --force, and
// an output may never be one of the command's inputs.
#pragma once

#include <string>
#include <vector>

namespace occnav::cli {

class StagedFolder {
 public:
  // Stages a replacement for the folder `target` ("<target>.tmp.<tag>-<pid>", created now).
  StagedFolder(const std::string& target, const std::string& tag);
  ~StagedFolder();  // removes the staging folder unless committed
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  const std::string& path() const { return staging_; }
  // Whole-folder replacement: the staging folder becomes `target` (an atomic exchange when the
  // target exists), the old folder is removed afterwards.
  void commit_folder();
  // Entry-wise replacement into an existing or new `target`: every entry of the staging folder
  // replaces the entry of that name (files by rename, folders by exchange); the entries named in
  // `stale` that the new output does not have are removed from `target`. Other files stay.
  void commit_entries(const std::vector<std::string>& stale);

 private:
  std::string target_, staging_;
  bool done_ = false;
};

// Throws InputError when `path` exists (a file or a non-empty folder) and `force` is false.
void check_replace(const std::string& path, bool force, const std::string& option);
// Throws InputError when the output `out` is the same file as any of `inputs` (also when it does
// not exist yet but names the same path).
void check_not_an_input(const std::string& out, const std::vector<std::string>& inputs, const std::string& option);

}  // namespace occnav::cli
