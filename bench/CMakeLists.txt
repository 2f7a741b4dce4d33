add_executable(evosig-eval-bench sim/evaluation_bench.cc)
target_link_libraries(evosig-eval-bench PRIVATE evosig_eval CLI11::CLI11)

add_subdirectory(evolution)
