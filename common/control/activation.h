// The CPPN activation functions of protocol §3.1.
#pragma once

#include <algorithm>
#include <cmath>

#include "proto/genome.pb.h"

namespace evosig::control {

inline double Activate(v1::Activation function, double p) {
  switch (function) {
    case v1::ACTIVATION_SINE:
      return std::sin(p);
    case v1::ACTIVATION_SIGMOID:
      return 2.0 * (1.0 / (1.0 + std::exp(-p)) - 0.5);
    case v1::ACTIVATION_GAUSSIAN:
      return std::exp(-p * p);
    case v1::ACTIVATION_LINEAR:
      return std::clamp(p, -3.0, 3.0) / 3.0;
    case v1::ACTIVATION_TANH_SINE:
      return std::tanh(4.0 * std::sin(p));
    default:
      return 0.0;  // unreachable for a validated genome
  }
}

}  // namespace evosig::control
