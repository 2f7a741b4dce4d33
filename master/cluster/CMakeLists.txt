add_library(evosig_cluster STATIC broker.cc zap_authenticator.cc bind_address.cc)
target_include_directories(evosig_cluster PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(evosig_cluster PUBLIC evosig_transport evosig_settings evosig_util PRIVATE spdlog::spdlog)
