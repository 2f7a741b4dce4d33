#include "master/config/context.h"

#include <fmt/format.h>

#include "common/random/rng.h"
#include "common/util/fnv1a.h"
#include "master/config/config.h"

namespace evosig::config {

ExperimentContext::ExperimentContext(v1::ExperimentConfig c, std::filesystem::path dir)
    : config(std::move(c)),
      run_dir(std::move(dir)),
      results_dir(run_dir / "results"),
      parts_dir(run_dir / "results" / "parts"),
      variation(VariationSettings(config)),
      champion(ChampionSettingsOf(config)),
      objectives(std::make_shared<hexapod::HexapodObjectiveFunction>(ObjectiveSettings(config))) {}

std::uint64_t ExperimentContext::SeedFor(const std::string& key) const {
  // FNV-1a of the key, then mixed with the experiment seed: stable across builds and platforms.
  return random::DeriveSeed(config.seed(), util::Fnv1a(key));
}

std::string ReplicateLabel(std::uint32_t replicate) { return fmt::format("r{:02d}", replicate); }

}  // namespace evosig::config
