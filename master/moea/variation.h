// What NSGA-II needs to know about a genome type: how to draw one, cross two and mutate one.
// The algorithm owns the random stream and passes it in, so a run is reproducible from its seed.
#pragma once

#include <utility>

#include "common/random/rng.h"

namespace evosig::moea {

template <typename Genome>
class Variation {
 public:
  virtual ~Variation() = default;
  virtual Genome Random(random::Rng& rng) const = 0;
  // The two children of parents a and b, before mutation.
  virtual std::pair<Genome, Genome> Cross(const Genome& a, const Genome& b, random::Rng& rng) const = 0;
  virtual void Mutate(Genome& genome, random::Rng& rng) const = 0;
};

}  // namespace evosig::moea
