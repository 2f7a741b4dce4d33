add_library(evosig_cluster STATIC broker.cc zap_authenticator.cc bind_address.cc)
target_link_libraries(evosig_cluster PUBLIC evosig_transport evosig_settings evosig_util PRIVATE spdlog::spdlog)
