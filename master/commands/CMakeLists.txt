# The commands beside run and resume that read or combine runs: `status` and `merge`.
add_library(evosig_commands STATIC status_command.cc merge_command.cc)
target_link_libraries(evosig_commands PUBLIC evosig_run evosig_report PRIVATE spdlog::spdlog)
