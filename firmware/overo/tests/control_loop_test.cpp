// The control loop on fakes: wheels and UV from the controller, the link-loss failsafe timing,
// stop and shutdown, absolute deadlines and overruns, and a HIL log that replays bit for bit.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "bench_scene.h"
#include "hil_fixtures.h"
#include "phormica/overo/control_loop.h"
#include "phormica/overo/fake_clock.h"
#include "phormica/overo/fake_dspic_link.h"
#include "phormica/overo/fake_i2c.h"
#include "phormica/overo/fake_lp55231.h"
#include "test_controllers.h"

namespace phormica::overo {
namespace {

using testing::blob_of;

class VectorSink final : public ByteSink {
 public:
  Status write(const uint8_t* data, size_t size) override {
    bytes.insert(bytes.end(), data, data + size);
    return Status::kOk;
  }
  std::vector<uint8_t> bytes;
};

class MemoryLogger final : public RunLogger {
 public:
  Status begin(const HilHeader& header) override {
    runs.emplace_back();
    sink = std::make_unique<VectorSink>();
    writer = std::make_unique<HilWriter>(*sink);
    return writer->write_header(header);
  }
  Status step(const HilStep& step) override { return writer->write_step(step); }
  void end() override { runs.back() = sink->bytes; }
  std::vector<uint8_t> current() const { return sink->bytes; }
  std::vector<std::vector<uint8_t>> runs;
  std::unique_ptr<VectorSink> sink;
  std::unique_ptr<HilWriter> writer;
};

struct Rig {
  FakeClock clock{1'000'000'000};
  ScriptedDspicLink link{clock};
  FakeI2cBus bus{&clock};
  FakeLp55231 chip;
  SimpleRegisterDevice ground_module;
  GroundSensor ground{bus};
  UvRing uv{bus, clock};
  MemoryLogger logger;
  std::unique_ptr<ControlLoop> loop;

  explicit Rig(LoopConfig config = LoopConfig{}) {
    EXPECT_EQ(bus.attach(lp55231::kBaseAddress, chip), Status::kOk);
    EXPECT_EQ(bus.attach(kGroundSensorAddress, ground_module), Status::kOk);
    set_ground(1023, 1023, 1023);
    const uint16_t far[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    link.sample = make_sample(far);
    LoopDevices d;
    d.link = &link;
    d.ground = &ground;
    d.uv = &uv;
    d.logger = &logger;
    loop = std::make_unique<ControlLoop>(d, config, clock);
  }
  void set_ground(uint16_t l, uint16_t c, uint16_t r) {
    const uint16_t v[3] = {l, c, r};
    for (int i = 0; i < 3; ++i) {
      ground_module.set_reg(static_cast<uint8_t>(2 * i), static_cast<uint8_t>(v[i] >> 8));
      ground_module.set_reg(static_cast<uint8_t>(2 * i + 1), static_cast<uint8_t>(v[i]));
    }
  }
  void install(const pfsm::Controller& c) {
    const std::vector<uint8_t> blob = blob_of(c);
    ASSERT_EQ(loop->install_controller(c, blob.data(), blob.size()), Status::kOk);
  }
  // One period: the loop's own run() does the same with absolute deadlines.
  void step() {
    loop->tick();
    clock.advance_ns(100 * kNsPerMs);
  }
};

TEST(ControlLoop, IdleWithoutControllerDrivesNothing) {
  Rig rig;
  EXPECT_EQ(rig.loop->request_start(), Status::kFailedPrecondition);
  rig.step();
  rig.step();
  ASSERT_EQ(rig.link.sent.size(), 2u);
  EXPECT_EQ(rig.link.sent[1].left_steps_per_s, 0);
  EXPECT_EQ(rig.chip.lit_count(), 0);
  const Telemetry t = rig.loop->telemetry();
  EXPECT_EQ(t.state, RunState::kIdle);
  EXPECT_FALSE(t.controller_loaded);
  EXPECT_EQ(t.ticks, 2u);
}

TEST(ControlLoop, ExplorationDrivesBothWheelsAtFullSpeedAndLaysAThinTrail) {
  Rig rig;
  rig.install(testing::two_states());
  ASSERT_EQ(rig.loop->request_start(), Status::kOk);
  rig.step();
  // 0.12 m/s / (pi * 41 mm / 1000 steps) = 0.12 / 1.28805e-4 = 931.6 -> 932 steps/s.
  ASSERT_FALSE(rig.link.sent.empty());
  EXPECT_EQ(rig.link.sent.back().left_steps_per_s, 932);
  EXPECT_EQ(rig.link.sent.back().right_steps_per_s, 932);
  EXPECT_EQ(rig.chip.lit_count(), 3);  // thin: D4..D6
  const Telemetry t = rig.loop->telemetry();
  EXPECT_EQ(t.state, RunState::kRunning);
  EXPECT_EQ(t.pfsm_state, 0);
  EXPECT_EQ(t.behaviour, 0);
  EXPECT_EQ(t.uv_led_count, 3);
  EXPECT_EQ(t.run_steps, 1u);
}

TEST(ControlLoop, WheelConversionRoundsAndClamps) {
  EXPECT_EQ(wheel_steps_per_s(0.12f), 932);
  EXPECT_EQ(wheel_steps_per_s(-0.12f), -932);
  EXPECT_EQ(wheel_steps_per_s(0.0f), 0);
  EXPECT_EQ(wheel_steps_per_s(0.05f), 388);  // 0.05 / 1.28805e-4 = 388.18
  EXPECT_EQ(wheel_steps_per_s(0.2f), 1000);  // 1552.7 clamped
  EXPECT_EQ(wheel_steps_per_s(-1.0f), -1000);
  EXPECT_EQ(wheel_steps_per_s(__builtin_nanf("")), 0);
}

TEST(ControlLoop, StopSwitchesTheUvOffAndTheWheelsToZero) {
  Rig rig;
  rig.install(testing::one_state(pfsm::Behaviour::kExploration, rm41::Pheromone::kThick));
  ASSERT_EQ(rig.loop->request_start(), Status::kOk);
  rig.step();
  EXPECT_EQ(rig.chip.lit_count(), 9);
  rig.loop->request_stop();
  rig.step();
  EXPECT_EQ(rig.chip.lit_count(), 0);
  EXPECT_EQ(rig.link.sent.back().left_steps_per_s, 0);
  EXPECT_EQ(rig.loop->telemetry().state, RunState::kIdle);
  EXPECT_EQ(rig.logger.runs.size(), 1u);
}

TEST(ControlLoop, ControllerCannotBeReplacedWhileRunning) {
  Rig rig;
  rig.install(testing::one_state());
  ASSERT_EQ(rig.loop->request_start(), Status::kOk);
  const std::vector<uint8_t> blob = blob_of(testing::two_states());
  EXPECT_EQ(rig.loop->install_controller(testing::two_states(), blob.data(), blob.size()),
            Status::kFailedPrecondition);  // a start is pending
  rig.step();
  EXPECT_EQ(rig.loop->install_controller(testing::two_states(), blob.data(), blob.size()),
            Status::kFailedPrecondition);
}

TEST(ControlLoop, LinkLossStopsWheelsAndUvBetween300And400MsThenRecovers) {
  Rig rig;
  rig.install(testing::one_state(pfsm::Behaviour::kExploration, rm41::Pheromone::kThick));
  ASSERT_EQ(rig.loop->request_start(), Status::kOk);
  rig.step();
  rig.step();
  ASSERT_EQ(rig.chip.lit_count(), 9);
  const int64_t last_sample = rig.clock.now_ns() - 100 * kNsPerMs;  // during the previous tick
  rig.link.streaming = false;
  // Each silent tick waits 30 ms for a sample; the failsafe must engage at the first tick that
  // sees 300 ms of silence and not before.
  int64_t engaged_at = -1;
  for (int i = 0; i < 6 && engaged_at < 0; ++i) {
    rig.loop->tick();
    if (rig.loop->state() == RunState::kLinkLost) {
      engaged_at = rig.clock.now_ns();
    } else {
      EXPECT_EQ(rig.chip.lit_count(), 9) << "UV went off before the timeout";
      EXPECT_LT(rig.clock.now_ns() - last_sample, 300 * kNsPerMs);
    }
    rig.clock.advance_ns(70 * kNsPerMs);
  }
  ASSERT_GE(engaged_at, 0);
  EXPECT_GE(engaged_at - last_sample, 300 * kNsPerMs);
  EXPECT_LT(engaged_at - last_sample, 400 * kNsPerMs);
  EXPECT_EQ(rig.chip.lit_count(), 0);
  EXPECT_EQ(rig.link.halts, 1u);
  EXPECT_EQ(rig.link.sent.back().left_steps_per_s, 0);
  EXPECT_GE(rig.link.connects, 1u);  // resynchronising
  EXPECT_EQ(rig.loop->telemetry().link_losses, 1u);
  // Silent ticks send nothing (no wheel command while the link is lost).
  const size_t sent = rig.link.sent.size();
  rig.step();
  EXPECT_EQ(rig.link.sent.size(), sent);
  // Samples return: the run resumes at once.
  rig.link.streaming = true;
  rig.step();
  EXPECT_EQ(rig.loop->state(), RunState::kRunning);
  EXPECT_EQ(rig.chip.lit_count(), 9);
  EXPECT_EQ(rig.link.sent.back().left_steps_per_s, 932);
}

TEST(ControlLoop, ShutdownHaltsAndPutsTheRingInStandby) {
  Rig rig;
  rig.install(testing::one_state(pfsm::Behaviour::kStop, rm41::Pheromone::kThick));
  ASSERT_EQ(rig.loop->request_start(), Status::kOk);
  rig.step();
  ASSERT_EQ(rig.chip.lit_count(), 9);
  rig.loop->shutdown();
  EXPECT_EQ(rig.chip.lit_count(), 0);
  EXPECT_EQ(rig.chip.reg(lp55231::kRegEnable), 0);
  EXPECT_EQ(rig.link.halts, 1u);
  EXPECT_EQ(rig.logger.runs.size(), 1u);
}

TEST(ControlLoop, RunKeepsAbsoluteDeadlinesAndCountsOverruns) {
  Rig rig;
  std::atomic<bool> stop{false};
  std::vector<int64_t> starts;
  const int64_t t0 = rig.clock.now_ns();
  rig.link.on_receive = [&] {
    starts.push_back(rig.clock.now_ns() - t0);
    if (starts.size() == 3) rig.link.receive_cost_ns = 250 * kNsPerMs;  // a slow step
    if (starts.size() == 6) stop = true;
  };
  rig.loop->run(stop);
  // Ticks at 100, 200, 300; from the third on each takes 250 ms: the third ends at 550, so the
  // deadlines at 400 and 500 are missed and the next tick runs at 600 (ends 850: 700 and 800
  // missed), then 900, then 1200, which sets the stop flag and still misses two.
  ASSERT_EQ(starts.size(), 6u);
  EXPECT_EQ(starts[0], 100 * kNsPerMs);
  EXPECT_EQ(starts[1], 200 * kNsPerMs);
  EXPECT_EQ(starts[2], 300 * kNsPerMs);
  EXPECT_EQ(starts[3], 600 * kNsPerMs);
  EXPECT_EQ(starts[4], 900 * kNsPerMs);
  EXPECT_EQ(starts[5], 1200 * kNsPerMs);
  EXPECT_EQ(rig.loop->telemetry().overruns, 8u);  // 2 missed deadlines after each of 4 slow ticks
}

TEST(ControlLoop, GroundModuleFailureKeepsThePreviousReading) {
  Rig rig;
  rig.install(testing::one_state());
  ASSERT_EQ(rig.loop->request_start(), Status::kOk);
  rig.set_ground(0, 512, 1023);
  rig.step();
  rig.bus.inject_nacks(kGroundSensorAddress, 1);
  rig.set_ground(1023, 1023, 1023);
  rig.step();
  EXPECT_EQ(rig.loop->telemetry().ground_failures, 1u);
  rig.loop->request_stop();
  rig.step();
  ASSERT_EQ(rig.logger.runs.size(), 1u);
  const std::vector<uint8_t>& log = rig.logger.runs[0];
  HilReader reader(log.data(), log.size());
  HilHeader h{};
  ASSERT_EQ(reader.read_header(h).status, HilStatus::kOk);
  auto s = std::make_unique<HilStep>();
  ASSERT_EQ(reader.next(*s).status, HilStatus::kOk);
  EXPECT_FLOAT_EQ(s->ground[1], 512.0f / 1023.0f);
  ASSERT_EQ(reader.next(*s).status, HilStatus::kOk);
  EXPECT_EQ(s->input_flags & kHilGroundValid, 0);
  EXPECT_FLOAT_EQ(s->ground[1], 512.0f / 1023.0f);  // kept
}

TEST(ControlLoop, TheHilLogReplaysBitForBit) {
  LoopConfig config;
  config.seed = 4242;
  config.robot_index = 3;
  Rig rig(config);
  rig.install(testing::two_states());
  ASSERT_EQ(rig.loop->request_start(), Status::kOk);
  // Vary the inputs: obstacles on and off, black floor patches, so the exploration turns and the
  // black-floor transition draws random numbers.
  for (int k = 0; k < 60; ++k) {
    uint16_t prox[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    if (k % 7 < 3) prox[0] = prox[7] = 3000;
    rig.link.sample = make_sample(prox);
    const uint16_t g = k % 11 < 4 ? 0 : 1023;
    rig.set_ground(g, g, g);
    rig.step();
  }
  rig.loop->request_stop();
  rig.step();
  const std::vector<uint8_t>& log = rig.logger.runs.at(0);
  HilReader reader(log.data(), log.size());
  HilHeader h{};
  ASSERT_EQ(reader.read_header(h).status, HilStatus::kOk);
  EXPECT_EQ(h.seed, 4242u);
  EXPECT_EQ(h.robot_index, 3u);
  pfsm::Controller c{};
  ASSERT_EQ(pfsm::decode(h.controller, h.controller_size, c).status, pfsm::DecodeStatus::kOk);
  pfsm::RobotState state{};
  pfsm::reset(c, h.seed, h.robot_index, state);
  rm41::GroundWindow window{};
  rm41::reset_ground_window(window);
  auto in = std::make_unique<rm41::Inputs>();
  auto step = std::make_unique<HilStep>();
  int steps = 0;
  bool any_turn = false, any_transition = false;
  while (reader.next(*step).status == HilStatus::kOk) {
    std::memcpy(in->proximity, step->proximity, sizeof in->proximity);
    std::memcpy(in->ground, step->ground, sizeof in->ground);
    in->blob_count = step->blob_count;
    std::memcpy(in->blobs, step->blobs, sizeof(rm41::Blob) * step->blob_count);
    rm41::Perception p{};
    rm41::derive(*in, window, p);
    rm41::Outputs out{};
    pfsm::StepTrace trace{};
    pfsm::step(c, state, p, out, &trace);
    EXPECT_EQ(std::memcmp(&out.left_mps, &step->outputs.left_mps, 4), 0) << steps;
    EXPECT_EQ(std::memcmp(&out.right_mps, &step->outputs.right_mps, 4), 0) << steps;
    EXPECT_EQ(out.pheromone, step->outputs.pheromone) << steps;
    EXPECT_EQ(trace.state, step->state) << steps;
    EXPECT_EQ(trace.fired, step->fired) << steps;
    any_turn |= out.left_mps != out.right_mps;
    any_transition |= trace.fired >= 0;
    ++steps;
  }
  EXPECT_EQ(steps, 60);
  EXPECT_TRUE(any_turn);        // the log exercised the random turns
  EXPECT_TRUE(any_transition);  // and the probabilistic transition
}

TEST(ControlLoop, CameraBlobsReachTheControllerAndFramesAreLoggedEveryNSteps) {
  LoopConfig config;
  config.log_camera_every = 2;
  FakeClock clock{1'000'000'000};
  ScriptedDspicLink link{clock};
  const uint16_t far[8] = {};
  link.sample = make_sample(far);
  const CameraCalibration cal = default_camera_calibration();
  // One magenta patch 10 cm ahead and one green 20 cm to the left.
  testing::RgbImage img = testing::floor_image(cal);
  testing::draw_disc(img, testing::point_for(cal, 0.0, 10.0), 4, testing::Rgb{230, 40, 220});
  testing::draw_disc(img, testing::point_for(cal, 1.5708, 20.0), 4, testing::Rgb{40, 200, 60});
  std::vector<uint8_t> yuyv(kMaxFramePixels * 2);
  rgb_to_yuyv(img.pixels.data(), kFrameWidth, kFrameHeight, yuyv.data());
  testing::StillCamera camera(yuyv.data(), yuyv.size());
  auto seg = std::make_unique<Segmenter>();
  ASSERT_EQ(seg->configure(cal, kFrameWidth, kFrameHeight), Status::kOk);
  MemoryLogger logger;
  LoopDevices d;
  d.link = &link;
  d.camera = &camera;
  d.segmenter = seg.get();
  d.logger = &logger;
  ControlLoop loop(d, config, clock);
  // Go-to-colour green, omnidirectional: the green blob is on the left, so the robot turns left.
  pfsm::Controller c = testing::one_state(pfsm::Behaviour::kGoToColour);
  c.pfsm.states[0].colour = rm41::Colour::kGreen;
  c.pfsm.states[0].fov = pfsm::Fov::kOmni;
  pfsm::canonicalize(c);
  const std::vector<uint8_t> blob = blob_of(c);
  ASSERT_FALSE(blob.empty());
  ASSERT_EQ(loop.install_controller(c, blob.data(), blob.size()), Status::kOk);
  ASSERT_EQ(loop.request_start(), Status::kOk);
  for (int i = 0; i < 4; ++i) {
    loop.tick();
    clock.advance_ns(100 * kNsPerMs);
  }
  const Telemetry t = loop.telemetry();
  EXPECT_EQ(t.blob_counts[static_cast<uint8_t>(rm41::Colour::kMagenta)], 1);
  EXPECT_EQ(t.blob_counts[static_cast<uint8_t>(rm41::Colour::kGreen)], 1);
  EXPECT_LT(t.left_mps, t.right_mps);  // the green blob is on the left: turn towards it
  const std::vector<uint8_t> log = logger.current();
  HilReader reader(log.data(), log.size());
  HilHeader h{};
  ASSERT_EQ(reader.read_header(h).status, HilStatus::kOk);
  auto s = std::make_unique<HilStep>();
  for (uint32_t k = 0; k < 4; ++k) {
    ASSERT_EQ(reader.next(*s).status, HilStatus::kOk);
    EXPECT_EQ(s->blob_count, 2);
    EXPECT_NE(s->input_flags & kHilCameraValid, 0);
    ASSERT_EQ(s->has_camera, k % 2 == 0) << k;
    if (s->has_camera) {
      EXPECT_EQ(std::memcmp(s->camera.data, yuyv.data(), yuyv.size()), 0);
    }
  }
}

}  // namespace
}  // namespace phormica::overo
