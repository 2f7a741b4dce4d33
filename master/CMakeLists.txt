# The master, in rooms that each hold one concern:
#   moea/        a generic multi-objective core: NSGA-II, operators, hypervolume, benchmark problems
#   hexapod/     the hexapod problem: objectives, genome variation, CPPN mutation, champion
#   analysis/    metrics, rank tests, kernel densities, the statistics writer
#   cluster/     the broker and worker authentication (the only room that knows sockets)
#   checkpoint/  the checkpoint file format
#   config/      presets, validation, safe changes on resume, the context every job reads
#   jobs/        one job per stage (evolution, signature, gait frequency, recovery), their part files
#                and the result tables merged from them
#   accounting/  evaluation tallies, the tasks a config plans, usage.textproto
#   scheduling/  the scheduler over a TaskEvaluator, exact evaluation reuse, bounded admission
#   report/      `report`: statistics, replay traces and the page (make_report.py, replays.py)
#   run/         a run's lifecycle: the runner of run/resume, checkpointer, local workers, progress
#   commands/    `status` and `merge`
#   plan/        the cost of an experiment before it runs: calibration, measured rates, projection
#   replay/      one individual of a run evaluated again, exactly, with its trace
add_subdirectory(moea)
add_subdirectory(hexapod)
add_subdirectory(analysis)
add_subdirectory(cluster)
add_subdirectory(checkpoint)
add_subdirectory(config)
add_subdirectory(jobs)
add_subdirectory(replay)
add_subdirectory(accounting)
add_subdirectory(scheduling)
add_subdirectory(report)
add_subdirectory(run)
add_subdirectory(commands)
add_subdirectory(plan)

add_executable(evosig-master main.cc)
target_link_libraries(evosig-master PRIVATE evosig_run evosig_commands evosig_plan evosig_replay CLI11::CLI11)
if(EVOSIG_MASTER_JEMALLOC)
  # Nothing calls jemalloc by name: it replaces malloc for the whole process by being linked in.
  target_link_libraries(evosig-master PRIVATE PkgConfig::JEMALLOC)
endif()
