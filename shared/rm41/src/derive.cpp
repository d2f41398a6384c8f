// Derived RM 4.1 inputs (habanero-modules.md section 1; docs/interpreter.md, "Derived inputs").
#include "phormica/rm41/derive.h"

#include "phormica/rm41/dmath.h"

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace phormica {
namespace rm41 {
namespace {

// (cos, sin) of kProximityAngleRad[i], rounded to float (computed with 200-bit arithmetic; the
// test checks them against libm).
constexpr float kProximityDirection[kProximityCount][2] = {
    {0.9563061f, 0.29236728f},     {0.642769039f, 0.766060054f},   {6.12323426e-17f, 1.0f},
    {-0.866025388f, 0.5f},         {-0.865933776f, -0.500158727f}, {-0.000235607673f, -1.0f},
    {0.643109918f, -0.765773833f}, {0.956575692f, -0.291484088f},
};

// Ground thresholds of RM 4.1 (reference model library): black below 0.1, white above 0.95.
// For float readings, v < 0.1f is the same test as v < 0.1 (0.1f is the float just above 0.1) and
// v > 0.95f the same as v > 0.95 (0.95f is the float just below 0.95).
constexpr float kBlackBelow = 0.1f;
constexpr float kWhiteAbove = 0.95f;
// A window reading is black (white) when more than 10 of its 15 values are.
constexpr uint8_t kMajority = 10;
// Steps 1 and 2 of an episode are recorded as white: see update_ground().
constexpr uint8_t kWhiteStartSteps = 2;

constexpr float kBlobMinCm = static_cast<float>(kBlobMinDistanceCm);
constexpr float kBlobMaxCm = static_cast<float>(kBlobMaxDistanceCm);
// The narrow window |angle| <= 0.26 rad of the reference code. 0.26f is the float just below 0.26,
// so for a float angle a <= 0.26f is the same test as a <= 0.26.
constexpr float kNarrowHalfAngle = 0.26f;

// Readings outside [0, 1] are clamped; NaN proximity reads as 0 (nothing seen). Noisy readings of
// nothing are 0 or a little above at random, so on x86 this is maxss and minss instead of
// branches the processor would mispredict: maxss(v, 0) is v > 0 ? v : 0 (0 for NaN and -0) and
// minss(1, m) is 1 < m ? 1 : m, the expressions below.
float sanitise_proximity(float v) {
#if defined(__SSE__)
  return _mm_cvtss_f32(_mm_min_ss(_mm_set_ss(1.0f), _mm_max_ss(_mm_set_ss(v), _mm_setzero_ps())));
#else
  if (!(v > 0.0f)) return 0.0f;
  return v > 1.0f ? 1.0f : v;
#endif
}

// NaN ground reads as 0.5: neither black nor white.
float sanitise_ground(float v) {
  if (v != v) return 0.5f;
  if (v < 0.0f) return 0.0f;
  return v > 1.0f ? 1.0f : v;
}

// The window's reading from its class totals.
float classify_window(const GroundWindow& window) {
  if (window.black_total > kMajority) return 0.0f;
  if (window.white_total > kMajority) return 1.0f;
  return 0.5f;
}

// The narrow-window part is branch-free (bearings are unpredictable): a blob outside adds 0 * x,
// which is +-0 and leaves the sum unchanged bit for bit (the sums start at +0 and a float sum is
// -0 only when every term was -0).
void add_blob(const Blob& blob, ColourSummary& summary) {
  const float weight = 1.0f / (blob.distance_cm + 1.0f);
  float s = 0.0f;
  float c = 0.0f;
  dmath::sincos_f32(blob.angle_rad, s, c);
  const float x = weight * c;
  const float y = weight * s;
  summary.sum_omni.x += x;
  summary.sum_omni.y += y;
  ++summary.count_omni;
  const bool narrow = blob.angle_rad >= -kNarrowHalfAngle && blob.angle_rad <= kNarrowHalfAngle;
  const float inside = narrow ? 1.0f : 0.0f;
  summary.sum_narrow.x += inside * x;
  summary.sum_narrow.y += inside * y;
  summary.count_narrow = static_cast<uint16_t>(summary.count_narrow + (narrow ? 1u : 0u));
}

bool in_range(const Blob& blob) {
  if (static_cast<uint8_t>(blob.colour) >= kColourCount) return false;
  if (blob.angle_rad - blob.angle_rad != 0.0f) return false;  // NaN or infinite bearing
  return blob.distance_cm >= kBlobMinCm && blob.distance_cm <= kBlobMaxCm;
}

}  // namespace

void reset_ground_window(GroundWindow& window) {
  for (uint8_t step = 0; step < kGroundWindowSteps; ++step) {
    window.black[step] = 0;
    window.white[step] = kGroundCount;  // before the episode: white
  }
  window.black_total = 0;
  window.white_total = kGroundWindowSteps * kGroundCount;
  window.filled = 0;
  window.next = 0;
}

void aggregate_proximity(const float proximity[kProximityCount], Perception& out) {
  float x = 0.0f;
  float y = 0.0f;
  for (uint8_t i = 0; i < kProximityCount; ++i) {
    const float v = sanitise_proximity(proximity[i]);
    out.proximity[i] = v;
    x += v * kProximityDirection[i][0];
    y += v * kProximityDirection[i][1];
  }
  // A sum of squares of at most 1 has a square root of at most 1 (sqrt is monotonic and
  // sqrt(1) = 1), so the root, whose latency is most of this function's cost, is taken only
  // when the vector may need scaling; the test on it then decides as before.
  const double xd = static_cast<double>(x);
  const double yd = static_cast<double>(y);
  if (xd * xd + yd * yd > 1.0) {
    const double length = dmath::length(x, y);
    if (length > 1.0) {
      x = static_cast<float>(xd / length);
      y = static_cast<float>(yd / length);
    }
  }
  out.proximity_aggregate.x = x;
  out.proximity_aggregate.y = y;
}

// The reference model pads a window of fewer than 5 samples with white when it is first read, and
// in doing so drops the two samples already in it: with the first floor check on step 2 (the
// earliest, since the entry step tests no condition) the window is all white on step 2 and fills
// with real samples from step 3 on. Recording steps 1 and 2 as white reproduces that as a pure
// function of the step count (docs/interpreter.md, "Ground window").
void update_ground(GroundWindow& window, const float ground[kGroundCount], Perception& out) {
  const bool white_start = window.filled < kWhiteStartSteps;
  const uint8_t slot = window.next < kGroundWindowSteps ? window.next : 0;
  uint8_t black = 0;
  uint8_t white = 0;
  for (uint8_t j = 0; j < kGroundCount; ++j) {
    const float v = sanitise_ground(ground[j]);
    out.ground[j] = v;
    black = static_cast<uint8_t>(black + (v < kBlackBelow));
    white = static_cast<uint8_t>(white + (v > kWhiteAbove));
  }
  if (white_start) black = 0, white = kGroundCount;
  // The totals lose the overwritten slot and gain the new one; a slot's counts are at most 3,
  // so the totals stay within 0..15.
  window.black_total = static_cast<uint8_t>(window.black_total - window.black[slot] + black);
  window.white_total = static_cast<uint8_t>(window.white_total - window.white[slot] + white);
  window.black[slot] = black;
  window.white[slot] = white;
  window.next = static_cast<uint8_t>((slot + 1) % kGroundWindowSteps);
  if (window.filled < kGroundWindowSteps) ++window.filled;
  out.ground_reading = classify_window(window);
}

void summarise_blobs(const Blob* blobs, uint16_t count, Perception& out) {
  for (uint8_t c = 0; c < kColourCount; ++c) {
    out.colours[c] = ColourSummary{{0.0f, 0.0f}, {0.0f, 0.0f}, 0, 0};
  }
  for (uint16_t i = 0; i < count; ++i) {
    if (in_range(blobs[i])) add_blob(blobs[i], out.colours[static_cast<uint8_t>(blobs[i].colour)]);
  }
}

void derive(const Inputs& in, GroundWindow& window, Perception& out) {
  aggregate_proximity(in.proximity, out);
  update_ground(window, in.ground, out);
  summarise_blobs(in.blobs, in.blob_count < kMaxBlobs ? in.blob_count : kMaxBlobs, out);
}

}  // namespace rm41
}  // namespace phormica
