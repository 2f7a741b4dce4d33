# `evosig-master replay`: one individual of a run evaluated again, exactly, with its trace.
add_library(evosig_replay STATIC replay.cc replay_target.cc)
target_link_libraries(evosig_replay PUBLIC evosig_jobs evosig_eval PRIVATE spdlog::spdlog)
