add_library(evosig_worker_lib STATIC eval_command.cc evaluator_thread.cc worker_loop.cc)
target_link_libraries(evosig_worker_lib PUBLIC evosig_eval evosig_transport evosig_util CLI11::CLI11 spdlog::spdlog)

add_executable(evosig-worker main.cc)
target_link_libraries(evosig-worker PRIVATE evosig_worker_lib)
