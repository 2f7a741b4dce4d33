// Builds the final result tables from the jobs' part files, in a fixed order (config encodings,
// then replicate, then scenario), so they are byte-identical however the jobs were scheduled.
#pragma once

#include "master/config/context.h"

namespace evosig::jobs {

// Writes results/{evolution,champions,gait_frequency,signature,recovery,recovery_summary}.csv (each atomically:
// a temporary file renamed into place) from context.parts_dir into context.results_dir. Tables whose
// stage did not run are not written; a part file's last line without its newline is left out.
void MergeResults(const config::ExperimentContext& context);

}  // namespace evosig::jobs
