#include "occnav/core/format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace occnav {

namespace {

// printf with a single double and a precision, any length (1e308 fixed is 309 digits).
std::string printf_double(const char* format, int precision, double v) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, format, precision, v);
  if (n < 0) return "";
  if (static_cast<std::size_t>(n) < sizeof buf) return std::string(buf, static_cast<std::size_t>(n));
  std::vector<char> big(static_cast<std::size_t>(n) + 1);
  std::snprintf(big.data(), big.size(), format, precision, v);
  return std::string(big.data(), static_cast<std::size_t>(n));
}

bool replace_non_finite(double v, NonFinite non_finite, std::string& out) {
  if (std::isfinite(v) || non_finite == NonFinite::c_printf) return false;
  out = non_finite == NonFinite::na ? "n/a" : "";
  return true;
}

}  // namespace

std::string format_fixed(double v, int decimals, NonFinite non_finite) {
  std::string s;
  if (replace_non_finite(v, non_finite, s)) return s;
  return printf_double("%.*f", decimals < 0 ? 0 : decimals, v);
}

std::string format_general(double v, int significant, NonFinite non_finite) {
  std::string s;
  if (replace_non_finite(v, non_finite, s)) return s;
  return printf_double("%.*g", significant < 1 ? 1 : significant, v);
}

std::string format_percent(double fraction, int decimals, NonFinite non_finite) {
  const double percent = 100.0 * fraction;
  std::string s;
  if (replace_non_finite(percent, non_finite, s)) return s;
  return format_fixed(percent, decimals) + "%";
}

std::string format_roundtrip_g(double v) {
  for (int prec = 1; prec <= 17; ++prec) {
    std::string s = printf_double("%.*g", prec, v);
    if (std::strtod(s.c_str(), nullptr) == v) return s;
  }
  return printf_double("%.*g", 17, v);  // NaN: never equal to itself
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Whole numbers in plain notation ("100000", not "1e+05"); they read back exactly.
  if (v == std::floor(v) && std::abs(v) < 1e15) return v == 0.0 ? std::string("0") : printf_double("%.*f", 0, v);
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) return std::to_string(v);
  return std::string(buf, ptr);
}

}  // namespace occnav
