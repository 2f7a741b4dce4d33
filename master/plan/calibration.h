// The cost of one evaluation on this machine, per encoding: CPU time on one core and physics steps,
// measured on random genomes and, when given, on evolved champions (evolved gaits live longer than
// random ones, so they cost more). CPU time, not wall time, so a busy machine changes it little.
#pragma once

#include <map>
#include <vector>

#include "proto/evaluation.pb.h"
#include "proto/genome.pb.h"
#include "proto/usage.pb.h"

namespace evosig::plan {

// Spends about `seconds` in all, shared equally among the encodings (and, within one, between
// random genomes and its champions); at least 2 evaluations of each kind.
std::vector<v1::EncodingCalibration> Calibrate(const v1::SimulationSettings& settings,
                                               const std::vector<v1::Encoding>& encodings, double seconds,
                                               const std::map<v1::Encoding, std::vector<v1::Genome>>& champions);

// For each damage scenario (its removed legs), the cost of a step relative to the intact robot's:
// the same random genomes of every encoding evaluated on both robots in turn, for about `seconds`.
std::vector<v1::ScenarioCalibration> CalibrateScenarios(const v1::SimulationSettings& settings,
                                                        const std::vector<v1::Encoding>& encodings,
                                                        const std::vector<std::vector<std::uint32_t>>& scenarios,
                                                        double seconds);

// CPU milliseconds per physics step: on champions when there are, else on random genomes.
double MillisecondsPerStep(const v1::EncodingCalibration& calibration);

}  // namespace evosig::plan
