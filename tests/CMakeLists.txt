include(GoogleTest)
# Test data (hand-designed genomes) is read from the source tree.
add_compile_definitions(EVOSIG_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# One unit-test binary per folder, named after it (tests/sim -> sim_tests), linking the library
# under test; each runs in milliseconds to seconds.
function(evosig_unit_tests folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  add_executable(${folder}_tests ${sources} ${EXTRA_SOURCES})
  target_link_libraries(${folder}_tests PRIVATE ${ARGN} GTest::gtest_main)
  gtest_discover_tests(${folder}_tests DISCOVERY_TIMEOUT 60)
endfunction()

evosig_unit_tests(random evosig_random)
evosig_unit_tests(genome evosig_genome)
evosig_unit_tests(control evosig_control evosig_settings evosig_util)
# registered_encoding_test also shows the tests-only encoding named by eval, replay, tables and report.
set(EXTRA_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/support/synthetic_run.cc)
evosig_unit_tests(sim evosig_eval evosig_util evosig_hexapod evosig_worker_lib evosig_replay evosig_report)
unset(EXTRA_SOURCES)
target_compile_definitions(sim_tests PRIVATE EVOSIG_WORKER_BIN="$<TARGET_FILE:evosig-worker>"
                                             EVOSIG_REPORT_DIR="${PROJECT_SOURCE_DIR}/master/report")
add_dependencies(sim_tests evosig-worker)
# nsga2_test also runs the algorithm on the hexapod problem (with a fake evaluator).
evosig_unit_tests(moea evosig_moea evosig_hexapod)
evosig_unit_tests(hexapod evosig_hexapod evosig_control)
set(EXTRA_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/support/synthetic_run.cc)
evosig_unit_tests(analysis evosig_analysis)
# The report test runs make_report.py with a real Python.
evosig_unit_tests(report evosig_report)
target_compile_definitions(report_tests PRIVATE
  EVOSIG_TEST_PYTHON="/usr/bin/python3"
  EVOSIG_TEST_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/master/report/make_report.py")
unset(EXTRA_SOURCES)
# The paper's numbers the report shows (master/report/paper_numbers.json) are docs/protocol.md §9's.
add_test(NAME paper_numbers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/paper_numbers_test.py ${PROJECT_SOURCE_DIR})
evosig_unit_tests(config evosig_config evosig_accounting)
evosig_unit_tests(jobs evosig_jobs evosig_eval)

evosig_unit_tests(checkpoint evosig_checkpoint)
evosig_unit_tests(cluster evosig_cluster)
evosig_unit_tests(run evosig_run)
evosig_unit_tests(scheduling evosig_scheduling)
evosig_unit_tests(commands evosig_commands)
evosig_unit_tests(plan evosig_plan evosig_config)
evosig_unit_tests(replay evosig_replay)
evosig_unit_tests(util evosig_util evosig_random)
evosig_unit_tests(transport evosig_transport)
evosig_unit_tests(worker evosig_worker_lib)

# End-to-end suites in tests/system: one binary that starts the real master and worker binaries over
# real sockets (SIGKILL, SIGSTOP, malformed peers, resume). Each suite is one CTest entry, since a
# suite shares one reference run instead of repeating it per test.
add_executable(system_tests system/cluster_test.cc system/resume_test.cc system/observe_test.cc system/plan_test.cc
  system/surrogate_test.cc system/merge_test.cc system/reconnect_test.cc)
target_link_libraries(system_tests PRIVATE evosig_transport evosig_checkpoint evosig_util GTest::gtest_main)
target_compile_definitions(system_tests PRIVATE EVOSIG_MASTER_BIN="$<TARGET_FILE:evosig-master>"
  EVOSIG_WORKER_BIN="$<TARGET_FILE:evosig-worker>" EVOSIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(system_tests evosig-master evosig-worker)
# ReplayTest: replays of each kind, the trace format, the report in headless Chromium (one smoke run);
# StatusTest: `status` and partial reports on a running, stopped and killed master.
# RedrawResumeTest: a resume in the middle of a signature.unchanged_mutants REDRAW signature.
# MergeTest: one experiment split by encoding over two masters, merged, equals one master's run.
# SurrogateTest: the rehearsals' surrogate evaluation never mixes with physics and is marked everywhere.
# ReconnectTest: a worker in a long backoff finds a master that appears in the middle of it.
foreach(suite Cluster ResumeTest RedrawResumeTest ReplayTest StatusTest SurrogateTest MergeTest ReconnectTest)
  add_test(NAME system_${suite} COMMAND system_tests --gtest_filter=${suite}.*)
  set_tests_properties(system_${suite} PROPERTIES TIMEOUT 1200)
endforeach()
# PlanTest: `plan` against a finished smoke run; alone, since it compares CPU times.
add_test(NAME system_PlanTest COMMAND system_tests --gtest_filter=PlanTest.*)
set_tests_properties(system_PlanTest PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# signature.unchanged_mutants KEEP (the default) leaves the smoke run's results byte-identical to the
# ones made before issue 21 (tests/data/smoke_results.sha256), once its added columns are cut.
add_test(NAME keep_identity COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/system/test_keep_identity.sh ${CMAKE_BINARY_DIR})
set_tests_properties(keep_identity PROPERTIES TIMEOUT 600)

# Deployment: the Kubernetes manifests and Dockerfile checked statically (no cluster or Docker engine
# here), and a real single-node Slurm (started by the test as root) running the smoke experiment.
add_test(NAME deploy_k8s_manifests
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/deploy/k8s/check_manifests.py --build ${CMAKE_BINARY_DIR})
add_test(NAME deploy_slurm COMMAND bash ${CMAKE_SOURCE_DIR}/deploy/slurm/test_slurm.sh ${CMAKE_BINARY_DIR})
set_tests_properties(deploy_slurm PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS "slurm;root")
# Multi-node: slurmctld and three slurmd in network namespaces (tests/netns/testbed.sh), a master job
# and a worker array on different nodes with CURVE, a requeue in the middle.
add_test(NAME deploy_slurm_multinode
  COMMAND bash ${CMAKE_SOURCE_DIR}/deploy/slurm/test_slurm_multinode.sh ${CMAKE_BINARY_DIR})
set_tests_properties(deploy_slurm_multinode PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS "slurm;netns;root")

# Containers (tests/container; rootful podman with a configuration of the tests' own under
# BUILD_DIR/container): the image built from deploy/docker/Dockerfile on a Debian 12 base made with
# debootstrap (the fixture; COST starts it first, it is the longest entry), a cluster of containers
# with CURVE keys as secrets, a worker killed and the master stopped and resumed, and deploy/k8s under
# `podman kube play`; results compared with a local run. The cleanup entry removes every image.
# The image holds this build's programs (build-image.sh --binaries); they need root and podman, so
# they are an option that tests/run.sh (the test command, CI) turns on.
option(EVOSIG_CONTAINER_TESTS "Register the container tests (root, podman: builds the image, runs containers)" OFF)
if(EVOSIG_CONTAINER_TESTS)
add_test(NAME container_image COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/container/test_image.sh ${CMAKE_BINARY_DIR})
set_tests_properties(container_image PROPERTIES TIMEOUT 2700 COST 100000 FIXTURES_SETUP container_image
  LABELS "container;root")
add_test(NAME container_cluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/container/test_container_cluster.sh ${CMAKE_BINARY_DIR})
add_test(NAME container_kube_play COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/container/test_kube_play.sh ${CMAKE_BINARY_DIR})
set_tests_properties(container_cluster container_kube_play PROPERTIES TIMEOUT 1800 COST 50000
  FIXTURES_REQUIRED container_image LABELS "container;root")
add_test(NAME container_image_cleanup COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/container/remove_images.sh ${CMAKE_BINARY_DIR})
set_tests_properties(container_image_cleanup PROPERTIES TIMEOUT 300 FIXTURES_CLEANUP container_image
  LABELS "container;root")
endif()

# Install like a real program: the installed binaries run the smoke experiment and write the report.
# The demo's report (from a finished demo run kept in tests/data/demo_run) in headless Chromium.
add_test(NAME report_demo_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/test_demo_report.sh ${CMAKE_BINARY_DIR})
set_tests_properties(report_demo_browser PROPERTIES TIMEOUT 300)
add_test(NAME install_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install_smoke PROPERTIES TIMEOUT 600)

# The master really allocates with jemalloc (EVOSIG_MASTER_JEMALLOC): jemalloc prints its statistics
# at exit when MALLOC_CONF asks it to, glibc's malloc ignores MALLOC_CONF.
if(EVOSIG_MASTER_JEMALLOC)
  add_test(NAME master_allocator COMMAND sh -c
    "MALLOC_CONF=stats_print:true \"$1\" --help 2>&1 | grep -q 'Begin jemalloc statistics'" sh $<TARGET_FILE:evosig-master>)
endif()

# The paper-width rehearsal, narrow (bench/scale/run_rehearsal.sh, docs/deployment.md): 4 replicates,
# 20 generations, surrogate workers; interrupted and resumed, its results must equal an uninterrupted
# run's byte for byte, the master's peak RSS stay within RSS_BOUND_MIB, and the report be made and open.
add_test(NAME bench_rehearsal_narrow
  COMMAND bash ${PROJECT_SOURCE_DIR}/bench/scale/run_rehearsal.sh ${CMAKE_BINARY_DIR}
    ${CMAKE_BINARY_DIR}/rehearsal-narrow/run ${PROJECT_SOURCE_DIR}/bench/scale/rehearsal_ci.textproto)
set_tests_properties(bench_rehearsal_narrow PROPERTIES
  ENVIRONMENT "CHECK=1;SAMPLE=1;INTERRUPT_AT=0.4;RSS_BOUND_MIB=200" TIMEOUT 1200)

# A full disk: the run directory (and a worker's trace) on a size-limited tmpfs the test mounts; the
# master stops with one clear error, keeps its checkpoint and finished files, and resumes bit-exactly.
add_test(NAME disk_full COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk/test_disk_full.sh ${CMAKE_BINARY_DIR})
set_tests_properties(disk_full PROPERTIES TIMEOUT 900 LABELS "root")

# The house style (.clang-format), checked on every C++ file.
add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.sh ${PROJECT_SOURCE_DIR})
# docs/architecture.md's rooms by floor are the include graph of the tree, which has no cycle.
add_test(NAME architecture_floors COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/format/check_architecture_floors.py ${PROJECT_SOURCE_DIR})
# No comment or document names a path of the repository that does not exist (moved files leave none).
add_test(NAME comment_paths COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/format/check_comment_paths.py ${PROJECT_SOURCE_DIR})

# Across hosts: network namespaces joined by a userspace link emulator (tests/netns), CURVE on, every
# result tree compared with a loopback run: delay and loss, a partitioned worker host, the master's
# link down, the master killed and resumed on another address. Needs root and /dev/net/tun.
add_test(NAME netns_cluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/netns/test_netns.sh ${CMAKE_BINARY_DIR}
  delay partition master-link master-move)
set_tests_properties(netns_cluster PROPERTIES TIMEOUT 900 LABELS "netns;root")

# The swarm benchmark kept working: one master against 10 and 200 synthetic CURVE workers, evaluations
# must flow and every frozen connection must be declared lost (however long it takes).
# Its numbers are the benchmark's (bench/cluster/run_swarm_bench.sh), not asserted here.
if(EVOSIG_BUILD_BENCHMARKS)  # evosig-swarm is built with the benchmarks
  add_test(NAME bench_swarm_smoke
    COMMAND bash ${PROJECT_SOURCE_DIR}/bench/cluster/run_swarm_bench.sh ${CMAKE_BINARY_DIR} 10 200)
  set_tests_properties(bench_swarm_smoke PROPERTIES ENVIRONMENT "CHECK=1;MEASURE=2" TIMEOUT 900)
endif()

# evosig's variation operators against the authors' distributions, exported from their own genome
# classes by bench/original/operator_compare.py (tests/data/original_operators); it also checks that
# two options known to differ from the authors' code are told apart. The tool is a benchmark binary.
if(EVOSIG_BUILD_BENCHMARKS)
  add_test(NAME original_operators
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hexapod/original_operators_test.py
      --walks $<TARGET_FILE:evosig-operator-walks> --data ${CMAKE_CURRENT_SOURCE_DIR}/data/original_operators
      "--must-differ=direct:direct_variation { sbx_equal_genes: SBX_EQUAL_GENES_ZERO }"
      "--must-differ=cppn:cppn_variation { add_connection_duplicates: false }")
  set_tests_properties(original_operators PROPERTIES TIMEOUT 600)
else()
  message(WARNING "CTest original_operators needs evosig-operator-walks (EVOSIG_BUILD_BENCHMARKS=ON)")
endif()

# The MAP-Elites insertion test vectors (tests/data/map_elites_insertion: a candidate stream and what
# GECCO16's own _add_to_archive made of it) against a float32 reference of that rule, which must agree
# exactly; a double-precision replay must not (the tolerance cases are built to tell them apart).
add_test(NAME map_elites_insertion_vectors
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/map_elites/insertion_vectors_test.py
    --data ${CMAKE_CURRENT_SOURCE_DIR}/data/map_elites_insertion --must-differ double)
