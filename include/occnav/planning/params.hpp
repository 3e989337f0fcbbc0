// Declared planner parameters (OMPL's declareParam): each has a key, a default, a unit, a valid
// range and a one-line description. Values come from the planner defaults, then the scenario's
// `planners:` section, then a suite's grid, then `--set planner.KEY=VALUE`, in that order.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "occnav/scenario/scenario.hpp"

namespace occnav {

enum class ParamKind { kNumber, kInteger, kBool, kList, kChoice };

// The kind's name in listings (`occnav planners`, the Python module): "number", "integer",
// "bool", "list", "choice".
const char* kind_name(ParamKind k);

struct ParamDecl {
  std::string key;
  ParamKind kind = ParamKind::kNumber;
  ParamValue default_value;
  std::string unit;                  // "m/s", "steps", "" ...
  double min = -1e300;               // inclusive range for numbers, integers and list entries
  double max = 1e300;
  std::vector<std::string> choices;  // for kChoice
  std::string doc;
};

// The parameter values of one planner instance: declared keys only, each range-checked.
class ParamSet {
 public:
  ParamSet() = default;
  explicit ParamSet(std::vector<ParamDecl> decls);

  const std::vector<ParamDecl>& declarations() const { return decls_; }
  bool has(const std::string& key) const;
  // Sets a value, throwing InputError (naming `where`, key and value) if the key is unknown, the
  // type is wrong or the value is out of range.
  void set(const std::string& key, const ParamValue& value, const SourceLocation& where = {});
  // Parses a command-line text value ("1.5", "[0, 0.5, 1]", "true", "conservative") and sets it.
  void set_from_text(const std::string& key, const std::string& text, const SourceLocation& where = {});
  // Relations between parameters that single ranges cannot express: step counts inside the
  // horizon (consensus_steps, trunk_steps, warm_start_shift ≤ horizon_steps). InputError naming
  // the key, its value and the limit.
  void check_relations() const;
  // The same, naming in the error the place (`set_at[key]`) that set the offending value.
  void check_relations(const std::map<std::string, SourceLocation>& set_at) const;

  double number(const std::string& key) const;
  int integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  const std::vector<double>& list(const std::string& key) const;
  const std::string& choice(const std::string& key) const;

  // Every key with its current value, in declaration order (for result.json and case ids).
  std::vector<std::pair<std::string, ParamValue>> values() const;

 private:
  const ParamDecl& decl(const std::string& key) const;
  std::vector<ParamDecl> decls_;
  std::map<std::string, ParamValue> values_;
};

// One ordered source of override values over a planner's defaults: a scenario's `planners:`
// entry ("*" or the planner's own), a suite's planner_params entry, a suite grid point, the
// `--set` options. Each entry names where it came from (file, line, key path), and any error
// about it (unknown key, wrong type, out of range, above the horizon) names that place.
struct ParamLayer {
  struct Entry {
    std::string key;
    std::optional<ParamValue> value;  // a typed value (scenario files) ...
    std::string text;                 // ... or, when `value` is empty, text parsed as by set_from_text
    SourceLocation where;
  };
  bool skip_unknown = false;  // "*" layers: keys the planner does not declare are skipped
  std::vector<Entry> entries;
};

// THE parameter resolution (every path: run, compare, sweeps, Python): the declared defaults,
// then each layer in order (a later layer wins), then the relations between parameters
// (check_relations). InputError (exit 2) naming the entry's place, key and value on any fault.
// A value a planner could only clamp (a step count above the horizon) is rejected here, so the
// set returned is exactly the set that runs and is stored (result.json, SQLite).
ParamSet resolve_param_layers(std::vector<ParamDecl> decls, const std::vector<ParamLayer>& layers);

// Text form of a value: numbers with up to 17 significant digits, lists as "[a, b]".
std::string to_text(const ParamValue& v);

}  // namespace occnav
