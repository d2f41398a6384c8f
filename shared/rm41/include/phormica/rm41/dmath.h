// Deterministic elementary functions for code whose results must be bit-identical on every target
// (host x86-64, the Overo's ARMv7 under qemu-arm or on the robot) and for every libm build (glibc
// picks trigonometry variants at run time by CPU features). Only +, -, *, /, the IEEE 754
// correctly rounded square root, exact conversions, fmod (exact by definition) and ldexp (exact
// scaling) are used, so the results depend on nothing but IEEE 754 binary64 arithmetic in
// round-to-nearest mode, with no contraction into fused multiply-adds (the robot-code flags add
// -ffp-contract=off; callers that inline these headers must build with it too).
//
// Algorithms (docs/interpreter.md, "Deterministic math"). Errors are the largest observed over 2e6
// arguments against x86-64 long double references (glibc sinl, cosl, expl, atan2l); the test
// shared/rm41/tests/dmath_test.cpp checks the distance to glibc's double functions.
//   sin, cos   Cody-Waite reduction by pi/2 with a 3-part constant (33 + 33 + 53 bits), exact for
//              |x| <= 2^19 * pi/2, keeping the reduced argument as hi + lo; beyond that the
//              argument is first reduced with fmod by the double nearest 2*pi (deterministic, but
//              the absolute error grows like |x| * 2.5e-17). Taylor polynomials on [-pi/4, pi/4]
//              (sin to x^17, cos to x^18) with the small terms summed before the last rounding.
//              Max error 1.41 ulp.
//   atan2      octant reduction to t in [0, 1], the identity atan(t) = atan(c) + atan((t - c) /
//              (1 + t c)) with c = i/8 nearest t and a table of atan(i/8), and the Taylor series of
//              atan to u^15 on |u| <= 1/16. IEEE 754 special cases (signed zeros, infinities, NaN)
//              as C99 Annex F. Max error 2.67 ulp.
//   exp        Cody-Waite reduction by ln 2 (40 + 53 bits), Taylor polynomial to r^13 on
//              |r| <= ln(2)/2, ldexp. Overflow gives +inf (x > 709.78), underflow 0 (x < -745.13),
//              subnormal results are rounded once by ldexp. Max error 1.17 ulp.
//   sincos_f32 the same reduction (without the hi + lo refinement, and rounding k with the
//              1.5 * 2^52 trick, branch-free) with shorter polynomials (truncation below 1e-10
//              relative), rounded once to float: max error 0.50 ulp of float.
//   other *_f32: the double function rounded once to float.
//
// The functions require binary64 `double`. They compile on targets with a 32-bit double (the
// avr-gcc 16-bit check) but are then not accurate; no robot code on such a target uses them.
#ifndef PHORMICA_RM41_DMATH_H
#define PHORMICA_RM41_DMATH_H

#include <math.h>
#include <stdint.h>

#include "phormica/rm41/compat.h"

