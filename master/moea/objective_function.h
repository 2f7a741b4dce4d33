// Turns evaluation outcomes into objectives (maximised). It sees the whole population being
// ranked at once because an objective may depend on the others (behavioural diversity, protocol §2).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "master/moea/objectives.h"

namespace evosig::moea {

template <typename Outcome>
class ObjectiveFunction {
 public:
  virtual ~ObjectiveFunction() = default;
  virtual std::size_t ObjectiveCount() const = 0;
  // One objective vector of ObjectiveCount() values per outcome, in the same order.
  virtual std::vector<Objectives> Compute(std::span<const Outcome* const> population) const = 0;
};

}  // namespace evosig::moea
