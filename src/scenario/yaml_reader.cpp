#include "occnav/scenario/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace occnav {

namespace {

constexpr std::size_t kMaxTextInMessage = 80;  // characters of a value quoted in a message

// 1-based line and column of byte `offset` in `text` (columns count bytes).
std::pair<int, int> line_column_of(const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// The text of line `line` (1-based), without its newline, shortened for a message.
std::string line_text(const std::string& text, int line) {
  std::size_t start = 0;
  for (int l = 1; l < line && start != std::string::npos; ++l) {
    start = text.find('\n', start);
    if (start != std::string::npos) ++start;
  }
  if (start == std::string::npos || start >= text.size()) return "";
  std::size_t end = text.find('\n', start);
  std::string s = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
  if (!s.empty() && s.back() == '\r') s.pop_back();
  if (s.size() > kMaxTextInMessage) s = s.substr(0, kMaxTextInMessage) + "...";
  return s;
}

std::string shorten(std::string s) {
  if (s.size() > kMaxTextInMessage) s = s.substr(0, kMaxTextInMessage) + "...";
  return s;
}

// Printable rendering of a string's bytes: control characters become \xNN.
std::string escape(const std::string& s) {
  std::string out;
  for (unsigned char ch : s) {
    if (ch < 0x20 || ch == 0x7f || ch == '"' || ch == '\\') {
      if (ch == '"' || ch == '\\') {
        out += '\\';
        out += static_cast<char>(ch);
      } else {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02x", ch);
        out += buf;
      }
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out;
}

SourceLocation location_of(const std::string& file, const YAML::Mark& mark, const std::string& path) {
  SourceLocation where;
  where.file = file;
  if (mark.line >= 0) {
    where.line = mark.line + 1;
    where.column = mark.column + 1;
  }
  where.key_path = path;
  return where;
}

bool is_non_finite_word(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  return s == ".nan" || s == "nan" || s == ".inf" || s == "inf" || s == "infinity";
}

bool is_bool_word(const std::string& s, bool& value) {
  if (s == "true" || s == "True" || s == "TRUE") {
    value = true;
    return true;
  }
  if (s == "false" || s == "False" || s == "FALSE") {
    value = false;
    return true;
  }
  return false;
}

// Parses a whole string as a double; false when it is not a number (or not entirely one).
// `out_of_range` is set when it is a number too large for a double.
bool parse_double(const std::string& s, double& out, bool& out_of_range) {
  out_of_range = false;
  std::string_view v = s;
  if (!v.empty() && v[0] == '+') v.remove_prefix(1);
  if (v.empty()) return false;
  // from_chars would accept "inf"/"nan" and hex-free forms; words are handled by the caller.
  const char c0 = v[0];
  if (!(std::isdigit(static_cast<unsigned char>(c0)) || c0 == '-' || c0 == '.')) return false;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out, std::chars_format::general);
  if (ptr != v.data() + v.size()) return false;
  if (ec == std::errc::result_out_of_range) {
    out_of_range = true;
    return true;
  }
  return ec == std::errc();
}

// Checks that the text is UTF-8 without NUL or control bytes (other than tab, CR, LF) and that
// no line is indented with a tab. Throws InputError at the offending byte.
void check_text(const std::string& text, const std::string& file) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  // Skip a UTF-8 byte-order mark.
  if (n >= 3 && static_cast<unsigned char>(text[0]) == 0xEF && static_cast<unsigned char>(text[1]) == 0xBB &&
      static_cast<unsigned char>(text[2]) == 0xBF)
    i = 3;
  bool at_line_start = true;  // still inside the leading whitespace of a line
  auto fail_at = [&](std::size_t offset, const std::string& message) {
    const auto [line, column] = line_column_of(text, offset);
    SourceLocation where;
    where.file = file;
    where.line = line;
    where.column = column;
    throw InputError(where, message);
  };
  while (i < n) {
    const unsigned char ch = static_cast<unsigned char>(text[i]);
    if (ch == '\n') {
      at_line_start = true;
      ++i;
      continue;
    }
    if (ch == '\t') {
      if (at_line_start)
        fail_at(i, "tab character in the indentation of line \"" + escape(line_text(text, line_column_of(text, i).first)) +
                       "\"; YAML allows only spaces for indentation");
      ++i;
      continue;
    }
    if (ch != ' ') at_line_start = false;
    if (ch == '\r') {
      ++i;
      continue;
    }
    if (ch < 0x20 || ch == 0x7f) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "binary content: control byte 0x%02x", ch);
      fail_at(i, std::string(buf) + "; expected a YAML text file");
    }
    if (ch < 0x80) {
      ++i;
      continue;
    }
    // A multi-byte UTF-8 sequence: lead byte, then 1–3 continuation bytes.
    int extra = 0;
    if ((ch & 0xE0) == 0xC0 && ch >= 0xC2) extra = 1;
    else if ((ch & 0xF0) == 0xE0) extra = 2;
    else if ((ch & 0xF8) == 0xF0 && ch <= 0xF4) extra = 3;
    else extra = -1;
    bool ok = extra > 0;
    for (int k = 1; ok && k <= extra; ++k) {
      if (i + k >= n || (static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) ok = false;
    }
    if (!ok) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "binary content: invalid UTF-8 byte 0x%02x", ch);
      fail_at(i, std::string(buf) + "; expected a YAML text file");
    }
    i += static_cast<std::size_t>(extra) + 1;
  }
}