namespace phormica {
namespace rm41 {
namespace dmath {

PHORMICA_NODISCARD double sin(double x);
PHORMICA_NODISCARD double cos(double x);
// Both at once (one argument reduction). NaN or infinite x gives NaN for both.
void sincos(double x, double& s, double& c);

// Angle of (x, y) in [-pi, pi], with atan2's usual signed-zero conventions.
PHORMICA_NODISCARD double atan2(double y, double x);

PHORMICA_NODISCARD double exp(double x);

// IEEE 754 correctly rounded (the one libm function whose result the standard fixes exactly).
PHORMICA_NODISCARD double sqrt(double x);

// Single-precision results: computed in double and rounded once. sincos_f32 is inline below (it
// runs once per camera blob per control step); NaN or infinite x gives NaN for both.
inline void sincos_f32(float x, float& s, float& c);
PHORMICA_NODISCARD float atan2_f32(float y, float x);
PHORMICA_NODISCARD float exp_f32(float x);
PHORMICA_NODISCARD float sqrt_f32(float x);

// Length of (x, y) computed in double, so that it is zero only for the zero vector (no underflow
// of x * x for tiny float components) and never smaller than |x| or |y|. Inline: the behaviours
// take it for every goal on every control step.
PHORMICA_NODISCARD inline double length(float x, float y) {
  const double xd = static_cast<double>(x);
  const double yd = static_cast<double>(y);
  return ::sqrt(xd * xd + yd * yd);
}

// --- sincos_f32 ---------------------------------------------------------------------------------
namespace detail {

constexpr double kTwoOverPi = 0.6366197723675814;
// pi/2 = part1 + part2 + part3 (+ 1e-37): 33, 33 and 53 significant bits, so that k * part1 and
// k * part2 are exact for |k| <= 2^19.
constexpr double kPio2Part1 = 1.5707963267341256;     // 0x1.921fb544p+0
constexpr double kPio2Part2 = 6.077100506303966e-11;  // 0x1.0b4611a6p-34
constexpr double kPio2Part3 = 2.0222662487959506e-21;
constexpr double kExactReductionLimit = 823549.6;  // 2^19 * pi/2, rounded down
// Adding and subtracting 1.5 * 2^52 rounds a double of magnitude below 2^51 to the nearest
// integer (ties to even, symmetric in sign) with no branch and no libm call.
constexpr double kRoundMagic = 6755399441055744.0;
// (+1, -1) by the sign bit of a quadrant count.
constexpr double kSigns[2] = {1.0, -1.0};

// Out of line: |x| above the exact reduction limit (fmod first) and NaN or infinite x.
void sincos_f32_slow(float x, float& s, float& c);

// sin and cos on |r| <= pi/4 + 1e-9, Taylor to r^11 and r^12 (truncation below 1e-10 relative).
// sin is written r * (1 - z p) so that r = -0 gives -0.
inline void sincos_f32_poly(double r, double& sr, double& cr) {
  const double z = r * r;
  double p = 2.505210838544172e-08;    // 1/11!
  p = 2.7557319223985893e-06 - z * p;  // 1/9!
  p = 0.0001984126984126984 - z * p;   // 1/7!
  p = 0.008333333333333333 - z * p;    // 1/5!
  p = 0.16666666666666666 - z * p;     // 1/3!
  sr = r * (1.0 - z * p);
  double q = 2.08767569878681e-09;    // 1/12!
  q = 2.755731922398589e-07 - z * q;  // 1/10!
  q = 2.48015873015873e-05 - z * q;   // 1/8!
  q = 0.001388888888888889 - z * q;   // 1/6!
  q = 0.041666666666666664 - z * q;   // 1/4!
  cr = 1.0 - 0.5 * z + z * z * q;
}

// x = k pi/2 + r, then (sin, cos) of x from those of r by the quadrant k mod 4, without branches:
// quadrant 0 (s, c) = (sr, cr), 1 (cr, -sr), 2 (-sr, -cr), 3 (-cr, sr).
inline void sincos_f32_reduced(double x, float& s, float& c) {
  const double kd = (x * kTwoOverPi + kRoundMagic) - kRoundMagic;
  const uint32_t quadrant = static_cast<uint32_t>(static_cast<int32_t>(kd));
  const double r = ((x - kd * kPio2Part1) - kd * kPio2Part2) - kd * kPio2Part3;
  double pair[2];
  sincos_f32_poly(r, pair[0], pair[1]);
  const uint32_t swap = quadrant & 1u;
  s = static_cast<float>(pair[swap] * kSigns[(quadrant >> 1) & 1u]);
  c = static_cast<float>(pair[swap ^ 1u] * kSigns[((quadrant + 1u) >> 1) & 1u]);
}

}  // namespace detail

inline void sincos_f32(float x, float& s, float& c) {
  const double xd = static_cast<double>(x);
  if (xd <= detail::kExactReductionLimit && xd >= -detail::kExactReductionLimit) {
    detail::sincos_f32_reduced(xd, s, c);
  } else {
    detail::sincos_f32_slow(x, s, c);
  }
}

}  // namespace dmath
}  // namespace rm41
}  // namespace phormica

#endif  // PHORMICA_RM41_DMATH_H
