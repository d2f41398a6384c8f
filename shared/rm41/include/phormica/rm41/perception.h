// Derived RM 4.1 inputs: what the modules actually read each step. The robot (and replay) computes
// a Perception from raw Inputs with derive(); the simulator may fill the camera part directly from
// its world (same formulas, no blob list) and must then agree with summarise_blobs() up to the
// summation order; see docs/interpreter.md.
//
// The camera summary is a sufficient statistic of the blob list for every Habanero module and for
// the EvoPheromone perceptron: per colour, the sum over blobs in range of polar(1/(d+1), angle),
// over all bearings (omni) and inside the narrow window |angle| <= 0.26 rad, and the matching
// counts.
#ifndef PHORMICA_RM41_PERCEPTION_H
#define PHORMICA_RM41_PERCEPTION_H

#include <stdint.h>

#include "phormica/rm41/types.h"

namespace phormica {
namespace rm41 {

struct Vec2 {
  float x;  // robot frame: x forward
  float y;  // robot frame: y to the left
};

struct ColourSummary {
  Vec2 sum_omni;          // sum of polar(1 / (d_cm + 1), angle) over blobs in range
  Vec2 sum_narrow;        // the same over blobs with |angle| <= 0.26 rad
  uint16_t count_omni;    // number of blobs in range
  uint16_t count_narrow;  // number of those inside the narrow window
};

// Sliding window of the last 5 steps of the 3 ground sensors (thesis RM 4.1; reference code).
// Only each value's class matters to the reading, so a slot keeps how many of its 3 values are
// black and how many white, and the window keeps their totals, updated as slots are overwritten.
constexpr uint8_t kGroundWindowSteps = 5;
struct GroundWindow {
  uint8_t black[kGroundWindowSteps];  // per slot: sensors below the black threshold (0..3)
  uint8_t white[kGroundWindowSteps];  // per slot: sensors above the white threshold (0..3)
  uint8_t black_total, white_total;   // over the 5 slots (0..15)
  uint8_t filled;  // steps recorded since the episode started, saturates at kGroundWindowSteps
                   // (steps 1 and 2 are recorded as white: see update_ground() in derive.h)
  uint8_t next;    // ring index of the next step to overwrite
};

struct Perception {
  float proximity[kProximityCount];     // raw readings, [0, 1]
  Vec2 proximity_aggregate;             // vector sum at the sensor angles, length clipped to 1
  float ground[kGroundCount];           // raw readings, [0, 1]
  float ground_reading;                 // window classification: 0.0 black, 0.5 gray, 1.0 white
  ColourSummary colours[kColourCount];  // indexed by Colour
};

}  // namespace rm41
}  // namespace phormica

#endif  // PHORMICA_RM41_PERCEPTION_H
