// The surrogate evaluation, for rehearsals only (bench/scale/, docs/deployment.md): a task answered in
// microseconds with a deterministic outcome of the real shape, without any physics. Displacement,
// angle, death and a full contact matrix (and joint targets when asked) come from a PRNG seeded by a
// hash of the genome's deterministic bytes and the removed legs, so NSGA-II, champions, signatures
// and recovery all see varied values, and the same individual always gets the same outcome.
//
// It must never be mistaken for physics: a surrogate worker says so in its hello and its settings
// hash differs (EvaluatorSettingsHash), so it cannot join a physics run nor a physics worker a
// surrogate run; the run records it (config `surrogate: true`, status, usage, results/SURROGATE.txt)
// and the report says SURROGATE in its title and on every figure.
#pragma once

#include <cstdint>

#include "common/eval/evaluate.h"
#include "proto/evaluation.pb.h"

namespace evosig::eval {

// The settings hash a worker sends in its hello and a master expects: the protocol defaults' hash
// for physics (unchanged), a different one for the surrogate.
std::uint64_t EvaluatorSettingsHash(bool surrogate);

// The written marker of a surrogate run's results (results/SURROGATE.txt): what it is and why.
inline constexpr const char* kSurrogateMarkerFile = "SURROGATE.txt";
inline constexpr const char* kSurrogateMarkerText =
    "SURROGATE: every result in this directory comes from the surrogate evaluation (common/eval/surrogate.h),\n"
    "a hash of each genome, not a physics simulation. It exists to rehearse a run's scale; no number here is\n"
    "a result about hexapods.\n";

// Validates the task and genome as Evaluate does (same errors), then answers without simulating.
// `trace` gets one sample per control step: the torso on a straight line to its end point, joint
// targets and angles from the same stream, the legs' segments NaN (there are no bodies).
v1::EvaluationResult SurrogateEvaluate(const v1::EvaluationTask& task, TraceSink* trace = nullptr);

}  // namespace evosig::eval
