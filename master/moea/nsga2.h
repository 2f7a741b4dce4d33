// NSGA-II as in sferes2 (protocol §5), driven from outside by ask/tell so that evaluations can run
// anywhere and in any order:
//
//   Nsga2<Genome, Outcome> ea(settings, variation, objectives, Rng(seed));
//   for (;;) {
//     const auto& batch = ea.Ask();           // first: the initial population; then 100 children
//     ea.Tell(EvaluateAll(batch));            // outcomes in the order of the batch
//   }
//
// One generation (Ask + Tell): mating pairs by binary tournaments over two permutations of the
// parents (moea/tournament.h), each pair crossed into two children, every child mutated;
// only the children are evaluated; parents and children are merged (parents first), the
// objective function computes the objectives of all of them together (so obj2 is recomputed on
// the merged set), and RankAndSelect (moea/environmental_selection.h) keeps the new parents.
// The algorithm knows nothing of genomes or evaluations beyond the Variation and the
// ObjectiveFunction it is given (the "problem"), and nothing of sockets.
//
// Everything that determines the continuation of a run is in Nsga2State; Restore(state) followed
// by the same Tells gives bit-identical populations.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/random/rng.h"
#include "master/moea/environmental_selection.h"
#include "master/moea/objective_function.h"
#include "master/moea/objectives.h"
#include "master/moea/tournament.h"
#include "master/moea/variation.h"

namespace evosig::moea {

struct Nsga2Settings {
  std::size_t population_size = 100;  // a positive multiple of 4
};

template <typename Genome, typename Outcome>
struct Individual {
  Genome genome;
  Outcome outcome;
  // From the ranking that kept this individual. obj2 depends on the population it was ranked in,
  // so these cannot be recomputed from the survivors alone and belong to the saved state.
  Objectives objectives;
  std::size_t rank = 0;
  double crowding = 0.0;
};

template <typename Genome, typename Outcome>
struct Nsga2State {
  // Completed generations of children; 0 also before the initial population is told.
  std::uint64_t generation = 0;
  // The current parents in their ranked order; empty until the initial population is told.
  std::vector<Individual<Genome, Outcome>> parents;
  // The batch handed out by Ask and not yet told (empty between generations).
  std::vector<Genome> pending;
  random::Rng::State rng{};
};

template <typename Genome, typename Outcome>
class Nsga2 {
 public:
  using IndividualT = Individual<Genome, Outcome>;
  using StateT = Nsga2State<Genome, Outcome>;

  // The initial population is `initial` when given (e.g. mutants of a champion, protocol §6.4; at
  // least population_size of them, the best population_size survive), else population_size
  // genomes from variation->Random.
  Nsga2(Nsga2Settings settings, std::shared_ptr<const Variation<Genome>> variation,
        std::shared_ptr<const ObjectiveFunction<Outcome>> objectives, random::Rng rng, std::vector<Genome> initial = {})
      : settings_(settings),
        variation_(std::move(variation)),
        objectives_(std::move(objectives)),
        rng_(rng),
        initial_(std::move(initial)) {
    if (settings_.population_size == 0 || settings_.population_size % 4 != 0)
      throw std::invalid_argument("NSGA-II population size must be a positive multiple of 4, not " +
                                  std::to_string(settings_.population_size));
    if (!variation_ || !objectives_) throw std::invalid_argument("NSGA-II needs a variation and an objective function");
    if (!initial_.empty() && initial_.size() < settings_.population_size)
      throw std::invalid_argument("an initial population smaller than the population size");
  }

  // Continues a run from its saved state (same settings, variation and objective function).
  static Nsga2 Restore(Nsga2Settings settings, std::shared_ptr<const Variation<Genome>> variation,
                       std::shared_ptr<const ObjectiveFunction<Outcome>> objectives, StateT state) {
    Nsga2 ea(settings, std::move(variation), std::move(objectives), random::Rng::FromState(state.rng));
    if (!state.parents.empty() && state.parents.size() != settings.population_size)
      throw std::invalid_argument("saved NSGA-II state has " + std::to_string(state.parents.size()) +
                                  " parents, expected " + std::to_string(settings.population_size));
    for (const auto& p : state.parents)
      if (p.objectives.size() != ea.objectives_->ObjectiveCount())
        throw std::invalid_argument("saved NSGA-II parent has the wrong number of objectives");
    ea.generation_ = state.generation;
    ea.parents_ = std::move(state.parents);
    ea.pending_ = std::move(state.pending);
    return ea;
  }

