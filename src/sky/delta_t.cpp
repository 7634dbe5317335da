#include "sky/delta_t.h"

#include <string>

#include "core/input_error.h"
#include "core/number_format.h"

namespace urbanray::sky {
namespace {

// c0 + c1 t + c2 t^2 + ... by Horner's rule.
template <int N>
double polynomial(double t, const double (&c)[N]) {
  double value = c[N - 1];
  for (int i = N - 2; i >= 0; --i) value = value * t + c[i];
  return value;
}

// The long-term parabola (Morrison & Stephenson 2004) used before -500 and after 2150.
double long_term(double year) {
  const double u = (year - 1820.0) / 100.0;
  return -20.0 + 32.0 * u * u;
}

}  // namespace

double delta_t_s(double y) {
  if (!(y >= kDeltaTFirstYear && y <= kDeltaTLastYear)) {
    throw InputError("year " + format_number(y) +
                     ": no ΔT (TT - UT) formula; Espenak & Meeus (2006) cover -1999..3000; "
                     "give ΔT explicitly (--delta-t S)");
  }
  // Espenak & Meeus (2006), one expression per interval; u in centuries, t in years.
  if (y < -500.0) return long_term(y);
  if (y < 500.0) {
    const double u = y / 100.0;
    return polynomial(
        u, {10583.6, -1014.41, 33.78311, -5.952053, -0.1798452, 0.022174192, 0.0090316521});
  }
  if (y < 1600.0) {
    const double u = (y - 1000.0) / 100.0;
    return polynomial(
        u, {1574.2, -556.01, 71.23472, 0.319781, -0.8503463, -0.005050998, 0.0083572073});
  }
  if (y < 1700.0) {
    const double t = y - 1600.0;
    return polynomial(t, {120.0, -0.9808, -0.01532, 1.0 / 7129.0});
  }
  if (y < 1800.0) {
    const double t = y - 1700.0;
    return polynomial(t, {8.83, 0.1603, -0.0059285, 0.00013336, -1.0 / 1174000.0});
  }
  if (y < 1860.0) {
    const double t = y - 1800.0;
    return polynomial(t, {13.72, -0.332447, 0.0068612, 0.0041116, -0.00037436, 0.0000121272,
                          -0.0000001699, 0.000000000875});
  }
  if (y < 1900.0) {
    const double t = y - 1860.0;
    return polynomial(t, {7.62, 0.5737, -0.251754, 0.01680668, -0.0004473624, 1.0 / 233174.0});
  }
  if (y < 1920.0) {
    const double t = y - 1900.0;
    return polynomial(t, {-2.79, 1.494119, -0.0598939, 0.0061966, -0.000197});
  }
  if (y < 1941.0) {
    const double t = y - 1920.0;
    return polynomial(t, {21.20, 0.84493, -0.076100, 0.0020936});
  }
  if (y < 1961.0) {
    const double t = y - 1950.0;
    return polynomial(t, {29.07, 0.407, -1.0 / 233.0, 1.0 / 2547.0});
  }
  if (y < 1986.0) {
    const double t = y - 1975.0;
    return polynomial(t, {45.45, 1.067, -1.0 / 260.0, -1.0 / 718.0});
  }
  if (y < 2005.0) {
    const double t = y - 2000.0;
    return polynomial(t, {63.86, 0.3345, -0.060374, 0.0017275, 0.000651814, 0.00002373599});
  }
  if (y < 2050.0) {
    const double t = y - 2000.0;
    return polynomial(t, {62.92, 0.32217, 0.005589});
  }
  if (y < 2150.0) {
    // Joins the 2005-2050 extrapolation to the long-term parabola continuously at 2150.
    return long_term(y) - 0.5628 * (2150.0 - y);
  }
  return long_term(y);
}

}  // namespace urbanray::sky
