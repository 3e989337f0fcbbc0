// Errors for bad set-up and bad input. Outcomes of planning and simulation are data (statuses,
// counters), never exceptions; these are thrown only when a file, a value or a call is wrong.
// The CLI turns InputError into exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace occnav {

// Where a value came from: file, 1-based line and column (0 when unknown), and key path.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key_path;  // e.g. "obstacles[3].size"

  // "file:line:col: key 'path'" with the parts that are known.
  std::string describe() const;
};

// Bad user input (a scenario, a suite, a command-line value). The message names file, line,
// column, key and value where they are known.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  InputError(const SourceLocation& where, const std::string& message)
      : std::runtime_error(where.describe() + ": " + message), where_(where) {}
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

// A broken invariant inside occnav (a bug, not the user's fault).
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

// Always-on check of an invariant: throws InternalError with the condition text.
#define OCCNAV_DEMAND(cond)                                                                   \
  do {                                                                                        \
    if (!(cond)) throw ::occnav::InternalError(std::string(__FILE__) + ":" +                 \
                                               std::to_string(__LINE__) + ": " #cond);        \
  } while (0)

}  // namespace occnav
