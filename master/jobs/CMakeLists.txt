# One job per stage: evolution (and recovery, both NSGA-II jobs), the evolvability signature and the
# gait frequency; their part files and how they are saved to and restored from a checkpoint.
add_library(evosig_jobs STATIC nsga2_state_message.cc evolution_job.cc gait_job.cc job_restore.cc nsga2_job.cc
  part_file.cc recovery_job.cc results_merge.cc signature_job.cc evaluation_task.cc)
target_link_libraries(evosig_jobs PUBLIC evosig_config evosig_analysis evosig_util)
