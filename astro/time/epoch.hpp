#pragma once
// UTC epochs, Julian dates and Greenwich mean sidereal time.
// Source: Julian date from the proleptic Gregorian calendar (days-from-civil, [Vallado2013] Alg. 14 gives the
//   same numbers for 1900–2100); GMST: IAU-1982 expression of Aoki et al. (1982), [Vallado2013] Eq. (3-45):
//   GMST = 67310.54841 s + (876600 h + 8640184.812866 s) T + 0.093104 s T² − 6.2e-6 s T³,
//   T = (JD_UT1 − 2451545.0)/36525.
// Frame/units: an Epoch is a UTC instant; durations are SI seconds; angles in rad.
// Validity: UT1 is taken equal to UTC (|UT1 − UTC| < 0.9 s, i.e. < 3.8e-3 deg of Earth angle); leap seconds
//   are not modelled inside a run: "seconds past the epoch" is a uniform scale (DESIGN §3) and conversions
//   back to a calendar treat every day as 86400 s. Years 1900–2100 (the GMST series is fitted to that span).
#include <cstdint>
#include <string>
#include <string_view>

#include "base/result.hpp"

namespace ffsim::astro::time {

inline constexpr double kSecondsPerDay = 86400.0;
inline constexpr double kJdJ2000 = 2451545.0;     // 2000-01-01T12:00:00 (TT; used here on the UTC scale)
inline constexpr double kJdMinusMjd = 2400000.5;  // JD = MJD + 2400000.5
inline constexpr double kDaysPerJulianCentury = 36525.0;
// The span the time models are valid for (the GMST series is fitted to 1900–2100, above): the MJD days of
// 1900-01-01 and 2100-12-31 (recomputed from the proleptic Gregorian calendar, MJD 0 = 1858-11-17). A scenario
// epoch outside it is refused.
inline constexpr std::int64_t kFirstModelledMjd = 15020;
inline constexpr std::int64_t kLastModelledMjd = 88433;

// A broken-down UTC calendar date and time.
struct CalendarUtc {
  int year = 2000;
  int month = 1;  // 1..12
  int day = 1;    // 1..31
  int hour = 0;
  int minute = 0;
  double second = 0.0;  // [0, 60)
};

// A UTC instant, held as a whole Modified Julian Day plus seconds of that day, so sub-microsecond resolution
// is kept for centuries (a single double JD resolves only ~20 µs).
class Epoch {
 public:
  Epoch() = default;  // 2000-01-01T00:00:00Z

  // "YYYY-MM-DDTHH:MM:SS[.fff]Z" (a trailing "+00:00" is accepted for "Z"). Anything else is a parse_error.
  static Result<Epoch> parse_iso8601(std::string_view text);
  // Calendar fields are range-checked (month, day of that month, hour < 24, minute < 60, 0 <= second < 60).
  static Result<Epoch> from_calendar(const CalendarUtc& cal);
  static Epoch from_mjd(std::int64_t mjd_day, double seconds_of_day);
  // JD split as (day, fraction) for precision; jd_day + jd_fraction is the Julian date.
  static Epoch from_julian_date(double jd_day, double jd_fraction = 0.0);

  std::int64_t mjd_day() const { return mjd_day_; }
  double seconds_of_day() const { return sec_of_day_; }
  double julian_date() const;  // one double: ~20 µs resolution
  double mjd() const;
  double days_since_j2000() const;  // JD − 2451545.0, computed without cancellation
  double julian_centuries_since_j2000() const { return days_since_j2000() / kDaysPerJulianCentury; }

  Epoch plus_seconds(double dt_s) const;
  double seconds_since(const Epoch& ref) const;  // this − ref, in s

  CalendarUtc to_calendar() const;
  std::string to_iso8601() const;  // millisecond precision, "…Z"

  friend bool operator==(const Epoch& a, const Epoch& b) = default;

 private:
  std::int64_t mjd_day_ = 51544;  // 2000-01-01
  double sec_of_day_ = 0.0;       // normalised to [0, 86400)
};

// Greenwich mean sidereal time (IAU-82, [Vallado2013] Eq. 3-45) at an epoch taken as UT1, in [0, 2π) rad.
double gmst_rad(const Epoch& ut1);

}  // namespace ffsim::astro::time
