# The scheduler that feeds a TaskEvaluator (the broker) from every job at once, with exact
# evaluation reuse and bounded admission.
add_library(evosig_scheduling STATIC scheduler.cc evaluation_reuse.cc)
target_link_libraries(evosig_scheduling PUBLIC evosig_accounting evosig_jobs PRIVATE spdlog::spdlog)
