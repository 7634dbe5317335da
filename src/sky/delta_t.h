// ΔT = TT - UT in seconds, for when the user gives none: the polynomial expressions of
// F. Espenak and J. Meeus, "Polynomial Expressions for Delta T", NASA Goddard Space Flight
// Center (2006; part of the Five Millennium Canon of Solar Eclipses, NASA/TP-2006-214141).
// They fit the historical record (Morrison & Stephenson 2004) up to 2005 and extrapolate after;
// their uncertainty grows from ~0.1 s around 2000 to ~1 s by 2020 and minutes in antiquity.
#pragma once

namespace urbanray::sky {

// Years the expressions cover: -1999 to +3000.
inline constexpr double kDeltaTFirstYear = -1999.0;
inline constexpr double kDeltaTLastYear = 3000.0;

// decimal_year: year + (month - 0.5) / 12, as in Espenak & Meeus (sky/local_time.h:
// decimal_year). Throws urbanray::InputError outside [kDeltaTFirstYear, kDeltaTLastYear].
double delta_t_s(double decimal_year);

}  // namespace urbanray::sky
