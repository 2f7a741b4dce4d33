# Small libraries; each names only what it stands on:
#   random <- genome <- control          (encodings, no physics)
#   proto  <- settings <- sim (ODE)      (physics, no encodings)
#   control + sim <- eval                (one evaluation)
#   util: protobuf file I/O
add_library(evosig_random STATIC random/rng.cc)

add_library(evosig_genome STATIC genome/encoding.cc genome/genome_identity.cc genome/validate.cc genome/random_genome.cc)
target_link_libraries(evosig_genome PUBLIC evosig_proto evosig_random)

add_library(evosig_control STATIC control/cppn.cc control/cpg_network.cc control/cpg_controller.cc
  control/supg_controller.cc control/ann_controller.cc control/develop.cc)
target_link_libraries(evosig_control PUBLIC evosig_genome Eigen3::Eigen)

# The settings need only protobuf: controllers and the master use them without ODE.
add_library(evosig_settings STATIC sim/settings.cc)
target_link_libraries(evosig_settings PUBLIC evosig_proto)

add_library(evosig_sim STATIC sim/ode_runtime.cc sim/hexapod_world.cc sim/start_state.cc sim/flip_check.cc)
target_link_libraries(evosig_sim PUBLIC evosig_settings PkgConfig::ODE PRIVATE spdlog::spdlog)

add_library(evosig_eval STATIC eval/evaluate.cc eval/surrogate.cc eval/trace_csv.cc)
target_link_libraries(evosig_eval PUBLIC evosig_sim evosig_control evosig_util fmt::fmt)

add_library(evosig_util STATIC util/proto_io.cc util/atomic_file.cc util/disk_full.cc)
target_link_libraries(evosig_util PUBLIC protobuf::libprotobuf)

add_library(evosig_transport STATIC transport/protocol.cc transport/curve_keys.cc transport/endpoint_file.cc)
target_link_libraries(evosig_transport PUBLIC evosig_proto cppzmq)
target_compile_definitions(evosig_transport PRIVATE EVOSIG_BUILD_ID="${EVOSIG_GIT_HASH}")
