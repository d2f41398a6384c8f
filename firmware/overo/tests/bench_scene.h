// The scene the segmentation benchmark and the Overo instruction count use: a grey floor, a
// magenta pheromone trail of 3 cm cells in front of the robot (the thesis' grid), a few older,
// paler cells, and wall LEDs of the other colours at the edge of the view. About what a robot
// laying a trail along a wall sees.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "phormica/overo/camera.h"
#include "synthetic_frame.h"

namespace phormica::overo::testing {

inline RgbImage bench_scene(const CameraCalibration& cal) {
  RgbImage img = floor_image(cal, Rgb{196, 190, 184});
  for (int k = 0; k < 24; ++k) {  // a curved trail from 6 to 28 cm
    const double d = 6.0 + k;
    const double bearing = 0.6 * std::sin(k / 4.0);
    const Rgb fresh{225, 60, 205}, faded{215, 150, 200};
    draw_disc(img, point_for(cal, bearing, d), 3.5 - k * 0.08, k % 3 == 0 ? faded : fresh);
  }
  const Rgb leds[5] = {{220, 30, 30}, {40, 200, 60}, {30, 60, 220}, {30, 200, 210}, {220, 200, 30}};
  for (int k = 0; k < 10; ++k) {  // wall LEDs at 35-45 cm
    draw_disc(img, point_for(cal, -2.6 + 0.45 * k, 35.0 + k), 2.0, leds[k % 5]);
  }
  return img;
}

// A camera that hands out the same YUYV frame every step; the caller keeps the pixels.
class StillCamera final : public Camera {
 public:
  StillCamera(const uint8_t* yuyv, size_t bytes) : yuyv_(yuyv), bytes_(bytes) {}
  Status capture(FrameView& out, int64_t) override {
    out = FrameView{yuyv_, bytes_, kFrameWidth, kFrameHeight, PixelFormat::kYuyv};
    return Status::kOk;
  }

 private:
  const uint8_t* yuyv_;
  size_t bytes_;
};

}  // namespace phormica::overo::testing