// Walks the tree: nesting depth and node count. The key path is only spelled out on error.
struct TreeWalk {
  const std::string& file;
  std::size_t nodes = 0;
  struct Segment {
    bool is_key = false;
    YAML::Node key;         // map key when is_key, else
    std::size_t index = 0;  // sequence index
  };
  std::vector<Segment> path;

  std::string joined() const {
    std::string s;
    for (const Segment& seg : path) {
      if (seg.is_key) {
        const std::string k = seg.key.IsScalar() ? seg.key.Scalar() : std::string("?");
        s += s.empty() ? k : "." + k;
      } else {
        s += "[" + std::to_string(seg.index) + "]";
      }
    }
    return s;
  }
  void visit(const YAML::Node& node, int depth) {
    if (++nodes > kMaxYamlNodes)
      throw InputError(location_of(file, node.Mark(), joined()),
                       "document too large: more than " + std::to_string(kMaxYamlNodes) +
                           " YAML nodes (aliases count each time they are used)");
    if (!node.IsMap() && !node.IsSequence()) return;
    if (depth >= kMaxYamlDepth)
      throw InputError(location_of(file, node.Mark(), joined()),
                       "nesting deeper than " + std::to_string(kMaxYamlDepth) + " levels");
    if (node.IsMap()) {
      for (const auto& kv : node) {
        path.push_back({true, kv.first, 0});
        visit(kv.first, depth + 1);
        visit(kv.second, depth + 1);
        path.pop_back();
      }
    } else {
      std::size_t index = 0;
      for (const auto& element : node) {
        path.push_back({false, YAML::Node(), index++});
        visit(element, depth + 1);
        path.pop_back();
      }
    }
  }
};

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

// ---------------------------------------------------------------------------------------------
std::string NumberRange::describe() const {
  const bool has_lo = lo > -std::numeric_limits<double>::max();
  const bool has_hi = hi < std::numeric_limits<double>::max();
  std::string s;
  if (has_lo && has_hi) {
    s = std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
        (hi_open ? ")" : "]");
  } else if (has_lo) {
    s = std::string(lo_open ? "> " : ">= ") + format_number(lo);
  } else if (has_hi) {
    s = std::string(hi_open ? "< " : "<= ") + format_number(hi);
  } else {
    s = "finite";
  }
  if (unit != nullptr && *unit != '\0') s += std::string(" ") + unit;
  return s;
}

std::string closest_match(std::string_view word, const std::vector<std::string_view>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = std::string(c);
    }
  }
  const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
  if (best_d <= limit) return best;
  // A key written without its unit suffix ("fov" for "fov_deg").
  if (word.size() >= 2)
    for (std::string_view c : candidates)
      if (c.size() > word.size() + 1 && c.substr(0, word.size()) == word && c[word.size()] == '_')
        return std::string(c);
  return std::string();
}

