// Numbers as text: the one formatter for every table, report, CSV, JSON text and message occnav
// writes. Each function states its output exactly; the variants exist because each place keeps
// the text it has always written (a baseline or a table compares them byte for byte).
//
// Rounding (format_fixed, format_general, format_percent): the exact binary value of the double is
// rounded to the nearest representable decimal, ties to even, as glibc's printf does. So 0.125 ->
// "0.12" (an exact tie) but 0.375 -> "0.38", and 2.675 -> "2.67" (the double is 2.67499999...).
// Signs: -0.0, and a negative number that rounds to zero, keep their minus ("-0.00", "-0").
#pragma once

#include <string>

namespace occnav {

// How a non-finite value (NaN, +inf, -inf) is written.
enum class NonFinite {
  c_printf,  // as C's printf: "nan" ("-nan" when the sign bit is set), "inf", "-inf"
  na,        // "n/a" for all three
  empty,     // "" for all three
};

// `v` with exactly `decimals` (>= 0) digits after the point, printf "%.*f": 3.14159, 2 -> "3.14";
// 1234.5, 0 -> "1234" (tie to even); 1e20, 1 -> "100000000000000000000.0".
std::string format_fixed(double v, int decimals, NonFinite non_finite = NonFinite::c_printf);

// `v` with `significant` (>= 1) significant digits, printf "%.*g": fixed notation when the
// decimal exponent X of the rounded value satisfies -4 <= X < significant, else "d.ddde+XX" (at
// least two exponent digits); trailing zeros and a trailing point dropped. 0.0001234, 4 ->
// "0.0001234"; 123456, 4 -> "1.235e+05"; 2.5, 6 -> "2.5"; -0.0 -> "-0".
std::string format_general(double v, int significant, NonFinite non_finite = NonFinite::c_printf);

// 100 * `fraction` as format_fixed(.., decimals, non_finite), then "%": 0.25 -> "25%"; 0.125 ->
// "12%" (12.5 ties to even); NaN -> "nan%" with NonFinite::c_printf, "n/a" or "" (no "%") with
// the others.
std::string format_percent(double fraction, int decimals = 0, NonFinite non_finite = NonFinite::c_printf);

// The shortest "%.Ng" text (N = 1..17, the smallest that works) that strtod reads back to exactly
// `v`: 0.1 -> "0.1", 100000 -> "1e+05", 1.5 -> "1.5", 1.0/3 -> "0.3333333333333333" (16 digits),
// 0.1 + 0.2 -> "0.30000000000000004" (17); NaN, inf as NonFinite::c_printf. Used for parameter
// values (ParamSet text).
std::string format_roundtrip_g(double v);

// The shortest text that reads back to exactly `v`, for scenario and suite files and messages:
// whole numbers with |v| < 1e15 in plain notation ("100000", "-3"; -0.0 -> "0"), other values as
// std::to_chars' shortest form ("0.1", "1e-07", "1e+20", "1.5"); "nan" (whatever its sign),
// "inf", "-inf".
std::string format_number(double v);

}  // namespace occnav
