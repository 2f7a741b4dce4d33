add_library(evosig_checkpoint STATIC checkpoint_file.cc)
target_include_directories(evosig_checkpoint PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(evosig_checkpoint PUBLIC evosig_proto evosig_util PRIVATE spdlog::spdlog fmt::fmt)