// ---------------------------------------------------------------------------------------------
std::string read_input_file(const std::string& path, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  SourceLocation where;
  where.file = path;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(where, "cannot read file: no such file or directory");
  if (fs::is_directory(st)) throw InputError(where, "is a directory, expected a YAML file");
  if (!fs::is_regular_file(st)) throw InputError(where, "not a regular file, expected a YAML file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(where, "cannot read file: " + ec.message());
  if (size > max_bytes)
    throw InputError(where, "file is " + std::to_string(size) + " bytes, larger than the limit of " +
                                std::to_string(max_bytes) + " bytes (" +
                                std::to_string(max_bytes / (1024 * 1024)) + " MiB)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where, std::string("cannot open file: ") + std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(where, "cannot read file");
  // The file may have grown since it was measured: refuse rather than read without bound.
  if (in.peek() != std::char_traits<char>::eof())
    throw InputError(where, "file changed while it was read (grew beyond its measured size)");
  return text;
}

// ---------------------------------------------------------------------------------------------
YamlDocument::YamlDocument(YAML::Node root, std::string file)
    : root_(std::move(root)), file_(std::make_shared<const std::string>(std::move(file))) {}

YamlValue YamlDocument::root() const { return YamlValue(root_, file_, ""); }

namespace {

// Records where each document starts; ignores everything else (no nodes are built).
// Records where each document starts and where its first node is; builds nothing.
struct DocumentStarts final : YAML::EventHandler {
  std::vector<YAML::Mark> starts;      // document start (the '---' line when there is one)
  std::vector<YAML::Mark> first_node;  // first node of each document (its start when it has none)
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    first_node.push_back(mark);
    fresh_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& m) {
    if (fresh_ && !first_node.empty()) first_node.back() = m;
    fresh_ = false;
  }
  bool fresh_ = false;
};

}  // namespace

YamlDocument parse_yaml_text(const std::string& text, const std::string& file_name) {
  SourceLocation file_only;
  file_only.file = file_name;
  if (text.size() > kMaxInputBytes)
    throw InputError(file_only, "input is " + std::to_string(text.size()) +
                                    " bytes, larger than the limit of " + std::to_string(kMaxInputBytes) +
                                    " bytes (16 MiB)");
  check_text(text, file_name);

  std::vector<YAML::Node> docs;
  try {
    // Count the documents first, at most two. Not YAML::LoadAll: yaml-cpp 0.7 returns an empty
    // document without consuming anything for a stray ',' outside [ ] (e.g. the text ", 7"), so
    // LoadAll loops forever, allocating (found by fuzzing; tests/data/bad/syntax-stray-comma*.yaml).
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts counter;
    while (counter.starts.size() < 2 && parser.HandleNextDocument(counter)) {
    }
    const std::vector<YAML::Mark>& starts = counter.starts;
    if (starts.size() == 2 && starts[0].pos == starts[1].pos) {
      SourceLocation where = location_of(file_name, starts[1], "");
      std::string message = "YAML syntax error: unexpected text where a value should start (a stray ',' or flow "
                            "indicator outside [ ] or { }?)";
      if (where.line > 0) message += " near \"" + escape(line_text(text, where.line)) + "\"";
      throw InputError(where, message);
    }
    if (starts.size() == 2)
      throw InputError(location_of(file_name, counter.first_node[1], ""),
                       "more than one YAML document (a '---' separator, or text after the document that does not "
                       "belong to it); expected exactly one");
    if (!starts.empty()) docs.push_back(YAML::Load(text));
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(location_of(file_name, e.mark, ""),
                     "nesting deeper than " + std::to_string(kMaxYamlDepth) + " levels (YAML parser limit " +
                         std::to_string(e.depth()) + " reached)");
  } catch (const YAML::Exception& e) {
    SourceLocation where = location_of(file_name, e.mark, "");
    std::string message = "YAML syntax error: " + e.msg;
    if (where.line > 0) message += " near \"" + escape(line_text(text, where.line)) + "\"";
    throw InputError(where, message);
  }
  if (docs.empty() || docs[0].IsNull() || !docs[0].IsDefined())
    throw InputError(file_only, "file is empty: no YAML document (only whitespace or comments)");
  TreeWalk walk{file_name};
  walk.visit(docs[0], 0);
  return YamlDocument(docs[0], file_name);
}

// ---------------------------------------------------------------------------------------------
YamlValue::YamlValue(YAML::Node node, std::shared_ptr<const std::string> file, std::string key_path,
                     YAML::Mark key_mark)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(key_path)), key_mark_(key_mark) {}

YamlValue YamlValue::child(YAML::Node node, std::string path, YAML::Mark key_mark) const {
  return YamlValue(std::move(node), file_, std::move(path), key_mark);
}

SourceLocation YamlValue::where() const {
  // An empty value's mark points past the key (often the next line): use the key's instead.
  YAML::Mark mark = node_.IsDefined() ? node_.Mark() : YAML::Mark::null_mark();
  if ((node_.IsNull() || mark.line < 0) && key_mark_.line >= 0) mark = key_mark_;
  return location_of(*file_, mark, path_);
}

void YamlValue::fail(const std::string& message) const { throw InputError(where(), message); }

bool YamlValue::is_plain_scalar() const { return node_.IsScalar() && node_.Tag() == "?"; }

