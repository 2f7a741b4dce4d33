// Genome -> controller for each of the five encodings.
#include <stdexcept>

#include "common/control/ann_controller.h"
#include "common/control/controller.h"
#include "common/control/cpg_controller.h"
#include "common/control/supg_controller.h"

namespace evosig {

std::unique_ptr<Controller> Develop(const v1::Genome& genome, const v1::SimulationSettings& settings) {
  const double cpg_dt =
      settings.cpg_timing() == v1::CPG_TIMING_ORIGINAL_CODE ? settings.cpg_original_dt() : settings.control_step();
  const PhaseReset feedback = settings.cpg_reset_order() == v1::CPG_RESET_BEFORE_INTEGRATION
                                  ? PhaseReset::kBeforeIntegration
                                  : PhaseReset::kAfterIntegration;
  switch (genome.encoding()) {
    case v1::ENCODING_DIRECT:
      return std::make_unique<CpgController>(CpgParametersFromGenes(genome, settings), PhaseReset::kNone, cpg_dt);
    case v1::ENCODING_CPG:
      return std::make_unique<CpgController>(CpgParametersFromCppn(Cppn(genome.cppn()), settings), PhaseReset::kNone,
                                             cpg_dt);
    case v1::ENCODING_CPG_FB:
      return std::make_unique<CpgController>(CpgParametersFromCppn(Cppn(genome.cppn()), settings), feedback, cpg_dt);
    case v1::ENCODING_ANN:
      return std::make_unique<AnnController>(Cppn(genome.cppn()), settings);
    case v1::ENCODING_SUPG:
      return std::make_unique<SupgController>(Cppn(genome.cppn()), settings);
    default:
      throw std::invalid_argument("Develop: unknown encoding");
  }
}

}  // namespace evosig
