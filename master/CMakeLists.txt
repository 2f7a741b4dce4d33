add_subdirectory(evolution)
add_subdirectory(analysis)
add_subdirectory(cluster)
add_subdirectory(checkpoint)
add_subdirectory(experiment)

add_executable(evosig-master main.cc)
target_link_libraries(evosig-master PRIVATE evosig_experiment CLI11::CLI11)
