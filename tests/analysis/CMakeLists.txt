# Tests of the analysis library (issue 6); the report test runs make_report.py with a real Python.
add_executable(analysis_tests
  beneficial_test.cc
  csv_reader_test.cc
  descriptive_test.cc
  gait_frequency_test.cc
  gait_hex_test.cc
  kde_test.cc
  rank_tests_test.cc
  recovery_metrics_test.cc
  report_test.cc
  signature_metrics_test.cc
  statistics_writer_test.cc
  synthetic_run.cc)
target_link_libraries(analysis_tests PRIVATE evosig_analysis GTest::gtest_main)
target_compile_definitions(analysis_tests PRIVATE
  EVOSIG_TEST_PYTHON="/usr/bin/python3"
  EVOSIG_TEST_REPORT_SCRIPT="${evosig_SOURCE_DIR}/master/report/make_report.py")
gtest_discover_tests(analysis_tests DISCOVERY_TIMEOUT 30)
