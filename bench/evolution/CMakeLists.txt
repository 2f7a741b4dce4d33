find_package(benchmark REQUIRED)
add_executable(evolution_generation_bench generation_bench.cc)
target_link_libraries(evolution_generation_bench PRIVATE evosig_moea evosig_hexapod benchmark::benchmark)

# NSGA-II against DEAP's on ZDT1/2/3 and DTLZ2 (median hypervolume over seeds).
add_executable(evosig-nsga2-bench nsga2_bench_main.cc)
target_link_libraries(evosig-nsga2-bench PRIVATE evosig_moea CLI11::CLI11)

# evosig's variation operators without selection, in bench/original's operator-oracle format
# (bench/original/operator_compare.py; CTest original_operators).
add_executable(evosig-operator-walks operator_walks_main.cc)
target_link_libraries(evosig-operator-walks PRIVATE evosig_config evosig_hexapod)
