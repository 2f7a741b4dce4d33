# What a run costs and has cost: the evaluation tallies per stage and encoding, the tasks a config
# plans, usage.textproto. All that `plan` needs of a run, without running one.
add_library(evosig_accounting STATIC evaluation_tally.cc planned_tasks.cc usage_file.cc)
target_link_libraries(evosig_accounting PUBLIC evosig_jobs evosig_util)
