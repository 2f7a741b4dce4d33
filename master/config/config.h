// The experiment configuration: built-in presets, loading a text-format file on top of one,
// validation with errors that name the field, and translation into the libraries' settings.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "master/cluster/broker_settings.h"
#include "master/hexapod/champion.h"
#include "master/hexapod/genome_variation.h"
#include "master/hexapod/hexapod_objectives.h"
#include "proto/experiment.pb.h"

namespace evosig::config {

class InvalidConfig : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "smoke" (seconds, for tests), "demo" (every stage, minutes on 2 cores), "paper" (the protocol's numbers).
std::vector<std::string> PresetNames();
v1::ExperimentConfig Preset(const std::string& name);  // InvalidConfig for an unknown name

// `text` on top of its preset (field `preset`, default "paper"); repeated fields given in `text`
// replace the preset's. The result is complete and validated.
v1::ExperimentConfig ConfigFromText(const std::string& text, const std::string& source_name);
v1::ExperimentConfig LoadConfigFile(const std::string& path);

// Throws InvalidConfig naming the field and what is wrong with it.
void ValidateConfig(const v1::ExperimentConfig& config);

std::string ConfigToText(const v1::ExperimentConfig& config);

hexapod::GenomeVariationSettings VariationSettings(const v1::ExperimentConfig& config);
hexapod::HexapodObjectiveSettings ObjectiveSettings(const v1::ExperimentConfig& config);
hexapod::ChampionSettings ChampionSettingsOf(const v1::ExperimentConfig& config);
cluster::BrokerSettings BrokerSettingsOf(const v1::ExperimentConfig& config);

}  // namespace evosig::config
