# Running an experiment: the scheduler that feeds the broker from the jobs, the checkpointer, local
# workers, the merged result tables and the runner behind `evosig-master run|resume|report`.
add_library(evosig_run STATIC checkpointer.cc console_sink.cc evaluation_reuse.cc evaluation_tally.cc local_workers.cc
  merge_command.cc planned_tasks.cc progress.cc results_merge.cc runner.cc report_command.cc scheduler.cc status_command.cc usage_file.cc)
target_link_libraries(evosig_run PUBLIC evosig_jobs evosig_replay evosig_cluster evosig_checkpoint spdlog::spdlog)
