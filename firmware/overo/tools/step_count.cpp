// overo_step_count: runs N segmentations of the benchmark scene or N control steps, for counting
// the instructions they take under qemu-arm (tools/arm_instructions.py; docs/performance.md,
// "Robot runtime"). Usage: overo_step_count segment|step N
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

#include "bench_scene.h"
#include "phormica/overo/control_loop.h"
#include "phormica/overo/fake_clock.h"
#include "phormica/overo/fake_dspic_link.h"
#include "phormica/overo/fake_i2c.h"
#include "phormica/overo/fake_lp55231.h"
#include "phormica/overo/segment.h"
#include "test_controllers.h"

namespace {

using namespace phormica;
using namespace phormica::overo;

// Encodes every record (as the robot does) into memory, then forgets it: the step's own work
// without the write() system call.
class MemoryLogger final : public RunLogger {
 public:
  Status begin(const HilHeader& h) override {
    sink_.clear();
    writer_.restart();
    return writer_.write_header(h);
  }
  Status step(const HilStep& s) override {
    sink_.clear();
    return writer_.write_step(s);
  }
  void end() override {}

 private:
  uint8_t buffer_[16384];
  BufferSink sink_{buffer_, sizeof buffer_};
  HilWriter writer_{sink_};
};

Segmenter g_seg;
uint8_t g_yuyv[kMaxFramePixels * 2];
SegmentedBlob g_blobs[rm41::kMaxBlobs];

int run_segment(long n) {
  uint16_t count = 0;
  for (long i = 0; i < n; ++i) {
    const FrameView v{g_yuyv, sizeof g_yuyv, kFrameWidth, kFrameHeight, PixelFormat::kYuyv};
    if (g_seg.segment(v, g_blobs, rm41::kMaxBlobs, count, nullptr) != Status::kOk) return 1;
  }
  std::printf("%u blobs\n", count);
  return 0;
}

int run_steps(long n) {
  FakeClock clock;
  ScriptedDspicLink link(clock);
  const uint16_t prox[8] = {0, 100, 0, 0, 0, 0, 0, 2500};
  link.sample = make_sample(prox);
  FakeI2cBus bus(&clock);
  FakeLp55231 chip;
  SimpleRegisterDevice ground_module;
  (void)bus.attach(lp55231::kBaseAddress, chip);
  (void)bus.attach(kGroundSensorAddress, ground_module);
  GroundSensor ground(bus);
  UvRing uv(bus, clock);
  testing::StillCamera camera(g_yuyv, sizeof g_yuyv);
  MemoryLogger logger;
  LoopDevices d;
  d.link = &link;
  d.ground = &ground;
  d.uv = &uv;
  d.camera = &camera;
  d.segmenter = &g_seg;
  d.logger = &logger;
  static ControlLoop loop(d, LoopConfig{}, clock);
  const pfsm::Controller controller = testing::two_states();
  const std::vector<uint8_t> blob = testing::blob_of(controller);
  (void)loop.install_controller(controller, blob.data(), blob.size());
  (void)loop.request_start();
  loop.tick();  // installs, starts, brings the UV ring up: not counted per step
  for (long i = 0; i < n; ++i) {
    loop.tick();
    clock.advance_ns(100 * kNsPerMs);
  }
  std::printf("%u steps\n", loop.telemetry().run_steps);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || (std::strcmp(argv[1], "segment") != 0 && std::strcmp(argv[1], "step") != 0)) {
    std::fprintf(stderr, "usage: overo_step_count segment|step N\n");
    return 2;
  }
  const long n = std::strtol(argv[2], nullptr, 10);
  const CameraCalibration cal = default_camera_calibration();
  const testing::RgbImage img = testing::bench_scene(cal);
  rgb_to_yuyv(img.pixels.data(), kFrameWidth, kFrameHeight, g_yuyv);
  if (g_seg.configure(cal, kFrameWidth, kFrameHeight) != Status::kOk) return 1;
  return std::strcmp(argv[1], "segment") == 0 ? run_segment(n) : run_steps(n);
}
