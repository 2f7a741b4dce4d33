cmake_minimum_required(VERSION 3.20)
project(evosig VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Bit-identical results on every node need identical floating-point code: no -march=native,
# no -ffast-math, and no FMA contraction (GCC contracts by default under GNU dialects).
add_compile_options(-Wall -Wextra -ffp-contract=off)

find_package(Protobuf REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(cppzmq REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math distributions
# The master's allocator. Every result it handles is a few protobuf messages built, moved and freed,
# and glibc's malloc was a quarter of its time at 2,000 workers; with jemalloc it serves about 40 %
# more evaluations a second (docs/deployment.md, "One master, many workers"). Allocation never
# changes a result; the workers keep glibc's.
option(EVOSIG_MASTER_JEMALLOC "Link evosig-master with jemalloc (libjemalloc-dev)" ON)
if(EVOSIG_MASTER_JEMALLOC)
  pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)
endif()

# One include root: every include names its folder from the repository root
# ("common/sim/settings.h", "master/cluster/broker.h"); generated protobuf headers are "proto/*.pb.h".
include_directories(${PROJECT_SOURCE_DIR})

# The build id travels in every hello so a master refuses workers built from other code.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE EVOSIG_GIT_HASH
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT EVOSIG_GIT_HASH)
  set(EVOSIG_GIT_HASH "unknown")
endif()

add_subdirectory(proto)
add_subdirectory(common)
add_subdirectory(worker)
add_subdirectory(master)

option(EVOSIG_BUILD_TESTS "Build the tests" ON)
option(EVOSIG_BUILD_BENCHMARKS "Build the benchmarks" ON)
if(EVOSIG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(EVOSIG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# `cmake --install build --prefix P`: the two programs in P/bin, the report script in P/share/evosig
# (found by an installed master), the deployment files and docs beside it.
include(GNUInstallDirs)
install(TARGETS evosig-master evosig-worker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The report's scripts and the paper's numbers they read (deploy/docker/stage-report.sh lays out the same).
install(DIRECTORY master/report/ DESTINATION ${CMAKE_INSTALL_DATADIR}/evosig FILES_MATCHING PATTERN "*.py" PATTERN "*.json")
install(DIRECTORY deploy/slurm deploy/k8s DESTINATION ${CMAKE_INSTALL_DATADIR}/evosig/deploy)
install(FILES README.md docs/protocol.md docs/fidelity.md docs/architecture.md docs/deployment.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR})
