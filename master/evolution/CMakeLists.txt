# The master's evolutionary core (issue 3): NSGA-II, variation operators, objectives, champion.
# It knows nothing of sockets; the master feeds it evaluation results through ask/tell.
add_library(evosig_evolution STATIC
  evolution/benchmark_problems.cc
  evolution/champion.cc
  evolution/cppn_mutation.cc
  evolution/crowding.cc
  evolution/dominance.cc
  evolution/environmental_selection.cc
  evolution/genome_variation.cc
  evolution/hexapod_objectives.cc
  evolution/hypervolume.cc
  evolution/non_dominated_sort.cc
  evolution/polynomial_mutation.cc
  evolution/real_variation.cc
  evolution/real_vector_variation.cc
  evolution/sbx.cc
  evolution/tournament.cc)
target_include_directories(evosig_evolution PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evosig_evolution PUBLIC evosig_genome)

add_executable(evosig-nsga2-bench tools/nsga2_bench_main.cc)
target_link_libraries(evosig-nsga2-bench PRIVATE evosig_evolution CLI11::CLI11)
