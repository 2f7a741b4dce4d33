# The analysis (issue 6): metrics of the evolvability signature, rank tests, kernel densities, and
# the statistics writer that turns the result CSVs of a run into tables and density grids for the
# report. Pure functions of the CSVs; knows nothing of the cluster or of evolution.
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math distributions

add_library(evosig_analysis STATIC
  analysis/beneficial.cc
  analysis/csv_reader.cc
  analysis/descriptive.cc
  analysis/gait_frequency.cc
  analysis/gait_hex.cc
  analysis/kde.cc
  analysis/rank_tests.cc
  analysis/recovery_metrics.cc
  analysis/result_tables.cc
  analysis/report_runner.cc
  analysis/signature_metrics.cc
  analysis/statistics_writer.cc)
target_include_directories(evosig_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(evosig_analysis PUBLIC cxx_std_20)  # its headers use std::span
# common/util: the contact-bit helpers and the durable atomic file writer.
target_include_directories(evosig_analysis PRIVATE ${evosig_SOURCE_DIR}/common)
target_link_libraries(evosig_analysis PUBLIC Eigen3::Eigen fmt::fmt evosig_util PRIVATE spdlog::spdlog Boost::headers)
# The report script runs from the source tree unless EVOSIG_REPORT_SCRIPT names another one.
target_compile_definitions(evosig_analysis PRIVATE
  EVOSIG_REPORT_SCRIPT_DEFAULT="${evosig_SOURCE_DIR}/master/report/make_report.py")

add_executable(evosig-analyze tools/analyze_main.cc)
target_link_libraries(evosig-analyze PRIVATE evosig_analysis CLI11::CLI11 spdlog::spdlog)
