# The report: `evosig-master report` and the end of `run` (statistics, replay traces of the
# individuals shown in 3-D) and the script that writes the page (make_report.py, replays.py).
add_library(evosig_report STATIC report_command.cc report_script.cc)
target_link_libraries(evosig_report PUBLIC evosig_analysis evosig_replay evosig_jobs PRIVATE spdlog::spdlog)
# The report script: EVOSIG_REPORT_SCRIPT if set, else the installed one beside an installed master
# (PREFIX/share/evosig), else the source tree's.
include(GNUInstallDirs)
target_compile_definitions(evosig_report PRIVATE
  EVOSIG_REPORT_SCRIPT_DEFAULT="${evosig_SOURCE_DIR}/master/report/make_report.py"
  EVOSIG_REPORT_SCRIPT_INSTALLED="${CMAKE_INSTALL_DATADIR}/evosig/make_report.py")
