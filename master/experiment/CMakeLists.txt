add_library(evosig_experiment STATIC config.cc context.cc part_file.cc scheduler.cc evolution_job.cc
  algorithm_state.cc job_restore.cc checkpointer.cc config_changes.cc nsga2_job.cc
  signature_job.cc gait_job.cc recovery_job.cc results_merge.cc local_workers.cc runner.cc)
target_include_directories(evosig_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(evosig_experiment PUBLIC evosig_cluster evosig_checkpoint evosig_evolution evosig_analysis evosig_settings
  evosig_util spdlog::spdlog)
