// Where things sit on the robot's two substrates: the 4 x 3 oscillator grid of the CPG (protocol §3.2)
// and the 12 servo positions used by SUPG and ANN (protocol §3.4).
#pragma once

#include <array>

namespace evosig::control {

inline constexpr int kLegs = 6;
inline constexpr int kControlledJoints = 12;  // per leg: s1 (hip), s2 (s3 follows as -s2)
inline constexpr int kOscillators = 12;
inline constexpr int kTreeCouplings = 11;

struct Point2 {
  double x, y;
};

// Oscillator i on the grid, numbered row by row.
inline constexpr std::array<double, 4> kGridColumns = {-0.6, -0.4, 0.4, 0.6};
inline constexpr std::array<double, 3> kGridRows = {0.5, 0.0, -0.5};
inline constexpr Point2 OscillatorPosition(int i) { return {kGridColumns[i % 4], kGridRows[i / 4]}; }

// leg -> (oscillator driving s1, oscillator driving s2).
inline constexpr std::array<std::array<int, 2>, kLegs> kLegOscillators = {
    {{2, 3}, {6, 7}, {10, 11}, {9, 8}, {5, 4}, {1, 0}}};

// The 11 encoded couplings (a spanning tree of the grid), in genome order.
inline constexpr std::array<std::array<int, 2>, kTreeCouplings> kTreeCouplingPairs = {
    {{0, 1}, {2, 3}, {4, 5}, {5, 6}, {6, 7}, {8, 9}, {10, 11}, {1, 5}, {2, 6}, {5, 9}, {6, 10}}};

// Servo substrate position of (leg, joint): joint 0 = s1, joint 1 = s2.
inline constexpr std::array<std::array<Point2, 2>, kLegs> kServoPositions = {{
    {{{0.4, 0.5}, {0.6, 0.5}}},
    {{{0.4, 0.0}, {0.6, 0.0}}},
    {{{0.4, -0.5}, {0.6, -0.5}}},
    {{{-0.4, -0.5}, {-0.6, -0.5}}},
    {{{-0.4, 0.0}, {-0.6, 0.0}}},
    {{{-0.4, 0.5}, {-0.6, 0.5}}},
}};

// Joint targets of one control step: [leg][0] = s1, [leg][1] = s2, in radians.
using JointTargets = std::array<std::array<double, 2>, kLegs>;
using FootContacts = std::array<bool, kLegs>;

}  // namespace evosig::control
