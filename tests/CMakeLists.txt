include(GoogleTest)
# Test data (hand-designed genomes) is read from the source tree.
add_compile_definitions(EVOSIG_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

add_executable(control_tests
  control/activation_test.cc control/cppn_test.cc control/cpg_test.cc control/controllers_test.cc
  genome/validate_test.cc)
target_link_libraries(control_tests PRIVATE evosig_control evosig_settings evosig_util GTest::gtest_main)
gtest_discover_tests(control_tests)

add_executable(sim_tests sim/simulation_test.cc sim/determinism_test.cc sim/bad_input_test.cc sim/fidelity_test.cc)
target_link_libraries(sim_tests PRIVATE evosig_eval evosig_util GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE EVOSIG_WORKER_BIN="$<TARGET_FILE:evosig-worker>")
add_dependencies(sim_tests evosig-worker)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 30)

add_subdirectory(evolution)
add_subdirectory(analysis)

# Suites that start the real master and worker binaries over real sockets. One CTest entry each:
# a suite shares one reference run instead of repeating it per test.
function(evosig_process_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE evosig_transport evosig_checkpoint evosig_util GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE EVOSIG_MASTER_BIN="$<TARGET_FILE:evosig-master>"
    EVOSIG_WORKER_BIN="$<TARGET_FILE:evosig-worker>")
  add_dependencies(${name} evosig-master evosig-worker)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 1200)
endfunction()
evosig_process_test(cluster_tests cluster/cluster_test.cc)
evosig_process_test(checkpoint_tests checkpoint/checkpoint_file_test.cc checkpoint/resume_test.cc)

add_executable(experiment_tests experiment/config_test.cc experiment/gait_frequency_test.cc)
target_link_libraries(experiment_tests PRIVATE evosig_experiment evosig_eval GTest::gtest_main)
gtest_discover_tests(experiment_tests)

# Deployment: the Kubernetes manifests and Dockerfile checked statically (no cluster or Docker engine
# here), and a real single-node Slurm (started by the test as root) running the smoke experiment.
add_test(NAME deploy_k8s_manifests
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/deploy/k8s/check_manifests.py --build ${CMAKE_BINARY_DIR})
add_test(NAME deploy_slurm COMMAND bash ${CMAKE_SOURCE_DIR}/deploy/slurm/test_slurm.sh ${CMAKE_BINARY_DIR})
set_tests_properties(deploy_slurm PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS "slurm;root")
