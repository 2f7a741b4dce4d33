# One library per folder; each names only what it stands on:
#   random  <- genome  <- control
#   proto   <- sim (ODE)
#   control + sim <- eval (one evaluation)
add_library(evosig_random STATIC random/rng.cc)
target_include_directories(evosig_random PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_library(evosig_genome STATIC genome/encoding.cc genome/validate.cc genome/random_genome.cc)
target_include_directories(evosig_genome PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evosig_genome PUBLIC evosig_proto evosig_random)

add_library(evosig_control STATIC control/cppn.cc control/cpg_network.cc control/cpg_controller.cc
  control/supg_controller.cc control/ann_controller.cc control/develop.cc)
target_include_directories(evosig_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evosig_control PUBLIC evosig_genome Eigen3::Eigen)

add_library(evosig_sim STATIC sim/settings.cc sim/ode_runtime.cc sim/hexapod_world.cc sim/start_state.cc)
target_include_directories(evosig_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evosig_sim PUBLIC evosig_proto PkgConfig::ODE PRIVATE spdlog::spdlog)

add_library(evosig_eval STATIC eval/evaluate.cc)
target_include_directories(evosig_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evosig_eval PUBLIC evosig_sim evosig_control)

add_library(evosig_util STATIC util/proto_io.cc)
target_include_directories(evosig_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evosig_util PUBLIC protobuf::libprotobuf)