std::string YamlValue::text() const {
  if (!node_.IsDefined() || node_.IsNull()) return "null";
  if (node_.IsScalar()) {
    if (is_plain_scalar()) return shorten(escape(node_.Scalar()));
    return "\"" + shorten(escape(node_.Scalar())) + "\"";
  }
  std::string s;
  if (node_.IsSequence()) {
    s = "[";
    std::size_t i = 0;
    for (auto it = node_.begin(); it != node_.end() && s.size() < kMaxTextInMessage; ++it, ++i) {
      if (i) s += ", ";
      s += child(*it, "", YAML::Mark::null_mark()).text();
    }
    s += "]";
  } else {
    s = "{";
    std::size_t i = 0;
    for (const auto& kv : node_) {
      if (s.size() >= kMaxTextInMessage) break;
      if (i++) s += ", ";
      s += child(kv.first, "", YAML::Mark::null_mark()).text() + ": " +
           child(kv.second, "", YAML::Mark::null_mark()).text();
    }
    s += "}";
  }
  return shorten(s);
}

std::string YamlValue::kind_name() const {
  if (!node_.IsDefined() || node_.IsNull()) return "an empty value (null)";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a list";
  if (!is_plain_scalar()) return "a string";
  double d;
  bool oor, b;
  if (parse_double(node_.Scalar(), d, oor)) return "a number";
  if (is_bool_word(node_.Scalar(), b)) return "a bool";
  return "a string";
}

std::string YamlValue::kind_and_text() const {
  if (!node_.IsDefined() || node_.IsNull()) return kind_name();
  return kind_name() + " " + text();
}

void YamlValue::expect_map() const {
  if (!node_.IsMap()) fail("expected a map (key: value entries), got " + kind_and_text());
}

void YamlValue::expect_sequence() const {
  if (!node_.IsSequence()) fail("expected a list, got " + kind_and_text());
}

std::vector<std::pair<std::string, YamlValue>> YamlValue::entries() const {
  expect_map();
  std::vector<std::pair<std::string, YamlValue>> out;
  std::set<std::string> seen;
  std::vector<std::pair<std::string, int>> lines;  // key → its 1-based line, in file order
  for (const auto& kv : node_) {
    const YAML::Node key = kv.first;
    const std::string key_text = key.IsScalar() ? key.Scalar() : std::string();
    const std::string child_path = path_.empty() ? key_text : path_ + "." + key_text;
    if (!key.IsScalar())
      throw InputError(location_of(*file_, key.Mark(), path_),
                       "keys must be plain strings, got " + child(key, "", {}).kind_and_text());
    if (!seen.insert(key_text).second) {
      // Find the first occurrence for the message.
      int first_line = 0;
      for (const auto& [k, line] : lines)
        if (k == key_text) {
          first_line = line;
          break;
        }
      throw InputError(location_of(*file_, key.Mark(), child_path),
                       "duplicate key '" + escape(key_text) + "' (first given on line " +
                           std::to_string(first_line) + ")");
    }
    lines.emplace_back(key_text, key.Mark().line + 1);
    out.emplace_back(key_text, child(kv.second, child_path, key.Mark()));
  }
  return out;
}

void YamlValue::check_keys(std::initializer_list<std::string_view> allowed) const {
  check_keys_impl(std::vector<std::string_view>(allowed));
}

void YamlValue::check_keys(const std::vector<std::string>& allowed) const {
  check_keys_impl(std::vector<std::string_view>(allowed.begin(), allowed.end()));
}

void YamlValue::check_keys_impl(const std::vector<std::string_view>& allowed) const {
  for (const auto& [key, value] : entries()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string message = "unknown key '" + escape(key) + "'";
    const std::string guess = closest_match(key, allowed);
    if (!guess.empty()) message += " (did you mean '" + guess + "'?)";
    message += "; allowed keys";
    if (!path_.empty()) message += " in '" + path_ + "'";
    message += ": ";
    for (std::size_t i = 0; i < allowed.size(); ++i) message += (i ? ", " : "") + std::string(allowed[i]);
    throw InputError(location_of(*file_, value.key_mark_, value.path_), message);
  }
}

std::optional<YamlValue> YamlValue::find(std::string_view key) const {
  expect_map();
  for (const auto& kv : node_) {
    if (kv.first.IsScalar() && kv.first.Scalar() == key) {
      const std::string child_path = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
      return child(kv.second, child_path, kv.first.Mark());
    }
  }
  return std::nullopt;
}

YamlValue YamlValue::require(std::string_view key) const {
  if (auto v = find(key)) return *v;
  SourceLocation at = where();
  at.key_path = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  throw InputError(at, "missing required key '" + std::string(key) + "'" +
                           (path_.empty() ? std::string(" at the top level") : " in '" + path_ + "'"));
}

