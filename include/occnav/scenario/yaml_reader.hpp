// Strict reading of YAML input files (scenarios, suites): one place that turns a file into a
// checked YAML tree and reads typed values from it with precise error messages.
//
// Every error is an InputError whose text names the file, the 1-based line and column, the key
// path (e.g. "obstacles[3].size[0]") and the offending value, in the form
//   paper.yaml:12:11: key 'robot.length': expected a number, got string "abc"
// Nothing here keeps state between calls; a YamlValue is a cheap handle (a yaml-cpp node that
// shares the parsed tree, plus the file name and the key path that led to it).
//
// Typical use:
//   const YamlDocument doc = parse_yaml_text(read_input_file(path), path);
//   const YamlValue root = doc.root();
//   root.expect_map();
//   root.check_keys({"name", "robot", "sim"});        // unknown key → error with a suggestion
//   std::string name = root.require("name").as_string();
//   double rate = 100.0;
//   if (auto v = root.find("rate")) rate = v->as_double(NumberRange::positive(1e4));
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "occnav/core/error.hpp"
#include "occnav/core/format.hpp"  // format_number, used with the readers' messages
#include "occnav/core/geometry.hpp"

namespace occnav {

// Limits that protect against input that would exhaust memory or time.
inline constexpr std::size_t kMaxInputBytes = 16u * 1024u * 1024u;  // 16 MiB per file
inline constexpr int kMaxYamlDepth = 64;             // nesting levels of maps and sequences
inline constexpr std::size_t kMaxYamlNodes = 1000000; // nodes visited (aliases count each use)

// An allowed interval for a number. Bounds are inclusive unless the `_open` flag says otherwise.
struct NumberRange {
  double lo = -std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::max();
  bool lo_open = false;
  bool hi_open = false;
  const char* unit = "";  // printed after the bounds, e.g. "m", "Hz" ("" for none)

