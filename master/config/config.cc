#include "master/config/config.h"

#include <google/protobuf/text_format.h>

#include <cmath>
#include <set>

#include "common/genome/encoding.h"
#include "common/sim/settings.h"
#include "common/util/proto_io.h"
#include "master/cluster/broker_settings.h"

namespace evosig::config {
namespace {

v1::ExperimentConfig PaperPreset() {
  v1::ExperimentConfig c;
  c.set_preset("paper");
  c.set_name("paper");
  c.set_seed(1);
  for (auto e : genome::AllEncodings()) c.add_encodings(e);
  c.set_replicates(20);
  c.mutable_evolution()->set_population_size(100);
  c.mutable_evolution()->set_generations(8000);
  // The operators' numbers come from their settings' defaults (protocol §4), written once there.
  const moea::RealVariationSettings direct;
  auto* d = c.mutable_direct_variation();
  d->set_mutation_probability(direct.mutation_probability);
  d->set_mutation_eta(direct.mutation_eta);
  d->set_crossover_probability(direct.crossover_probability);
  d->set_crossover_eta(direct.crossover_eta);
  d->set_sbx_equal_genes(
      v1::SBX_EQUAL_GENES_HALF);  // the 2014 sferes2's (docs/fidelity.md); the generic core is textbook
  const hexapod::CppnMutationSettings cppn;
  auto* n = c.mutable_cppn_variation();
  n->set_weight_probability(cppn.weight_probability);
  n->set_weight_eta(cppn.weight_eta);
  n->set_activation_probability(cppn.activation_probability);
  n->set_add_connection_probability(cppn.add_connection_probability);
  n->set_delete_connection_probability(cppn.delete_connection_probability);
  n->set_add_neuron_probability(cppn.add_neuron_probability);
  n->set_delete_neuron_probability(cppn.delete_neuron_probability);
  n->set_max_neurons(static_cast<std::uint32_t>(cppn.max_neurons));
  n->set_max_connections(static_cast<std::uint32_t>(cppn.max_connections));
  n->set_add_connection_duplicates(cppn.add_connection_duplicates);
  c.mutable_mutation_intensity()->set_reading(v1::INTENSITY_SCALES_STEP);
  auto* o = c.mutable_objectives();
  o->set_goal_x(0);
  o->set_goal_y(25);
  o->set_distance_resolution(0.01);
  o->set_angle_resolution(0.01);
  o->set_dead_value(-10000);
  o->set_champion_max_angle_degrees(1.0);
  *c.mutable_simulation() = sim::DefaultSimulationSettings();
  auto* s = c.mutable_signature();
  s->set_enabled(true);
  s->set_mutants(1000);
  for (double k : {0.25, 1.0, 4.0}) s->add_intensities(k);
  s->set_unchanged_mutants(v1::UNCHANGED_MUTANTS_KEEP);
  auto* r = c.mutable_recovery();
  r->set_enabled(true);
  r->set_generations(10000);
  for (std::vector<std::uint32_t> legs : {std::vector<std::uint32_t>{1}, {1, 4}, {1, 3}}) {
    auto* scenario = r->add_scenarios();
    for (auto leg : legs) scenario->add_removed_legs(leg);
  }
  r->set_threshold(0.85);
  r->set_intensity(1.0);
  auto* k = c.mutable_cluster();
  const cluster::BrokerSettings broker;
  k->set_heartbeat_interval_ms(broker.heartbeat_interval_ms);
  k->set_liveness(broker.liveness);
  k->set_task_timeout_seconds(broker.task_timeout_seconds);
  k->set_max_attempts(broker.max_attempts);
  k->set_reuse_evaluations(true);
  c.mutable_checkpoint()->set_interval_seconds(600);
  c.mutable_checkpoint()->set_keep(3);
  return c;
}

v1::ExperimentConfig DemoPreset() {
  v1::ExperimentConfig c = PaperPreset();
  c.set_preset("demo");
  c.set_name("demo");
  c.set_replicates(2);
  c.mutable_evolution()->set_population_size(16);
  c.mutable_evolution()->set_generations(40);
  c.mutable_signature()->set_mutants(20);
  c.mutable_recovery()->set_generations(10);
  c.mutable_checkpoint()->set_interval_seconds(30);
  return c;
}

v1::ExperimentConfig SmokePreset() {
  v1::ExperimentConfig c = PaperPreset();
  c.set_preset("smoke");
  c.set_name("smoke");
  c.set_replicates(1);
  c.mutable_evolution()->set_population_size(8);
  c.mutable_evolution()->set_generations(3);
  c.mutable_signature()->set_mutants(4);
  c.mutable_recovery()->set_generations(1);
  // Fast failure detection so fault-injection tests finish quickly.
  c.mutable_cluster()->set_heartbeat_interval_ms(200);
  c.mutable_cluster()->set_task_timeout_seconds(30);
  c.mutable_checkpoint()->set_interval_seconds(1);
  return c;
}

[[noreturn]] void Bad(const std::string& field, const std::string& why) {
  throw InvalidConfig("config field '" + field + "' " + why);
}

void Probability(double p, const std::string& field) {
  if (!(p >= 0 && p <= 1)) Bad(field, "must be a probability in [0, 1], got " + std::to_string(p));
}
void Positive(double v, const std::string& field) {
  if (!(v > 0) || !std::isfinite(v)) Bad(field, "must be a finite number > 0, got " + std::to_string(v));
}

}  // namespace

std::vector<std::string> PresetNames() { return {"smoke", "demo", "paper"}; }

v1::ExperimentConfig Preset(const std::string& name) {
  if (name == "paper") return PaperPreset();
  if (name == "demo") return DemoPreset();
  if (name == "smoke") return SmokePreset();
  throw InvalidConfig("unknown preset '" + name + "' (known: smoke, demo, paper)");
}

v1::ExperimentConfig ConfigFromText(const std::string& text, const std::string& source_name) {
  v1::ExperimentConfig overrides;
  try {
    util::ParseText(text, overrides, source_name);
  } catch (const util::ProtoIoError& e) {
    throw InvalidConfig(e.what());
  }
  v1::ExperimentConfig config = Preset(overrides.preset().empty() ? "paper" : overrides.preset());
  // Repeated fields replace rather than append.
  if (overrides.encodings_size() > 0) config.clear_encodings();
  if (overrides.signature().intensities_size() > 0) config.mutable_signature()->clear_intensities();
  if (overrides.recovery().scenarios_size() > 0) config.mutable_recovery()->clear_scenarios();
  const std::string preset = config.preset();
  config.MergeFrom(overrides);
  if (overrides.preset().empty()) config.set_preset(preset);
  *config.mutable_simulation() = sim::CompleteSimulationSettings(config.simulation());
  ValidateConfig(config);
  return config;
}

v1::ExperimentConfig LoadConfigFile(const std::string& path) {
  std::string text;
  try {
    text = util::ReadWholeFile(path);
  } catch (const util::ProtoIoError& e) {
    throw InvalidConfig(std::string("cannot read the config: ") + e.what());
  }
  return ConfigFromText(text, path);
}

void ValidateConfig(const v1::ExperimentConfig& c) {
  if (c.encodings_size() == 0) Bad("encodings", "is empty");
  std::set<int> seen;
  for (int e : c.encodings()) {
    if (genome::EncodingName(static_cast<v1::Encoding>(e)) == "unknown")
      Bad("encodings", "has an unknown encoding " + std::to_string(e));
    if (!seen.insert(e).second)
      Bad("encodings", "lists " + std::string(genome::EncodingName(static_cast<v1::Encoding>(e))) + " twice");
  }
  if (c.replicates() < 1 || c.replicates() > 10000) Bad("replicates", "must be in [1, 10000]");
  const auto& ev = c.evolution();
  if (ev.population_size() < 4 || ev.population_size() % 4 != 0 || ev.population_size() > 100000)
    Bad("evolution.population_size",
        "must be a positive multiple of 4 (at most 100000), got " + std::to_string(ev.population_size()));
  if (ev.generations() > 10000000) Bad("evolution.generations", "must be at most 1e7");
  const auto& d = c.direct_variation();
  Probability(d.mutation_probability(), "direct_variation.mutation_probability");
  Probability(d.crossover_probability(), "direct_variation.crossover_probability");
  Positive(d.mutation_eta(), "direct_variation.mutation_eta");
  Positive(d.crossover_eta(), "direct_variation.crossover_eta");
  if (d.sbx_equal_genes() != v1::SBX_EQUAL_GENES_HALF && d.sbx_equal_genes() != v1::SBX_EQUAL_GENES_ZERO &&
      d.sbx_equal_genes() != v1::SBX_EQUAL_GENES_INHERIT)
    Bad("direct_variation.sbx_equal_genes",
        "must be SBX_EQUAL_GENES_HALF, SBX_EQUAL_GENES_ZERO or SBX_EQUAL_GENES_INHERIT");
  const auto reading = c.mutation_intensity().reading();
  if (reading != v1::INTENSITY_SCALES_STEP && reading != v1::INTENSITY_DIVIDES_ETA)
    Bad("mutation_intensity.reading", "must be INTENSITY_SCALES_STEP or INTENSITY_DIVIDES_ETA");
  const auto& n = c.cppn_variation();
  Probability(n.weight_probability(), "cppn_variation.weight_probability");
  Positive(n.weight_eta(), "cppn_variation.weight_eta");
  Probability(n.activation_probability(), "cppn_variation.activation_probability");
  Probability(n.add_connection_probability(), "cppn_variation.add_connection_probability");
  Probability(n.delete_connection_probability(), "cppn_variation.delete_connection_probability");
  Probability(n.add_neuron_probability(), "cppn_variation.add_neuron_probability");
  Probability(n.delete_neuron_probability(), "cppn_variation.delete_neuron_probability");
  if (n.max_neurons() < 8 || n.max_neurons() > static_cast<std::uint32_t>(genome::kMaxCppnNeurons))
    Bad("cppn_variation.max_neurons", "must be in [8, " + std::to_string(genome::kMaxCppnNeurons) + "]");
  if (n.max_connections() < 16 || n.max_connections() > static_cast<std::uint32_t>(genome::kMaxCppnConnections))
    Bad("cppn_variation.max_connections", "must be in [16, " + std::to_string(genome::kMaxCppnConnections) + "]");
  if (!n.has_add_connection_duplicates()) Bad("cppn_variation.add_connection_duplicates", "is missing");
  const auto& o = c.objectives();
  if (!std::isfinite(o.goal_x()) || !std::isfinite(o.goal_y())) Bad("objectives.goal_x/goal_y", "must be finite");
  if (!(o.distance_resolution() >= 0) || !(o.angle_resolution() >= 0)) Bad("objectives.*_resolution", "must be >= 0");
  if (!std::isfinite(o.dead_value())) Bad("objectives.dead_value", "must be finite");
  if (!(o.champion_max_angle_degrees() >= 0)) Bad("objectives.champion_max_angle_degrees", "must be >= 0");
  try {
    sim::ValidateSimulationSettings(c.simulation());
  } catch (const sim::InvalidSettings& e) {
    throw InvalidConfig(std::string("config field 'simulation': ") + e.what());
  }
  const auto& s = c.signature();
  if (s.enabled()) {
    if (s.mutants() < 1 || s.mutants() > 1000000) Bad("signature.mutants", "must be in [1, 1e6]");
    if (s.intensities_size() == 0) Bad("signature.intensities", "is empty");
    for (double k : s.intensities()) Positive(k, "signature.intensities");
    if (s.unchanged_mutants() != v1::UNCHANGED_MUTANTS_KEEP && s.unchanged_mutants() != v1::UNCHANGED_MUTANTS_REDRAW)
      Bad("signature.unchanged_mutants", "must be UNCHANGED_MUTANTS_KEEP or UNCHANGED_MUTANTS_REDRAW");
  }
  const auto& r = c.recovery();
  if (r.enabled()) {
    if (r.generations() < 1 || r.generations() > 10000000) Bad("recovery.generations", "must be in [1, 1e7]");
    if (r.scenarios_size() == 0) Bad("recovery.scenarios", "is empty");
    for (int i = 0; i < r.scenarios_size(); ++i) {
      std::set<std::uint32_t> legs;
      for (auto leg : r.scenarios(i).removed_legs())
        if (leg > 5 || !legs.insert(leg).second)
          Bad("recovery.scenarios[" + std::to_string(i) + "]", "must list distinct legs in 0..5");
      if (legs.empty() || legs.size() > 5)
        Bad("recovery.scenarios[" + std::to_string(i) + "]", "must remove 1 to 5 legs");
    }
    Positive(r.threshold(), "recovery.threshold");
    Positive(r.intensity(), "recovery.intensity");
  }
  const auto& k = c.cluster();
  if (k.heartbeat_interval_ms() < 10 || k.heartbeat_interval_ms() > 600000)
    Bad("cluster.heartbeat_interval_ms", "must be in [10, 600000]");
  if (k.liveness() < 1 || k.liveness() > 1000) Bad("cluster.liveness", "must be in [1, 1000]");
  Positive(k.task_timeout_seconds(), "cluster.task_timeout_seconds");
  if (k.max_attempts() < 1 || k.max_attempts() > 100) Bad("cluster.max_attempts", "must be in [1, 100]");
  Positive(c.checkpoint().interval_seconds(), "checkpoint.interval_seconds");
  if (c.checkpoint().keep() < 1 || c.checkpoint().keep() > 1000) Bad("checkpoint.keep", "must be in [1, 1000]");
}

std::string ConfigToText(const v1::ExperimentConfig& config) {
  std::string text;
  google::protobuf::TextFormat::Printer printer;
  printer.PrintToString(config, &text);
  return text;
}

hexapod::GenomeVariationSettings VariationSettings(const v1::ExperimentConfig& c) {
  hexapod::GenomeVariationSettings v;
  v.direct.mutation_probability = c.direct_variation().mutation_probability();
  v.direct.mutation_eta = c.direct_variation().mutation_eta();
  v.direct.crossover_probability = c.direct_variation().crossover_probability();
  v.direct.crossover_eta = c.direct_variation().crossover_eta();
  switch (c.direct_variation().sbx_equal_genes()) {
    case v1::SBX_EQUAL_GENES_INHERIT:
      v.direct.equal_genes = moea::SbxEqualGenes::kInherit;
      break;
    case v1::SBX_EQUAL_GENES_ZERO:
      v.direct.equal_genes = moea::SbxEqualGenes::kZero;
      break;
    default:
      v.direct.equal_genes = moea::SbxEqualGenes::kHalf;
      break;
  }
  const auto reading = c.mutation_intensity().reading() == v1::INTENSITY_DIVIDES_ETA
                           ? moea::IntensityReading::kDividesEta
                           : moea::IntensityReading::kScalesStep;
  v.direct.intensity_reading = reading;
  v.cppn.intensity_reading = reading;
  const auto& n = c.cppn_variation();
  v.cppn.weight_probability = n.weight_probability();
  v.cppn.weight_eta = n.weight_eta();
  v.cppn.activation_probability = n.activation_probability();
  v.cppn.add_connection_probability = n.add_connection_probability();
  v.cppn.delete_connection_probability = n.delete_connection_probability();
  v.cppn.add_neuron_probability = n.add_neuron_probability();
  v.cppn.delete_neuron_probability = n.delete_neuron_probability();
  v.cppn.max_neurons = static_cast<int>(n.max_neurons());
  v.cppn.max_connections = static_cast<int>(n.max_connections());
  v.cppn.add_connection_duplicates = n.add_connection_duplicates();
  return v;
}

hexapod::HexapodObjectiveSettings ObjectiveSettings(const v1::ExperimentConfig& c) {
  hexapod::HexapodObjectiveSettings o;
  o.goal_x = c.objectives().goal_x();
  o.goal_y = c.objectives().goal_y();
  o.distance_resolution = c.objectives().distance_resolution();
  o.angle_resolution = c.objectives().angle_resolution();
  o.dead_value = c.objectives().dead_value();
  return o;
}

hexapod::ChampionSettings ChampionSettingsOf(const v1::ExperimentConfig& c) {
  hexapod::ChampionSettings s;
  s.max_angle_degrees = c.objectives().champion_max_angle_degrees();
  s.objectives = ObjectiveSettings(c);
  return s;
}

cluster::BrokerSettings BrokerSettingsOf(const v1::ExperimentConfig& c) {
  cluster::BrokerSettings b;
  b.heartbeat_interval_ms = c.cluster().heartbeat_interval_ms();
  b.liveness = c.cluster().liveness();
  b.task_timeout_seconds = c.cluster().task_timeout_seconds();
  b.max_attempts = c.cluster().max_attempts();
  return b;
}

}  // namespace evosig::config
