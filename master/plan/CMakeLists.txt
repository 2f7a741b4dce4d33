# `evosig-master plan`: calibration on this machine, what a finished run measured, and the projection.
add_library(evosig_plan STATIC calibration.cc measured_run.cc cost_projection.cc plan_command.cc)
target_link_libraries(evosig_plan PUBLIC evosig_accounting evosig_config evosig_checkpoint evosig_eval)
