#include "occnav/planning/params.hpp"

#include <cmath>
#include <sstream>

#include "occnav/core/format.hpp"

namespace occnav {

namespace {

// A decimal number only: strtod would also read hexadecimal ("0x10"), "inf" and "nan".
bool parse_double(const std::string& t, double& out) {
  if (t.empty()) return false;
  const std::string body = t.substr(0, t.find_last_not_of(' ') + 1);
  if (body.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  while (end && *end == ' ') ++end;
  return end && *end == '\0';
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

const char* kind_name(ParamKind k) {
  switch (k) {
    case ParamKind::kNumber: return "number";
    case ParamKind::kInteger: return "integer";
    case ParamKind::kBool: return "bool";
    case ParamKind::kList: return "list";
    case ParamKind::kChoice: return "choice";
  }
  return "?";
}

std::string to_text(const ParamValue& v) {
  if (const double* d = std::get_if<double>(&v)) return format_roundtrip_g(*d);
  if (const auto* l = std::get_if<std::vector<double>>(&v)) {
    std::string s = "[";
    for (std::size_t i = 0; i < l->size(); ++i) s += (i ? ", " : "") + format_roundtrip_g((*l)[i]);
    return s + "]";
  }
  return std::get<std::string>(v);
}

ParamSet::ParamSet(std::vector<ParamDecl> decls) : decls_(std::move(decls)) {
  for (const auto& d : decls_) {
    OCCNAV_DEMAND(!values_.count(d.key));
    values_[d.key] = d.default_value;
  }
}

bool ParamSet::has(const std::string& key) const { return values_.count(key) != 0; }

const ParamDecl& ParamSet::decl(const std::string& key) const {
  for (const auto& d : decls_)
    if (d.key == key) return d;
  throw InternalError("undeclared planner parameter '" + key + "'");
}

void ParamSet::set(const std::string& key, const ParamValue& value, const SourceLocation& where) {
  SourceLocation loc = where;
  if (loc.key_path.empty()) loc.key_path = key;
  if (!has(key)) {
    std::string known;
    for (const auto& d : decls_) known += (known.empty() ? "" : ", ") + d.key;
    throw InputError(loc, "unknown planner parameter '" + key + "' (known: " + known + ")");
  }
  const ParamDecl& d = decl(key);
  const std::string shown = to_text(value);
  auto check_range = [&](double x) {
    if (!std::isfinite(x) || x < d.min || x > d.max)
      throw InputError(loc, "value " + format_roundtrip_g(x) + " out of range [" + format_roundtrip_g(d.min) + ", " +
                                format_roundtrip_g(d.max) + "]" + (d.unit.empty() ? "" : " " + d.unit));
  };
  switch (d.kind) {
    case ParamKind::kNumber:
    case ParamKind::kInteger:
    case ParamKind::kBool: {
      const double* x = std::get_if<double>(&value);
      if (!x) throw InputError(loc, "expected a number, got '" + shown + "'");
      if (d.kind == ParamKind::kInteger && std::floor(*x) != *x)
        throw InputError(loc, "expected a whole number, got '" + shown + "'");
      if (d.kind == ParamKind::kBool && *x != 0.0 && *x != 1.0)
        throw InputError(loc, "expected true or false, got '" + shown + "'");
      check_range(*x);
      break;
    }
    case ParamKind::kList: {
      const auto* l = std::get_if<std::vector<double>>(&value);
      if (!l) {
        if (const double* x = std::get_if<double>(&value)) {  // a single number is a one-entry list
          check_range(*x);
          values_[key] = std::vector<double>{*x};
          return;
        }
        throw InputError(loc, "expected a list of numbers, got '" + shown + "'");
      }
      for (double x : *l) check_range(x);
      break;
    }
    case ParamKind::kChoice: {
      const auto* s = std::get_if<std::string>(&value);
      bool ok = false;
      if (s)
        for (const auto& c : d.choices) ok = ok || c == *s;
      if (!ok) {
        std::string cs;
        for (const auto& c : d.choices) cs += (cs.empty() ? "" : ", ") + c;
        throw InputError(loc, "value '" + shown + "' is not one of: " + cs);
      }
      break;
    }
  }
  values_[key] = value;
}

void ParamSet::set_from_text(const std::string& key, const std::string& text_in, const SourceLocation& where) {
  const std::string text = trim(text_in);
  double x;
  if (text == "true" || text == "false") {
    if (has(key) && decl(key).kind != ParamKind::kBool) {
      SourceLocation loc = where;
      if (loc.key_path.empty()) loc.key_path = key;
      throw InputError(loc, "expected a number, got '" + text + "' (true/false only for on/off parameters)");
    }
    set(key, ParamValue(text == "true" ? 1.0 : 0.0), where);
  } else if (parse_double(text, x)) {
    set(key, ParamValue(x), where);
  } else if (!text.empty() && text.front() == '[' && text.back() == ']') {
    std::vector<double> list;
    std::stringstream ss(text.substr(1, text.size() - 2));
    std::string item;
    while (std::getline(ss, item, ',')) {
      item = trim(item);
      if (item.empty() && list.empty() && ss.eof()) break;
      if (!parse_double(item, x)) {
        SourceLocation loc = where;
        if (loc.key_path.empty()) loc.key_path = key;
        throw InputError(loc, "'" + item + "' in list '" + text + "' is not a number");
      }
      list.push_back(x);
    }
    set(key, ParamValue(list), where);
  } else {
    set(key, ParamValue(text), where);
  }
}

void ParamSet::check_relations() const { check_relations({}); }

void ParamSet::check_relations(const std::map<std::string, SourceLocation>& set_at) const {
  if (!has("horizon_steps")) return;
  const double horizon = number("horizon_steps");
  for (const char* k : {"consensus_steps", "trunk_steps", "warm_start_shift"})
    if (has(k) && number(k) > horizon) {
      const std::string message = "planner parameter '" + std::string(k) + "' = " + std::to_string(integer(k)) +
                                  " is above the horizon (horizon_steps = " + std::to_string(integer("horizon_steps")) +
                                  "); it must be at most that";
      // Named at the place that set the step count, else at the one that shortened the horizon.
      auto at = set_at.find(k);
      if (at == set_at.end()) at = set_at.find("horizon_steps");
      if (at != set_at.end()) throw InputError(at->second, message);
      throw InputError(message);
    }
}

double ParamSet::number(const std::string& key) const { return std::get<double>(values_.at(decl(key).key)); }
int ParamSet::integer(const std::string& key) const { return static_cast<int>(number(key)); }
bool ParamSet::boolean(const std::string& key) const { return number(key) != 0.0; }
const std::vector<double>& ParamSet::list(const std::string& key) const {
  return std::get<std::vector<double>>(values_.at(decl(key).key));
}
const std::string& ParamSet::choice(const std::string& key) const {
  return std::get<std::string>(values_.at(decl(key).key));
}

std::vector<std::pair<std::string, ParamValue>> ParamSet::values() const {
  std::vector<std::pair<std::string, ParamValue>> out;
  for (const auto& d : decls_) out.emplace_back(d.key, values_.at(d.key));
  return out;
}

ParamSet resolve_param_layers(std::vector<ParamDecl> decls, const std::vector<ParamLayer>& layers) {
  ParamSet params(std::move(decls));
  std::map<std::string, SourceLocation> set_at;  // the place that set each key last
  for (const ParamLayer& layer : layers)
    for (const ParamLayer::Entry& e : layer.entries) {
      if (layer.skip_unknown && !params.has(e.key)) continue;
      if (e.value) params.set(e.key, *e.value, e.where);
      else params.set_from_text(e.key, e.text, e.where);
      set_at[e.key] = e.where;
      if (set_at[e.key].key_path.empty()) set_at[e.key].key_path = e.key;
    }
  params.check_relations(set_at);
  return params;
}

}  // namespace occnav
