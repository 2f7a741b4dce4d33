// Genome -> controller: the five built-in encodings' factories, and any registered beside them.
#include <map>
#include <stdexcept>
#include <string>

#include "common/control/ann_controller.h"
#include "common/control/controller.h"
#include "common/control/cpg_controller.h"
#include "common/control/supg_controller.h"

namespace evosig::control {
namespace {

double CpgStep(const v1::SimulationSettings& s) {
  return s.cpg_timing() == v1::CPG_TIMING_ORIGINAL_CODE ? s.cpg_original_dt() : s.control_step();
}

std::unique_ptr<Controller> DevelopDirect(const v1::Genome& genome, const v1::SimulationSettings& s) {
  return std::make_unique<CpgController>(CpgParametersFromGenes(genome, s), PhaseReset::kNone, CpgStep(s));
}
std::unique_ptr<Controller> DevelopCpg(const v1::Genome& genome, const v1::SimulationSettings& s) {
  return std::make_unique<CpgController>(CpgParametersFromCppn(Cppn(genome.cppn()), s), PhaseReset::kNone, CpgStep(s));
}
std::unique_ptr<Controller> DevelopCpgFeedback(const v1::Genome& genome, const v1::SimulationSettings& s) {
  const PhaseReset order = s.cpg_reset_order() == v1::CPG_RESET_BEFORE_INTEGRATION ? PhaseReset::kBeforeIntegration
                                                                                   : PhaseReset::kAfterIntegration;
  return std::make_unique<CpgController>(CpgParametersFromCppn(Cppn(genome.cppn()), s), order, CpgStep(s));
}
std::unique_ptr<Controller> DevelopAnn(const v1::Genome& genome, const v1::SimulationSettings& s) {
  return std::make_unique<AnnController>(Cppn(genome.cppn()), s);
}
std::unique_ptr<Controller> DevelopSupg(const v1::Genome& genome, const v1::SimulationSettings& s) {
  return std::make_unique<SupgController>(Cppn(genome.cppn()), s);
}

std::map<int, ControllerFactory>& Factories() {
  static std::map<int, ControllerFactory> factories = {
      {v1::ENCODING_DIRECT, &DevelopDirect},      {v1::ENCODING_CPG, &DevelopCpg},
      {v1::ENCODING_CPG_FB, &DevelopCpgFeedback}, {v1::ENCODING_ANN, &DevelopAnn},
      {v1::ENCODING_SUPG, &DevelopSupg},
  };
  return factories;
}

}  // namespace

void RegisterEncoding(const genome::EncodingTraits& traits, ControllerFactory develop) {
  if (develop == nullptr) throw std::invalid_argument("RegisterEncoding: no controller factory");
  genome::RegisterEncodingTraits(traits);
  Factories()[traits.encoding] = develop;
}

std::unique_ptr<Controller> Develop(const v1::Genome& genome, const v1::SimulationSettings& settings) {
  const auto it = Factories().find(genome.encoding());
  if (it == Factories().end())
    throw std::invalid_argument("Develop: unknown encoding " + std::to_string(static_cast<int>(genome.encoding())));
  return it->second(genome, settings);
}

}  // namespace evosig::control