std::vector<YamlValue> YamlValue::elements(std::size_t min_size, std::size_t max_size) const {
  expect_sequence();
  const std::size_t n = node_.size();
  if (n < min_size || n > max_size) {
    std::string want;
    if (min_size == max_size) want = "exactly " + std::to_string(min_size);
    else if (max_size == std::numeric_limits<std::size_t>::max()) want = "at least " + std::to_string(min_size);
    else want = std::to_string(min_size) + " to " + std::to_string(max_size);
    fail("expected a list of " + want + " elements, got " + std::to_string(n) + ": " + text());
  }
  std::vector<YamlValue> out;
  out.reserve(n);
  std::size_t i = 0;
  for (auto it = node_.begin(); it != node_.end(); ++it, ++i)
    out.push_back(child(*it, path_ + "[" + std::to_string(i) + "]", YAML::Mark::null_mark()));
  return out;
}

double YamlValue::as_double(const NumberRange& range) const {
  if (!node_.IsScalar()) fail("expected a number, got " + kind_and_text());
  const std::string& s = node_.Scalar();
  if (!is_plain_scalar()) fail("expected a number, got a string " + text() + " (remove the quotes)");
  if (is_non_finite_word(s)) fail("expected a finite number, got " + s);
  bool b;
  if (is_bool_word(s, b)) fail("expected a number, got a bool " + s);
  double v = 0.0;
  bool out_of_range = false;
  if (!parse_double(s, v, out_of_range)) fail("expected a number, got " + text());
  if (out_of_range || !std::isfinite(v)) fail("number out of the range of a double (not finite), got " + text());
  if (!range.contains(v)) fail("must be " + range.describe() + ", got " + text());
  return v;
}

std::int64_t YamlValue::as_int(std::int64_t lo, std::int64_t hi) const {
  if (!node_.IsScalar()) fail("expected an integer, got " + kind_and_text());
  if (!is_plain_scalar()) fail("expected an integer, got a string " + text() + " (remove the quotes)");
  std::string_view s = node_.Scalar();
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ptr != s.data() + s.size() || ec == std::errc::invalid_argument)
    fail("expected an integer (digits only, no fraction or exponent), got " + text());
  if (ec == std::errc::result_out_of_range || v < lo || v > hi)
    fail("must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + text());
  return v;
}

std::uint64_t YamlValue::as_uint64() const {
  if (!node_.IsScalar()) fail("expected a non-negative integer, got " + kind_and_text());
  if (!is_plain_scalar())
    fail("expected a non-negative integer, got a string " + text() + " (remove the quotes)");
  std::string_view s = node_.Scalar();
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (!s.empty() && s[0] == '-') fail("must be a non-negative integer, got " + text());
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ptr != s.data() + s.size() || ec == std::errc::invalid_argument)
    fail("expected a non-negative integer (digits only), got " + text());
  if (ec == std::errc::result_out_of_range) fail("must be an integer in [0, 2^64 - 1], got " + text());
  return v;
}

bool YamlValue::as_bool() const {
  if (!node_.IsScalar()) fail("expected true or false, got " + kind_and_text());
  bool v = false;
  if (!is_plain_scalar() || !is_bool_word(node_.Scalar(), v)) fail("expected true or false, got " + text());
  return v;
}

std::string YamlValue::as_string(std::size_t max_length, bool allow_empty) const {
  if (!node_.IsScalar()) fail("expected a string, got " + kind_and_text());
  const std::string& s = node_.Scalar();
  if (s.empty() && !allow_empty) fail("must not be empty, got \"\"");
  if (s.size() > max_length)
    fail("string of " + std::to_string(s.size()) + " bytes is longer than the limit of " +
         std::to_string(max_length) + ": " + text());
  for (unsigned char ch : s)
    if (ch < 0x20 || ch == 0x7f) fail("string contains a control character: " + text());
  return s;
}

Vec2 YamlValue::as_vec2(const NumberRange& range) const {
  if (!node_.IsSequence() || node_.size() != 2)
    fail("expected a list of two numbers [a, b], got " + kind_and_text());
  const auto e = elements(2, 2);
  return {e[0].as_double(range), e[1].as_double(range)};
}

std::vector<double> YamlValue::as_double_list(const NumberRange& range, std::size_t max_size) const {
  if (!node_.IsSequence()) fail("expected a list of numbers, got " + kind_and_text());
  std::vector<double> out;
  for (const YamlValue& e : elements(0, max_size)) out.push_back(e.as_double(range));
  return out;
}

}  // namespace occnav
