#include "master/accounting/evaluation_tally.h"

#include <stdexcept>

namespace evosig::accounting {

void SaveTallies(const EvaluationTallies& tallies,
                 google::protobuf::RepeatedPtrField<v1::EvaluationTallyMessage>* messages) {
  messages->Clear();
  for (const auto& [key, t] : tallies) {
    auto* m = messages->Add();
    m->set_stage(jobs::StageName(key.first));
    m->set_encoding(key.second);
    m->set_tasks(t.tasks);
    m->set_reused(t.reused);
    m->set_physics_steps(t.physics_steps);
    m->set_rows_planned(t.rows_planned);
    m->set_rows_simulated(t.rows_simulated);
  }
}

EvaluationTallies LoadTallies(const google::protobuf::RepeatedPtrField<v1::EvaluationTallyMessage>& messages) {
  EvaluationTallies tallies;
  for (const auto& m : messages) {
    jobs::Stage stage;
    if (!jobs::StageFromName(m.stage(), stage))
      throw std::invalid_argument("evaluation tally of unknown stage '" + m.stage() + "'");
    if (m.reused() > m.tasks()) throw std::invalid_argument("evaluation tally reuses more than its tasks");
    EvaluationTally& t = tallies[{stage, m.encoding()}];
    t.tasks += m.tasks();
    t.reused += m.reused();
    t.physics_steps += m.physics_steps();
    t.rows_planned += m.rows_planned();
    t.rows_simulated += m.rows_simulated();
  }
  return tallies;
}

}  // namespace evosig::accounting
