// Unit conversions used at the edges (scenario files, NESC CSV, CLI). core/
// works in SI; these factors are exact by definition unless noted.
#pragma once

namespace sixdof::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kFtToM = 0.3048;                  // exact (international foot)
inline constexpr double kMToFt = 1.0 / kFtToM;
inline constexpr double kSlugToKg = 0.45359237 * 9.80665 / 0.3048;  // exact: lbf / (ft/s^2)
inline constexpr double kLbfToN = 4.4482216152605;        // exact: 0.45359237 kg * 9.80665 m/s^2
inline constexpr double kNmiToM = 1852.0;                 // exact
inline constexpr double kKnotToMPerS = kNmiToM / 3600.0;
inline constexpr double kRankinePerKelvin = 1.8;          // exact
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

// Derived English units in SI.
inline constexpr double kSlugPerFt3ToKgPerM3 = kSlugToKg / (kFtToM * kFtToM * kFtToM);
inline constexpr double kLbfPerFt2ToPa = kLbfToN / (kFtToM * kFtToM);
inline constexpr double kSlugFt2ToKgM2 = kSlugToKg * kFtToM * kFtToM;
inline constexpr double kFtLbfToNm = kLbfToN * kFtToM;
inline constexpr double kFtPerMinToMPerS = kFtToM / 60.0;   // NESC altitudeRateWrtMsl_ft_min
inline constexpr double kKmToM = 1000.0;                    // exact

}  // namespace sixdof::units
