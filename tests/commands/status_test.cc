// The status file as `evosig-master status` reads it: stale when the master stopped updating it or
// its process is gone, and the text a person reads.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "common/util/host_name.h"
#include "master/commands/status_command.h"

namespace evosig::commands {
namespace {

v1::RunStatus Running(double updated, std::int64_t pid) {
  v1::RunStatus s;
  s.set_state(v1::RUN_STATE_RUNNING);
  s.set_experiment("demo");
  s.set_run_dir("/runs/demo");
  s.set_host(util::HostName());
  s.set_pid(pid);
  s.set_started_unix(updated - 100);
  s.set_updated_unix(updated);
  s.set_update_interval_seconds(2);
  s.mutable_evaluations()->set_done(250);
  s.mutable_evaluations()->set_planned(1000);
  s.set_evals_per_second_last_minute(12.5);
  s.set_eta_seconds(60);
  auto* stage = s.add_stages();
  stage->set_stage("evolution");
  stage->set_encoding("supg");
  stage->set_runs_total(2);
  stage->set_runs_started(2);
  stage->set_generation_min(3);
  stage->set_generation_max(5);
  stage->set_generations(40);
  auto* w = s.add_workers();
  w->set_host("node7:4242");
  w->set_in_flight(2);
  w->set_capacity(2);
  auto* f = s.add_recent_failures();
  f->set_job("evolution/supg/r01");
  f->set_reason("worker node7:4242 lost");
  return s;
}

TEST(Status, FreshStatusOfALiveMasterIsRunning) {
  const auto s = Running(1000, getpid());
  EXPECT_FALSE(StatusIsStale(s, 1001));
  const std::string text = FormatStatus(s, 1001);
  for (const char* part : {"state:       running", "250 of 1000 (25.0%)", "12.5 evals/s", "ETA:         1m00s",
                           "evolution  supg", "gen 3-5 of 40", "node7:4242", "2/2 in flight", "worker node7:4242 lost"})
    EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
}

TEST(Status, OldOrOrphanedStatusIsStale) {
  EXPECT_TRUE(StatusIsStale(Running(1000, getpid()), 1000 + 16));  // more than 5 intervals and 15 s
  EXPECT_FALSE(StatusIsStale(Running(1000, getpid()), 1000 + 14));
  // A master process that has exited, on this host: stale at once.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  const auto orphan = Running(1000, child);
  EXPECT_TRUE(StatusIsStale(orphan, 1001));
  EXPECT_NE(FormatStatus(orphan, 1001).find("NOT RUNNING"), std::string::npos);
  // Stopped and finished runs are never stale, however old.
  auto stopped = Running(1000, child);
  stopped.set_state(v1::RUN_STATE_STOPPED);
  EXPECT_FALSE(StatusIsStale(stopped, 99999));
  EXPECT_NE(FormatStatus(stopped, 99999).find("evosig-master resume /runs/demo"), std::string::npos);
}

TEST(Status, AWorkersAgeIsFromNowNotFromTheLastStatusWrite) {
  // Heard 0.5 s before the status was written at 1000: read at 1002 it is 2.5 s ago; a finished run's
  // workers, read an hour later, were heard an hour ago (not "0.5 s ago").
  auto s = Running(1000, getpid());
  s.mutable_workers(0)->set_last_heard_seconds(0.5);
  EXPECT_NE(FormatStatus(s, 1002).find("heard 2.5 s ago"), std::string::npos) << FormatStatus(s, 1002);
  s.set_state(v1::RUN_STATE_FINISHED);
  const std::string text = FormatStatus(s, 1000 + 3600);
  EXPECT_NE(text.find("workers:     1 (when the master stopped)"), std::string::npos) << text;
  EXPECT_NE(text.find("heard 1h00m ago"), std::string::npos) << text;
  EXPECT_EQ(text.find("0.5 s ago"), std::string::npos) << text;
}

}  // namespace
}  // namespace evosig::commands
