# A generic multi-objective core: NSGA-II as ask/tell templates (algorithm, problem and population
# kept apart), its operators, the hypervolume and the ZDT/DTLZ benchmark problems. Knows nothing of
# hexapods, genomes or sockets.
add_library(evosig_moea STATIC
  benchmark_problems.cc
  crowding.cc
  dominance.cc
  environmental_selection.cc
  hypervolume.cc
  non_dominated_sort.cc
  polynomial_mutation.cc
  real_variation.cc
  real_vector_variation.cc
  sbx.cc
  tournament.cc)
target_link_libraries(evosig_moea PUBLIC evosig_random)
