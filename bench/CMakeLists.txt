add_executable(evosig-eval-bench sim/evaluation_bench.cc)
target_link_libraries(evosig-eval-bench PRIVATE evosig_eval evosig_util CLI11::CLI11)

add_executable(evosig-checkpoint-bench checkpoint/checkpoint_bench.cc)
target_link_libraries(evosig-checkpoint-bench PRIVATE evosig_checkpoint evosig_genome)

add_subdirectory(evolution)
