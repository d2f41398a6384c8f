// Robot runtime benchmarks (docs/performance.md, "Robot runtime"):
//   BM_SegmentYuyvFrame     the robot's segmentation of one 352 x 288 YUYV frame (bench_scene.h)
//   BM_SegmentWorstCase     the most components a YUYV frame can hold: 2-pixel runs (a YUYV pair
//                           shares its chroma) in 4 colours tiled so that no two runs touch
//   BM_SegmentEmptyFloor    a frame with nothing to find (the common case between trails)
//   BM_ControlStep          ControlLoop::tick() without capture: fake dsPIC sample, ground module
//                           and LP55231 on the fake I2C bus, segmentation of the scene, derive,
//                           pfsm::step, wheel and UV output, HIL record to /dev/null
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <memory>
#include <vector>

#include "bench_scene.h"
#include "phormica/overo/camera.h"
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

std::vector<uint8_t> yuyv_of(const testing::RgbImage& img) {
  std::vector<uint8_t> yuyv(kMaxFramePixels * 2);
  rgb_to_yuyv(img.pixels.data(), kFrameWidth, kFrameHeight, yuyv.data());
  return yuyv;
}

void run_segmentation(benchmark::State& state, const testing::RgbImage& img,
                      const CameraCalibration& cal) {
  static auto seg = std::make_unique<Segmenter>();
  if (seg->configure(cal, kFrameWidth, kFrameHeight) != Status::kOk) {
    state.SkipWithError("configure");
    return;
  }
  const std::vector<uint8_t> yuyv = yuyv_of(img);
  const FrameView view{yuyv.data(), yuyv.size(), kFrameWidth, kFrameHeight, PixelFormat::kYuyv};
  static SegmentedBlob blobs[rm41::kMaxBlobs];
  uint16_t count = 0;
  SegmentStats stats{};
  for (auto _ : state) {
    if (seg->segment(view, blobs, rm41::kMaxBlobs, count, &stats) != Status::kOk) {
      state.SkipWithError("segment");
    }
    benchmark::DoNotOptimize(count);
  }
  state.counters["blobs"] = count;
  state.counters["components"] = stats.components;
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(yuyv.size()));
}

void BM_SegmentYuyvFrame(benchmark::State& state) {
  const CameraCalibration cal = default_camera_calibration();
  run_segmentation(state, testing::bench_scene(cal), cal);
}
BENCHMARK(BM_SegmentYuyvFrame);

void BM_SegmentEmptyFloor(benchmark::State& state) {
  const CameraCalibration cal = default_camera_calibration();
  run_segmentation(state, testing::floor_image(cal), cal);
}
BENCHMARK(BM_SegmentEmptyFloor);

void BM_SegmentWorstCase(benchmark::State& state) {
  CameraCalibration cal = default_camera_calibration();
  for (ColourThreshold& t : cal.colours) t.area_min_px = 1;
  const testing::Rgb tile[4] = {{220, 30, 30}, {40, 200, 60}, {30, 60, 220}, {220, 200, 30}};
  testing::RgbImage img;
  for (int y = 0; y < kFrameHeight; ++y)
    for (int x = 0; x < kFrameWidth; ++x) img.set(x, y, tile[((x / 2) % 2) + 2 * (y % 2)]);
  run_segmentation(state, img, cal);
}
BENCHMARK(BM_SegmentWorstCase);

class NullLogger final : public RunLogger {
 public:
  NullLogger() : fd_(open("/dev/null", O_WRONLY)), sink_(fd_), writer_(sink_) {}
  ~NullLogger() { close(fd_); }
  Status begin(const HilHeader& h) override {
    writer_.restart();
    return writer_.write_header(h);
  }
  Status step(const HilStep& s) override { return writer_.write_step(s); }
  void end() override {}

 private:
  int fd_;
  FdSink sink_;
  HilWriter writer_;
};

void BM_ControlStep(benchmark::State& state) {
  FakeClock clock;
  ScriptedDspicLink link(clock);
  const uint16_t prox[8] = {0, 100, 0, 0, 0, 0, 0, 2500};
  link.sample = make_sample(prox);
  FakeI2cBus bus(&clock);
  FakeLp55231 chip;
  SimpleRegisterDevice ground_module;
  (void)bus.attach(lp55231::kBaseAddress, chip);
  (void)bus.attach(kGroundSensorAddress, ground_module);
  ground_module.set_reg(0, 3);
  ground_module.set_reg(1, 0xFF);
  GroundSensor ground(bus);
  UvRing uv(bus, clock);
  const CameraCalibration cal = default_camera_calibration();
  const std::vector<uint8_t> frame = yuyv_of(testing::bench_scene(cal));
  testing::StillCamera camera(frame.data(), frame.size());  // the step without the capture
  static auto seg = std::make_unique<Segmenter>();
  (void)seg->configure(cal, kFrameWidth, kFrameHeight);
  NullLogger logger;
  LoopDevices d;
  d.link = &link;
  d.ground = &ground;
  d.uv = &uv;
  d.camera = &camera;
  d.segmenter = seg.get();
  d.logger = &logger;
  auto loop = std::make_unique<ControlLoop>(d, LoopConfig{}, clock);
  const pfsm::Controller controller = testing::two_states();
  const std::vector<uint8_t> blob = testing::blob_of(controller);
  (void)loop->install_controller(controller, blob.data(), blob.size());
  (void)loop->request_start();
  loop->tick();
  for (auto _ : state) {
    benchmark::DoNotOptimize(loop->tick());
    clock.advance_ns(100 * kNsPerMs);
  }
  state.counters["blobs"] = loop->telemetry().blob_counts[4];
}
BENCHMARK(BM_ControlStep);

}  // namespace

BENCHMARK_MAIN();
