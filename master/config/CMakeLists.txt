# The experiment configuration: presets, overrides, validation, the changes allowed on resume, and
# the context (config, paths, derived settings) that every job reads.
add_library(evosig_config STATIC config.cc config_changes.cc context.cc)
target_link_libraries(evosig_config PUBLIC evosig_hexapod evosig_settings evosig_util spdlog::spdlog)
