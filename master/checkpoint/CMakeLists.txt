add_library(evosig_checkpoint STATIC checkpoint_file.cc)
target_link_libraries(evosig_checkpoint PUBLIC evosig_proto evosig_util PRIVATE spdlog::spdlog fmt::fmt)
