// Deterministic elementary functions; algorithms and error bounds in dmath.h. Constants are values
// of mathematical quantities (pi/2 split into parts, ln 2, 1/n!, atan(i/8)) computed with 300-bit
// arithmetic (mpmath) and rounded to the nearest double; the split parts have trailing zero bits
// so that k times them is exact.
#include "phormica/rm41/dmath.h"

#include <math.h>
#include <stdint.h>

namespace phormica {
namespace rm41 {
namespace dmath {
namespace {

// The split of pi/2, 2/pi and the reduction limit are in dmath.h (detail), shared with the inline
// sincos_f32.
using detail::kExactReductionLimit;
using detail::kPio2Part1;
using detail::kPio2Part2;
using detail::kPio2Part3;
using detail::kRoundMagic;
using detail::kSigns;
using detail::kTwoOverPi;
constexpr double kTwoPi = 6.283185307179586;

constexpr double kPio2Hi = 1.5707963267948966;
constexpr double kPio2Lo = 6.123233995736766e-17;
constexpr double kPiHi = 3.141592653589793;
constexpr double kPiLo = 1.2246467991473532e-16;
constexpr double kPio4 = 0.7853981633974483;
constexpr double kThreePio4 = 2.356194490192345;

// atan(i / 8), i = 0..8.
constexpr double kAtanEighths[9] = {
    0.0,
    0.12435499454676144,
    0.24497866312686414,
    0.35877067027057225,
    0.4636476090008061,
    0.5585993153435624,
    0.6435011087932844,
    0.7188299996216245,
    0.7853981633974483,
};

constexpr double kInvLn2 = 1.4426950408889634;
constexpr double kLn2Hi = 0.6931471805592082;  // 0x1.62e42fefa2p-1, 40 bits
constexpr double kLn2Lo = 7.371002565167799e-13;
constexpr double kExpOverflow = 709.782712893384;     // ln(DBL_MAX)
constexpr double kExpUnderflow = -745.1332191019412;  // ln(2^-1075): below it exp rounds to 0

// 1/n! for n = 0..18.
constexpr double kInvFact[19] = {
    1.0,
    1.0,
    0.5,
    0.16666666666666666,
    0.041666666666666664,
    0.008333333333333333,
    0.001388888888888889,
    0.0001984126984126984,
    2.48015873015873e-05,
    2.7557319223985893e-06,
    2.755731922398589e-07,
    2.505210838544172e-08,
    2.08767569878681e-09,
    1.6059043836821613e-10,
    1.1470745597729725e-11,
    7.647163731819816e-13,
    4.779477332387385e-14,
    2.8114572543455206e-15,
    1.5619206968586225e-16,
};

bool is_finite(double x) {
  return x - x == 0.0;
}

int32_t round_to_int(double x) {
  return static_cast<int32_t>(x >= 0.0 ? x + 0.5 : x - 0.5);
}

// x = k * pi/2 + r with |r| <= pi/4 (plus rounding); x finite. r = hi + lo: hi is the rounded
// value, lo the rounding error of the last subtraction plus the third part of pi/2.
struct Reduced {
  double hi;
  double lo;
  uint32_t quadrant;
};

Reduced reduce_pio2(double x) {
  if (x > kExactReductionLimit || x < -kExactReductionLimit) {
    x = ::fmod(x, kTwoPi);
  }
  const double kd = (x * kTwoOverPi + kRoundMagic) - kRoundMagic;
  const int32_t k = static_cast<int32_t>(kd);
  const double t = x - kd * kPio2Part1;  // exact: k * part1 is exact and close to x
  const double w = kd * kPio2Part2;      // exact
  const double hi = t - w;
  const double lo = ((t - hi) - w) - kd * kPio2Part3;
  return Reduced{hi, lo, static_cast<uint32_t>(k) & 3u};
}

// sin(r + lo), |r| <= pi/4, |lo| tiny: r - r^3/3! + ... + r^17/17! + lo * cos r, the small terms
// summed before the single rounding of the final addition.
double sin_poly(double r, double lo) {
  const double z = r * r;
  double p = kInvFact[17];
  p = kInvFact[15] - z * p;
  p = kInvFact[13] - z * p;
  p = kInvFact[11] - z * p;
  p = kInvFact[9] - z * p;
  p = kInvFact[7] - z * p;
  p = kInvFact[5] - z * p;
  p = kInvFact[3] - z * p;
  return r + (lo * (1.0 - 0.5 * z) - r * z * p);
}

// cos(r + lo), |r| <= pi/4: 1 - r^2/2! + ... + r^18/18! - lo * r; 1 - r^2/2 is split into its
// rounded value and its exact rounding error, which joins the small terms.
double cos_poly(double r, double lo) {
  const double z = r * r;
  double p = kInvFact[18];
  p = kInvFact[16] - z * p;
  p = kInvFact[14] - z * p;
  p = kInvFact[12] - z * p;
  p = kInvFact[10] - z * p;
  p = kInvFact[8] - z * p;
  p = kInvFact[6] - z * p;
  p = kInvFact[4] - z * p;
  const double half_z = 0.5 * z;
  const double head = 1.0 - half_z;
  const double head_error = (1.0 - head) - half_z;
  return head + (head_error + (z * z * p - r * lo));
}

// Rotates (sin r, cos r) by quadrant * pi/2 (see detail::sincos_f32_reduced), branch-free.
void by_quadrant(uint32_t quadrant, double sr, double cr, double& s, double& c) {
  const double pair[2] = {sr, cr};
  const uint32_t swap = quadrant & 1u;
  s = pair[swap] * kSigns[(quadrant >> 1) & 1u];
  c = pair[swap ^ 1u] * kSigns[((quadrant + 1u) >> 1) & 1u];
}

// atan u for |u| <= 1/16: u - u^3/3 + ... + u^15/15 (next term below 2e-22).
double atan_poly(double u) {
  const double z = u * u;
  double p = 1.0 / 15.0;
  p = 1.0 / 13.0 - z * p;
  p = 1.0 / 11.0 - z * p;
  p = 1.0 / 9.0 - z * p;
  p = 1.0 / 7.0 - z * p;
  p = 1.0 / 5.0 - z * p;
  p = 1.0 / 3.0 - z * p;
  return u - u * z * p;
}

// atan t for 0 <= t <= 1.
double atan_unit(double t) {
  const int32_t i = round_to_int(t * 8.0);
  const double c = static_cast<double>(i) * 0.125;
  const double u = (t - c) / (1.0 + t * c);
  return kAtanEighths[i] + atan_poly(u);
}

bool sign_bit(double x) {
  return ::copysign(1.0, x) < 0.0;
}

// Angle of (x, y) for ay = |y|, ax = |x| (either may be infinite), in [0, pi]; `reflect` when x
// is negative or -0. Each branch adds the small terms last so that pi/2 and pi come out exact.
double upper_half_angle(double ax, double ay, bool reflect) {
  if (!is_finite(ax) && !is_finite(ay)) return reflect ? kThreePio4 : kPio4;
  if (ay > ax) {
    const double a = atan_unit(ax / ay);
    return reflect ? (kPio2Hi + a) + kPio2Lo : (kPio2Hi - a) + kPio2Lo;
  }
  const double a = ax == 0.0 ? 0.0 : atan_unit(ay / ax);  // ax == 0 here means both zero
  return reflect ? (kPiHi - a) + kPiLo : a;
}

// e^r for |r| <= ln(2)/2 + 1e-12: Taylor to r^13 (next term below 5e-18 relative).
double exp_poly(double r) {
  double p = kInvFact[13];
  for (int n = 12; n >= 0; --n) p = kInvFact[n] + r * p;
  return p;
}

}  // namespace

void sincos(double x, double& s, double& c) {
  if (!is_finite(x)) {
    s = x - x;
    c = s;
    return;
  }
  if (x == 0.0) {  // keeps the sign of zero: sin(-0) = -0
    s = x;
    c = 1.0;
    return;
  }
  const Reduced r = reduce_pio2(x);
  by_quadrant(r.quadrant, sin_poly(r.hi, r.lo), cos_poly(r.hi, r.lo), s, c);
}

double sin(double x) {
  double s = 0.0;
  double c = 0.0;
  sincos(x, s, c);
  return s;
}

double cos(double x) {
  double s = 0.0;
  double c = 0.0;
  sincos(x, s, c);
  return c;
}

double atan2(double y, double x) {
  if (y != y || x != x) return x + y;
  const double ax = x < 0.0 ? -x : x;
  const double ay = y < 0.0 ? -y : y;
  const double angle = upper_half_angle(ax, ay, sign_bit(x));
  return sign_bit(y) ? -angle : angle;
}

double exp(double x) {
  if (x != x) return x;
  if (x > kExpOverflow) return static_cast<double>(INFINITY);
  if (x < kExpUnderflow) return 0.0;
  const int32_t k = round_to_int(x * kInvLn2);
  const double kd = static_cast<double>(k);
  const double r = (x - kd * kLn2Hi) - kd * kLn2Lo;
  return ::ldexp(exp_poly(r), static_cast<int>(k));
}

double sqrt(double x) {
  return ::sqrt(x);
}

namespace detail {

void sincos_f32_slow(float x, float& s, float& c) {
  const double xd = static_cast<double>(x);
  if (!is_finite(xd)) {
    s = x - x;
    c = s;
    return;
  }
  sincos_f32_reduced(::fmod(xd, kTwoPi), s, c);
}

}  // namespace detail

float atan2_f32(float y, float x) {
  return static_cast<float>(atan2(static_cast<double>(y), static_cast<double>(x)));
}

float exp_f32(float x) {
  return static_cast<float>(exp(static_cast<double>(x)));
}

float sqrt_f32(float x) {
  return static_cast<float>(::sqrt(static_cast<double>(x)));
}

}  // namespace dmath
}  // namespace rm41
}  // namespace phormica
