add_executable(evolution_tests
  champion_test.cc
  cppn_mutation_test.cc
  crowding_test.cc
  environmental_selection_test.cc
  genome_variation_test.cc
  hexapod_objectives_test.cc
  hypervolume_test.cc
  non_dominated_sort_test.cc
  nsga2_test.cc
  polynomial_mutation_test.cc
  real_variation_test.cc
  rng_state_test.cc
  sbx_test.cc
  tournament_test.cc)
target_link_libraries(evolution_tests PRIVATE evosig_evolution GTest::gtest_main)
gtest_discover_tests(evolution_tests DISCOVERY_TIMEOUT 60)
