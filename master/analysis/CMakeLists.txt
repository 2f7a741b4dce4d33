# The analysis: metrics of the evolvability signature, rank tests, kernel densities, and
# the statistics writer that turns the result CSVs of a run into tables and density grids for the
# report. Pure functions of the CSVs; knows nothing of the cluster or of evolution.
add_library(evosig_analysis STATIC
  beneficial.cc
  csv_reader.cc
  descriptive.cc
  gait_frequency.cc
  gait_hex.cc
  kde.cc
  rank_tests.cc
  recovery_metrics.cc
  result_tables.cc
  result_schema.cc
  signature_metrics.cc
  statistics_writer.cc)
target_compile_features(evosig_analysis PUBLIC cxx_std_20)  # its headers use std::span
target_link_libraries(evosig_analysis PUBLIC Eigen3::Eigen fmt::fmt evosig_util evosig_genome PRIVATE spdlog::spdlog Boost::headers)

