add_executable(evosig-eval-bench sim/evaluation_bench.cc)
target_link_libraries(evosig-eval-bench PRIVATE evosig_eval evosig_util CLI11::CLI11)

add_executable(evosig-checkpoint-bench checkpoint/checkpoint_bench.cc)
target_link_libraries(evosig-checkpoint-bench PRIVATE evosig_checkpoint evosig_genome)

add_subdirectory(evolution)

# Many synthetic workers over real CURVE connections from one process (bench/cluster/run_swarm_bench.sh).
add_executable(evosig-swarm cluster/swarm.cc)
target_link_libraries(evosig-swarm PRIVATE evosig_transport evosig_eval CLI11::CLI11)
