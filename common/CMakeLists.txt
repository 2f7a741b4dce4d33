# One library per folder; each names only what it stands on:
#   random  <- genome  <- control
#   proto   <- sim (ODE)
#   control + sim <- eval (one evaluation)
add_library(evosig_random STATIC random/rng.cc)
target_include_directories(evosig_random PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_library(evosig_genome STATIC genome/encoding.cc genome/validate.cc genome/random_genome.cc)
target_include_directories(evosig_genome PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evosig_genome PUBLIC evosig_proto evosig_random)
