#include "master/jobs/nsga2_state_message.h"

#include <stdexcept>

namespace evosig::jobs {

v1::Nsga2StateMessage Nsga2StateToMessage(const HexapodNsga2::StateT& state) {
  v1::Nsga2StateMessage m;
  m.set_generation(state.generation);
  for (const auto& p : state.parents) {
    auto* i = m.add_parents();
    *i->mutable_genome() = p.genome;
    *i->mutable_outcome() = p.outcome;
    for (double o : p.objectives) i->add_objectives(o);
    i->set_rank(p.rank);
    i->set_crowding(p.crowding);
  }
  for (const auto& g : state.pending) *m.add_pending() = g;
  for (auto word : state.rng) m.add_rng(word);
  return m;
}

HexapodNsga2::StateT Nsga2StateFromMessage(const v1::Nsga2StateMessage& m) {
  if (m.rng_size() != 4)
    throw std::invalid_argument("NSGA-II state has " + std::to_string(m.rng_size()) + " RNG words, not 4");
  HexapodNsga2::StateT state;
  state.generation = m.generation();
  for (const auto& i : m.parents()) {
    HexapodNsga2::IndividualT p;
    p.genome = i.genome();
    p.outcome = i.outcome();
    p.objectives.assign(i.objectives().begin(), i.objectives().end());
    p.rank = i.rank();
    p.crowding = i.crowding();
    state.parents.push_back(std::move(p));
  }
  state.pending.assign(m.pending().begin(), m.pending().end());
  for (int k = 0; k < 4; ++k) state.rng[k] = m.rng(k);
  return state;
}

}  // namespace evosig::jobs