  // The batch awaiting evaluation, making it first if there is none: the initial population
  // before the first Tell, afterwards population_size children. Calling Ask again before Tell
  // returns the same batch (so a restored run re-sends what was outstanding). The reference is
  // valid until the next Tell.
  const std::vector<Genome>& Ask() {
    if (!pending_.empty()) return pending_;
    if (parents_.empty()) {
      if (!initial_.empty()) {
        pending_ = std::move(initial_);
        initial_.clear();
      } else {
        pending_.reserve(settings_.population_size);
        for (std::size_t i = 0; i < settings_.population_size; ++i) pending_.push_back(variation_->Random(rng_));
      }
      return pending_;
    }
    std::vector<Objectives> objectives;
    std::vector<double> crowding;
    objectives.reserve(parents_.size());
    crowding.reserve(parents_.size());
    for (const auto& p : parents_) {
      objectives.push_back(p.objectives);
      crowding.push_back(p.crowding);
    }
    const auto pairs = SelectMatingPairs(objectives, crowding, rng_);
    pending_.reserve(2 * pairs.size());
    for (const auto& [a, b] : pairs) {
      auto children = variation_->Cross(parents_[a].genome, parents_[b].genome, rng_);
      pending_.push_back(std::move(children.first));
      pending_.push_back(std::move(children.second));
    }
    for (auto& child : pending_) variation_->Mutate(child, rng_);
    return pending_;
  }

  // The outcomes of the batch returned by Ask, in its order. Ranks parents + batch and keeps the
  // new parents. Throws std::logic_error without a pending batch and std::invalid_argument on a
  // size mismatch or non-finite objectives (then the state is unchanged).
  void Tell(std::vector<Outcome> outcomes) {
    if (pending_.empty()) throw std::logic_error("NSGA-II Tell without a pending Ask");
    if (outcomes.size() != pending_.size())
      throw std::invalid_argument("NSGA-II Tell got " + std::to_string(outcomes.size()) + " outcomes for a batch of " +
                                  std::to_string(pending_.size()));
    const bool initial = parents_.empty();
    std::vector<const Outcome*> merged;
    merged.reserve(parents_.size() + outcomes.size());
    for (const auto& p : parents_) merged.push_back(&p.outcome);
    for (const auto& o : outcomes) merged.push_back(&o);
    std::vector<Objectives> objectives = objectives_->Compute(merged);
    CheckObjectives(objectives, merged.size());

    const Ranking ranking = RankAndSelect(objectives, settings_.population_size);
    std::vector<IndividualT> next;
    next.reserve(ranking.survivors.size());
    const std::size_t parent_count = parents_.size();
    for (std::size_t i : ranking.survivors) {
      IndividualT individual =
          i < parent_count
              ? std::move(parents_[i])
              : IndividualT{std::move(pending_[i - parent_count]), std::move(outcomes[i - parent_count]), {}, 0, 0.0};
      individual.objectives = std::move(objectives[i]);
      individual.rank = ranking.rank[i];
      individual.crowding = ranking.crowding[i];
      next.push_back(std::move(individual));
    }
    parents_ = std::move(next);
    pending_.clear();
    if (!initial) ++generation_;
  }

  const Nsga2Settings& settings() const { return settings_; }
  const std::vector<IndividualT>& population() const { return parents_; }
  const std::vector<Genome>& pending() const { return pending_; }
  std::uint64_t generation() const { return generation_; }
  const random::Rng& rng() const { return rng_; }

  StateT State() const { return StateT{generation_, parents_, pending_, rng_.state()}; }

 private:
  void CheckObjectives(const std::vector<Objectives>& objectives, std::size_t expected) const {
    if (objectives.size() != expected)
      throw std::invalid_argument("objective function returned " + std::to_string(objectives.size()) + " vectors for " +
                                  std::to_string(expected) + " individuals");
    for (const auto& o : objectives) {
      if (o.size() != objectives_->ObjectiveCount()) throw std::invalid_argument("objective vector of the wrong size");
      for (double v : o)
        if (!std::isfinite(v)) throw std::invalid_argument("non-finite objective");
    }
  }

  Nsga2Settings settings_;
  std::shared_ptr<const Variation<Genome>> variation_;
  std::shared_ptr<const ObjectiveFunction<Outcome>> objectives_;
  random::Rng rng_;
  std::vector<Genome> initial_;
  std::uint64_t generation_ = 0;
  std::vector<IndividualT> parents_;
  std::vector<Genome> pending_;
};

}  // namespace evosig::moea
