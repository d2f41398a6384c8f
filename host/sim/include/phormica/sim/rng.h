// Deterministic random numbers for the simulator. Everything a run draws comes from its seed
// through keyed streams, so that a value never depends on what else was drawn before it (a
// sensor that is not read in a step draws nothing, and the others do not shift):
//
//   stream            key (seed, stream, index, step)      draws
//   kWorld            (seed, 0, 0, 0)                      light event times, random blocks, then
//                                                          start poses robot by robot
//   kWheels           (seed, 1, robot, step)               N(0,1) left, then right
//   kProximity        (seed, 2, robot, step)               8 x U[0,1), sensor order
//   kGround           (seed, 3, robot, step)               3 x U[0,1), sensor order
//   controller        derive_seed(seed, 4, 0, 0) with the robot index, handed to pfsm::reset
//
// The generator is SplitMix64 (Steele, Lea, Flood 2014); normal deviates use a 128-layer
// ziggurat (Marsaglia and Tsang 2000) with tables built once from the layer recursion.
#pragma once

#include <cstdint>

namespace phormica::sim {

enum class Stream : uint32_t {
  kWorld = 0,
  kWheels = 1,
  kProximity = 2,
  kGround = 3,
  kController = 4
};

// The SplitMix64 output function: a bijective 64-bit mix.
constexpr uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The key of one stream: independent for every (seed, stream, index, step). It is computed in
// two halves, the first depending on (seed, stream) only, so that a run mixes it once.
constexpr uint64_t stream_key(uint64_t seed, Stream stream) {
  return mix64(seed + 0x9E3779B97F4A7C15ull * (1 + static_cast<uint64_t>(stream)));
}
constexpr uint64_t keyed_seed(uint64_t stream_key, uint32_t index, uint32_t step) {
  return mix64(stream_key ^ ((static_cast<uint64_t>(index) << 32) | step));
}
constexpr uint64_t derive_seed(uint64_t seed, Stream stream, uint32_t index, uint32_t step) {
  return keyed_seed(stream_key(seed, stream), index, step);
}

class Rng {
 public:
  explicit constexpr Rng(uint64_t key) : state_(key) {}
  constexpr uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    return mix64(state_);
  }
  // U[0, 1) with 53 random bits. The 53-bit integer goes through int64_t, whose conversion to
  // double is one instruction on x86-64 (the unsigned one is a branch); the value is the same.
  double uniform() { return static_cast<double>(static_cast<int64_t>(next() >> 11)) * 0x1.0p-53; }
  // U[lo, hi)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // U{lo, ..., hi_exclusive - 1}; hi_exclusive > lo. Multiply-shift (Lemire), bias < 2^-32 for
  // the small ranges used here.
  int64_t uniform_int(int64_t lo, int64_t hi_exclusive) {
    uint64_t span = static_cast<uint64_t>(hi_exclusive - lo);
    unsigned __int128 m = static_cast<unsigned __int128>(next()) * span;
    return lo + static_cast<int64_t>(m >> 64);
  }
  // N(0, 1), ziggurat.
  double normal();

 private:
  uint64_t state_;
};

}  // namespace phormica::sim