  // (0, hi]
  static NumberRange positive(double hi, const char* unit = "") { return {0.0, hi, true, false, unit}; }
  // [0, hi]
  static NumberRange non_negative(double hi, const char* unit = "") { return {0.0, hi, false, false, unit}; }
  // [lo, hi]
  static NumberRange closed(double lo, double hi, const char* unit = "") { return {lo, hi, false, false, unit}; }
  // [-max_abs, max_abs]
  static NumberRange magnitude(double max_abs, const char* unit = "") {
    return {-max_abs, max_abs, false, false, unit};
  }

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  // Human-readable form, e.g. "in (0, 10000] m".
  std::string describe() const;
};


// Reads a whole input file as text. Throws InputError (naming the path) when the path does not
// exist, is a directory or not a regular file, cannot be read, or is larger than `max_bytes`.
std::string read_input_file(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

class YamlValue;

// A parsed, structurally checked YAML document.
class YamlDocument {
 public:
  YamlDocument(YAML::Node root, std::string file);
  // The document's top-level node, with an empty key path.
  YamlValue root() const;
  const std::string& file() const { return *file_; }

 private:
  YAML::Node root_;
  std::shared_ptr<const std::string> file_;
};

// Parses YAML text; `file_name` is used in messages. Rejects, with an InputError that gives the
// line and column where there is one: text larger than kMaxInputBytes; binary content (NUL or
// other control bytes, invalid UTF-8); a tab in the indentation of a line; broken YAML syntax
// (yaml-cpp's ParserException); an empty document (nothing but comments or whitespace); more than
// one document; nesting deeper than kMaxYamlDepth; more than kMaxYamlNodes nodes.
YamlDocument parse_yaml_text(const std::string& text, const std::string& file_name);

// A node of a parsed document, with the file name and the key path that led to it.
class YamlValue {
 public:
  YamlValue(YAML::Node node, std::shared_ptr<const std::string> file, std::string key_path,
            YAML::Mark key_mark = YAML::Mark::null_mark());

  // ---- where ----
  // File, 1-based line and column of the value (of its key when the value is empty), key path.
  SourceLocation where() const;
  const std::string& key_path() const { return path_; }
  const std::string& file() const { return *file_; }
  // The value as it appears in the file, for messages: a scalar's text (quoted when it was a
  // quoted string), a short flow rendering of a sequence or map ("[1.5, 2]"), or "null".
  std::string text() const;
  // Throws InputError at this value's location with `message`.
  [[noreturn]] void fail(const std::string& message) const;

  // ---- kind ----
  bool is_null() const { return node_.IsNull(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  // True for an unquoted, untagged scalar (the only kind that may be a number or a bool).
  bool is_plain_scalar() const;
  // Name of the kind for messages: "a map", "a list", "null", "a number", "a string", ...
  std::string kind_name() const;
  // Kind and text together for "got ..." ("a list [1, 2]", "an empty value (null)").
  std::string kind_and_text() const;
  void expect_map() const;       // throws unless a map
  void expect_sequence() const;  // throws unless a sequence (list)

  // ---- maps ----
  // Checks every key of this map: each must be a plain string in `allowed` and appear once.
  // An unknown key's message suggests the closest allowed key when one is near (a misspelling)
  // and lists the allowed keys.
  void check_keys(std::initializer_list<std::string_view> allowed) const;
  void check_keys(const std::vector<std::string>& allowed) const;
  // The value under `key`, or nothing when the key is absent.
  std::optional<YamlValue> find(std::string_view key) const;
  // The value under `key`; throws "missing required key" at this map when absent.
  YamlValue require(std::string_view key) const;
  // All entries in file order (keys checked to be plain scalars and unique).
  std::vector<std::pair<std::string, YamlValue>> entries() const;

  // ---- sequences ----
  std::size_t size() const { return node_.size(); }
  // Elements in order; throws unless a sequence whose length is in [min_size, max_size].
  std::vector<YamlValue> elements(std::size_t min_size = 0,
                                  std::size_t max_size = std::numeric_limits<std::size_t>::max()) const;

  // ---- scalars (each checks the type, that numbers are finite, and the range) ----
  // A finite number in `range`. Rejects quoted strings, bools, null, .nan and .inf.
  double as_double(const NumberRange& range = {}) const;
  // An integer in [lo, hi] written without a fraction or exponent (e.g. "42", "-3").
  std::int64_t as_int(std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                      std::int64_t hi = std::numeric_limits<std::int64_t>::max()) const;
  // A non-negative integer (e.g. a seed), up to 2^64 − 1.
  std::uint64_t as_uint64() const;
  // `true` or `false` (also True/TRUE/False/FALSE); yes/no/on/off are rejected as ambiguous.
  bool as_bool() const;
  // A string scalar (plain or quoted) of at most `max_length` bytes without control characters.
  // Numbers and bools written plainly are accepted as their text (a name may be "42").
  std::string as_string(std::size_t max_length = 4096, bool allow_empty = false) const;
  // A two-element list of finite numbers [a, b], each in `range`.
  Vec2 as_vec2(const NumberRange& range = {}) const;
  // A list of finite numbers, each in `range`, of length at most `max_size`.
  std::vector<double> as_double_list(const NumberRange& range = {},
                                     std::size_t max_size = 100000) const;

  // The raw yaml-cpp node (for callers that need something the getters do not cover).
  const YAML::Node& node() const { return node_; }

 private:
  YamlValue child(YAML::Node node, std::string path, YAML::Mark key_mark) const;
  void check_keys_impl(const std::vector<std::string_view>& allowed) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  YAML::Mark key_mark_;  // mark of the key this value sits under (null for the root, list items)
};

// Closest candidate to `word` by edit distance (case-insensitive) when it is close enough to be
// a likely misspelling (distance ≤ max(1, |word| / 3)), else a candidate that is `word` plus a
// suffix after '_' (a key written without its unit: "fov" → "fov_deg"); "" otherwise.
std::string closest_match(std::string_view word, const std::vector<std::string_view>& candidates);

}  // namespace occnav
