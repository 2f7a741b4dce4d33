# Running an experiment: the scheduler that feeds the broker from the jobs, the checkpointer, local
# workers, the merged result tables and the runner behind `evosig-master run|resume|report`.
add_library(evosig_run STATIC checkpointer.cc local_workers.cc results_merge.cc runner.cc scheduler.cc
                            evaluation_reuse.cc evaluation_tally.cc usage_file.cc planned_tasks.cc)
target_link_libraries(evosig_run PUBLIC evosig_jobs evosig_cluster evosig_checkpoint spdlog::spdlog)
