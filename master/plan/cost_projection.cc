#include "master/plan/cost_projection.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/genome/encoding.h"
#include "master/accounting/planned_tasks.h"
#include "master/plan/calibration.h"

namespace evosig::plan {

namespace {

const v1::EncodingCalibration* CalibrationOf(const std::vector<v1::EncodingCalibration>& all, v1::Encoding e) {
  for (const auto& c : all)
    if (c.encoding() == e) return &c;
  return nullptr;
}

// Rows each result table will have (the jobs' part files hold the same rows again).
std::map<std::string, std::uint64_t> PlannedRows(const v1::ExperimentConfig& c) {
  const std::uint64_t runs = static_cast<std::uint64_t>(c.encodings_size()) * c.replicates();
  const std::uint64_t scenarios = c.recovery().enabled() ? c.recovery().scenarios_size() : 0;
  std::map<std::string, std::uint64_t> rows{{"evolution.csv", runs * (c.evolution().generations() + 1ULL)},
                                            {"champions.csv", runs},
                                            {"gait_frequency.csv", runs}};
  if (c.signature().enabled())
    rows["signature.csv"] =
        runs * c.signature().mutants() * static_cast<std::uint64_t>(c.signature().intensities_size());
  if (scenarios > 0) {
    rows["recovery.csv"] = runs * scenarios * (c.recovery().generations() + 1ULL);
    rows["recovery_summary.csv"] = runs * scenarios;
  }
  return rows;
}

std::string Bytes(double b) {
  if (b >= 1e12) return fmt::format("{:.1f} TB", b / 1e12);
  if (b >= 1e9) return fmt::format("{:.1f} GB", b / 1e9);
  if (b >= 1e6) return fmt::format("{:.1f} MB", b / 1e6);
  if (b >= 1e3) return fmt::format("{:.1f} kB", b / 1e3);
  return fmt::format("{:.0f} B", b);
}

std::string Hours(double h) {
  if (h >= 48) return fmt::format("{:.1f} days", h / 24);
  if (h >= 1) return fmt::format("{:.1f} h", h);
  return fmt::format("{:.1f} min", h * 60);
}

}  // namespace

v1::CostPlan ProjectCost(const v1::ExperimentConfig& config, const std::vector<v1::EncodingCalibration>& calibration,
                         const MeasuredRun* run, const PlanRequest& request,
                         const std::vector<v1::ScenarioCalibration>& scenario_costs) {
  v1::CostPlan plan;
  // The recovery stage's tasks are shared equally among its scenarios.
  double recovery_step_ratio = 1;
  if (!scenario_costs.empty()) {
    recovery_step_ratio = 0;
    for (const auto& s : scenario_costs) {
      recovery_step_ratio += s.step_ratio() / static_cast<double>(scenario_costs.size());
      *plan.add_scenarios() = s;
    }
  }
  plan.set_experiment(config.name());
  if (run) plan.set_measured_run(run->dir.string());
  for (const auto& c : calibration) *plan.add_calibration() = c;
  double core_hours = 0, core_hours_without_reuse = 0, evaluated = 0, slowest_ms = 0;
  std::uint64_t tasks = 0;
  for (const auto& [key, planned] : accounting::PlannedTasks(config)) {
    const auto [stage, encoding] = key;
    const v1::EncodingCalibration* cal = CalibrationOf(calibration, encoding);
    if (!cal) throw std::invalid_argument(fmt::format("no calibration of encoding {}", genome::EncodingName(encoding)));
    v1::StageCost* s = plan.add_stages();
    s->set_stage(jobs::StageName(stage));
    s->set_encoding(encoding);
    s->set_tasks(planned.tasks);
    double steps = cal->random_steps(), reuse = 0;
    s->set_source("calibration (random genomes), no reuse");
    if (run) {
      const auto measured = run->tallies.find(key);
      if (measured != run->tallies.end() && measured->second.tasks > 0) {
        const accounting::EvaluationTally& t = measured->second;
        reuse = static_cast<double>(t.reused) / static_cast<double>(t.tasks);
        if (t.evaluated() > 0) steps = static_cast<double>(t.physics_steps) / static_cast<double>(t.evaluated());
        if (t.rows_planned > 0)
          s->set_death_saving(1.0 - static_cast<double>(t.rows_simulated) / static_cast<double>(t.rows_planned));
        s->set_source(fmt::format("measured in the run ({} tasks)", t.tasks));
      }
    }
    const double ms = MillisecondsPerStep(*cal) * steps * (stage == jobs::Stage::kRecovery ? recovery_step_ratio : 1.0);
    s->set_reuse_share(reuse);
    s->set_steps_per_evaluation(steps);
    s->set_ms_per_evaluation(ms);
    const double left = static_cast<double>(planned.tasks) * (1 - reuse);
    s->set_core_hours(left * ms / 3.6e6);
    core_hours += s->core_hours();
    core_hours_without_reuse += static_cast<double>(planned.tasks) * ms / 3.6e6;
    evaluated += left;
    tasks += planned.tasks;
    slowest_ms = std::max(slowest_ms, ms);
  }
  plan.set_tasks(tasks);
  plan.set_evaluated(evaluated);
  plan.set_core_hours(core_hours);
  plan.set_core_hours_without_reuse(core_hours_without_reuse);
  // A run's generations follow one another (evolution, then recovery): each costs at least one
  // evaluation, whatever the number of cores.
  const double generations = config.evolution().generations() + 1.0 +
                             (config.recovery().enabled() ? config.recovery().generations() + 1.0 : 0.0);
  plan.set_critical_path_hours(generations * slowest_ms / 3.6e6);
  // More cores than tasks in flight at once do not help.
  const std::uint64_t runs = static_cast<std::uint64_t>(config.encodings_size()) * config.replicates();
  const std::uint64_t scenarios = config.recovery().enabled() ? config.recovery().scenarios_size() : 0;
  const std::uint64_t widest = runs * std::max<std::uint64_t>(1, scenarios) * config.evolution().population_size();
  std::uint32_t cores = request.cores;
  if (request.hours > 0) {
    plan.set_hours(request.hours);
    cores = static_cast<std::uint32_t>(std::min<double>(std::ceil(core_hours / request.hours), widest));
  }
  if (cores == 0) cores = 1;
  plan.set_cores(cores);
  plan.set_wall_hours(std::max(core_hours / cores, plan.critical_path_hours()));
  plan.set_slurm_array_size(cores);
  if (run) {
    double results =
        static_cast<double>(run->other_results_bytes) + static_cast<double>(runs * run->bytes_per_champion);
    for (const auto& [table, rows] : PlannedRows(config)) {
      const auto per_row = run->bytes_per_row.find(table);
      if (per_row != run->bytes_per_row.end()) results += 2.0 * static_cast<double>(rows) * per_row->second;
    }
    plan.set_results_bytes(static_cast<std::uint64_t>(results));
    // Every job keeps its population in the checkpoint, finished or not; a running one its batch too.
    const double individuals = PlannedCheckpointIndividuals(config);
    const double checkpoint = individuals * run->checkpoint_bytes_per_individual;
    plan.set_checkpoint_bytes(static_cast<std::uint64_t>(checkpoint));
    // The master holds that state about three times (jobs, tasks at the broker, the checkpoint being
    // serialized) over what the measured run needed: the growth is what the model adds to the
    // measured run's own width (none at the same width: the prediction is then the measured peak).
    // Tasks beyond the scheduler's admission window are not held (master/scheduling/scheduler.h), so the
    // signature burst of a wider run adds nothing more.
    const double growth =
        std::max(0.0, (individuals - run->planned_individuals) * run->checkpoint_bytes_per_individual);
    plan.set_master_memory_bytes(run->usage.master_peak_rss_bytes() + static_cast<std::uint64_t>(3 * growth));
  }
  return plan;
}

std::string FormatCostPlan(const v1::CostPlan& p) {
  std::string out = fmt::format("Cost plan of experiment '{}'{}\n\n", p.experiment(),
                                p.measured_run().empty() ? "" : " (rates measured in " + p.measured_run() + ")");
  out += "Calibration on this machine (CPU time of one core):\n";
  out += fmt::format("  {:<8} {:>10} {:>10} {:>8} {:>12} {:>10} {:>8}\n", "encoding", "random ms", "steps", "n",
                     "champion ms", "steps", "n");
  for (const auto& c : p.calibration())
    out += fmt::format("  {:<8} {:>10.1f} {:>10.0f} {:>8} {:>12} {:>10} {:>8}\n", genome::EncodingName(c.encoding()),
                       c.random_ms(), c.random_steps(), c.random_evaluations(),
                       c.champion_evaluations() ? fmt::format("{:.1f}", c.champion_ms()) : "-",
                       c.champion_evaluations() ? fmt::format("{:.0f}", c.champion_steps()) : "-",
                       c.champion_evaluations());
  for (const auto& s : p.scenarios()) {
    std::string legs;
    for (auto leg : s.removed_legs()) legs += (legs.empty() ? "" : ",") + std::to_string(leg);
    out += fmt::format("  without leg(s) {:<5} a step costs {:.2f} of the intact robot's ({} genomes on both)\n", legs,
                       s.step_ratio(), s.evaluations());
  }
  out += "\nEvaluations (tasks are exact; reuse and steps per evaluation as measured):\n";
  out += fmt::format("  {:<10} {:<8} {:>14} {:>8} {:>8} {:>8} {:>9} {:>12}\n", "stage", "encoding", "tasks", "reused",
                     "steps", "ms/eval", "death cut", "core-hours");
  for (const auto& s : p.stages())
    out += fmt::format("  {:<10} {:<8} {:>14} {:>7.1f}% {:>8.0f} {:>8.1f} {:>8.1f}% {:>12.4g}\n", s.stage(),
                       genome::EncodingName(s.encoding()), s.tasks(), 100 * s.reuse_share(), s.steps_per_evaluation(),
                       s.ms_per_evaluation(), 100 * s.death_saving(), s.core_hours());
  out += fmt::format("  {:<19} {:>14} {:>7.1f}% {:>40.4g}\n\n", "total", p.tasks(),
                     p.tasks() ? 100 * (1 - p.evaluated() / static_cast<double>(p.tasks())) : 0.0, p.core_hours());
  out += fmt::format("Core-hours:   {:.4g} ({:.4g} without reuse; {} core-seconds)\n", p.core_hours(),
                     p.core_hours_without_reuse(), static_cast<long long>(std::llround(p.core_hours() * 3600)));
  out +=
      fmt::format("Wall time:    {} on {} cores{} (no number of cores beats {}: one run's generations in turn)\n",
                  Hours(p.wall_hours()), p.cores(),
                  p.hours() > 0 ? fmt::format(" (the cores for {} h)", p.hours()) : "", Hours(p.critical_path_hours()));
  out += fmt::format("Slurm:        a worker array of {} single-core tasks (--array=0-{}) plus the master's job\n",
                     p.slurm_array_size(), p.slurm_array_size() - 1);
  if (p.measured_run().empty()) {
    out += "Disk, memory: give --run DIR of a finished run (e.g. `run --preset smoke`) to measure them\n";
  } else {
    out +=
        fmt::format("Results:      {} (tables and their part files)\n", Bytes(static_cast<double>(p.results_bytes())));
    out += fmt::format("Checkpoint:   {} each (at most; `checkpoint.keep` of them are kept)\n",
                       Bytes(static_cast<double>(p.checkpoint_bytes())));
    out += fmt::format("Master:       about {} of memory\n", Bytes(static_cast<double>(p.master_memory_bytes())));
  }
  return out;
}

}  // namespace evosig::plan
