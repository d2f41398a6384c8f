// Controllers used by the simulator tests and benchmarks, built in the model and encoded to
// blobs with the codec (so that evaluate() decodes them like any other blob).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "phormica/pfsm/codec.h"
#include "phormica/pfsm/model.h"

namespace phormica::sim::samples {

inline std::vector<uint8_t> encode_or_throw(const pfsm::Controller& c) {
  std::vector<uint8_t> blob(pfsm::kMaxBlobSize);
  pfsm::EncodeResult r = pfsm::encode(c, blob.data(), blob.size());
  if (r.status != pfsm::EncodeStatus::kOk) throw std::runtime_error("sample controller invalid");
  blob.resize(r.size);
  return blob;
}

inline pfsm::State state(pfsm::Behaviour b, rm41::Pheromone phe) {
  pfsm::State s{};
  s.behaviour = b;
  s.rwm = b == pfsm::Behaviour::kExploration ? 20 : 0;
  s.pheromone = phe;
  return s;
}

inline pfsm::Transition to(uint8_t target, pfsm::Condition c, uint8_t beta,
                           pfsm::Fov fov = pfsm::Fov::kNarrow,
                           rm41::Colour colour = rm41::Colour::kRed) {
  pfsm::Transition t{};
  t.target = target;
  t.condition = c;
  t.beta_centi = beta;
  if (c == pfsm::Condition::kColourDetected || c == pfsm::Condition::kPheromoneDetected)
    t.fov = fov;
  if (c == pfsm::Condition::kColourDetected) t.colour = colour;
  return t;
}

// The Random-Walk baseline: --nstates 1 --s0 0 --rwm0 50 --phe0 0.
inline std::vector<uint8_t> random_walk() {
  pfsm::Controller c{};
  c.kind = pfsm::Kind::kPfsm;
  c.pfsm.state_count = 1;
  c.pfsm.states[0] = state(pfsm::Behaviour::kExploration, rm41::Pheromone::kNone);
  c.pfsm.states[0].rwm = 50;
  return encode_or_throw(c);
}

// A 4-state DECISION MAKING style controller that lays pheromone: explore; go to blue laying a
// thick trail; follow pheromone laying a thin one; stop on the trail.
inline std::vector<uint8_t> four_state_pheromone() {
  using B = pfsm::Behaviour;
  using C = pfsm::Condition;
  pfsm::Controller c{};
  c.kind = pfsm::Kind::kPfsm;
  c.pfsm.state_count = 4;
  pfsm::State& s0 = c.pfsm.states[0] = state(B::kExploration, rm41::Pheromone::kNone);
  s0.transition_count = 2;
  s0.transitions[0] = to(1, C::kColourDetected, 80, pfsm::Fov::kOmni, rm41::Colour::kBlue);
  s0.transitions[1] = to(2, C::kPheromoneDetected, 50, pfsm::Fov::kOmni);
  pfsm::State& s1 = c.pfsm.states[1] = state(B::kGoToColour, rm41::Pheromone::kThick);
  s1.fov = pfsm::Fov::kOmni;
  s1.colour = rm41::Colour::kBlue;
  s1.transition_count = 1;
  s1.transitions[0] = to(3, C::kFixedProbability, 5);
  pfsm::State& s2 = c.pfsm.states[2] = state(B::kGoToPheromone, rm41::Pheromone::kThin);
  s2.fov = pfsm::Fov::kOmni;
  s2.transition_count = 2;
  s2.transitions[0] = to(0, C::kFixedProbability, 10);
  s2.transitions[1] = to(3, C::kPheromoneDetected, 30, pfsm::Fov::kNarrow);
  pfsm::State& s3 = c.pfsm.states[3] = state(B::kStop, rm41::Pheromone::kThick);
  s3.transition_count = 2;
  s3.transitions[0] = to(0, C::kFixedProbability, 2);
  s3.transitions[1] = to(2, C::kWhiteFloor, 10);
  return encode_or_throw(c);
}

// Go-to and avoid behaviours on either window, with presence conditions on both: exercises the
// camera's one-window scans (lazy perception reads only the window of each behaviour's fov).
inline std::vector<uint8_t> mixed_fov() {
  using B = pfsm::Behaviour;
  using C = pfsm::Condition;
  using F = pfsm::Fov;
  pfsm::Controller c{};
  c.kind = pfsm::Kind::kPfsm;
  c.pfsm.state_count = 4;
  pfsm::State& s0 = c.pfsm.states[0] = state(B::kGoToPheromone, rm41::Pheromone::kThin);
  s0.fov = F::kNarrow;
  s0.transition_count = 2;
  s0.transitions[0] = to(1, C::kPheromoneDetected, 30, F::kOmni);
  s0.transitions[1] = to(2, C::kColourDetected, 20, F::kNarrow, rm41::Colour::kBlue);
  pfsm::State& s1 = c.pfsm.states[1] = state(B::kAvoidPheromone, rm41::Pheromone::kNone);
  s1.fov = F::kNarrow;
  s1.transition_count = 2;
  s1.transitions[0] = to(0, C::kFixedProbability, 10);
  s1.transitions[1] = to(3, C::kPheromoneDetected, 40, F::kNarrow);
  pfsm::State& s2 = c.pfsm.states[2] = state(B::kGoToColour, rm41::Pheromone::kThick);
  s2.fov = F::kNarrow;
  s2.colour = rm41::Colour::kBlue;
  s2.transition_count = 1;
  s2.transitions[0] = to(0, C::kFixedProbability, 5);
  pfsm::State& s3 = c.pfsm.states[3] = state(B::kAvoidColour, rm41::Pheromone::kThin);
  s3.fov = F::kOmni;
  s3.colour = rm41::Colour::kRed;
  s3.transition_count = 2;
  s3.transitions[0] = to(0, C::kColourDetected, 50, F::kOmni, rm41::Colour::kRed);
  s3.transitions[1] = to(1, C::kFixedProbability, 10);
  return encode_or_throw(c);
}

}  // namespace phormica::sim::samples
