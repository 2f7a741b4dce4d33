# A run's lifecycle: the runner behind `run` and `resume` (broker, local workers, scheduler, the
# merge at the end), the checkpointer, status.json and the progress line.
add_library(evosig_run STATIC checkpointer.cc console_sink.cc local_workers.cc progress.cc runner.cc)
target_link_libraries(evosig_run PUBLIC evosig_scheduling evosig_report evosig_cluster evosig_checkpoint spdlog::spdlog)
