// What `evosig-master replay DIR WHAT` accepts as WHAT, and the names of its output files.
#include "master/replay/replay_target.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace evosig::replay {
namespace {

TEST(ReplayTarget, ChampionMutantAndRecoveryIndividual) {
  ReplayTarget t = ParseReplayTarget("supg/3");
  EXPECT_EQ(t.kind, ReplayTarget::Kind::kChampion);
  EXPECT_EQ(t.encoding, v1::ENCODING_SUPG);
  EXPECT_EQ(t.replicate, 3u);
  EXPECT_EQ(ReplayName(t), "supg_r03");
  EXPECT_EQ(ParseReplayTarget("cpg-fb/r12").replicate, 12u);

  t = ParseReplayTarget("ann/0/k=0.25/17");
  EXPECT_EQ(t.kind, ReplayTarget::Kind::kMutant);
  EXPECT_EQ(t.intensity, "0.25");
  EXPECT_EQ(t.mutant, 17u);
  EXPECT_EQ(ReplayName(t), "ann_r00_k0.25_m17");

  t = ParseReplayTarget("direct/2/scenario=3/best");
  EXPECT_EQ(t.kind, ReplayTarget::Kind::kRecoveryBest);
  EXPECT_EQ(t.scenario, 3u);
  EXPECT_EQ(ReplayName(t), "direct_r02_s3_best");
}

TEST(ReplayTarget, AnExistingFileIsAGenome) {
  const auto file = std::filesystem::path(::testing::TempDir()) / "replay_target_champion.genome.json";
  std::ofstream(file) << "{}";
  const ReplayTarget t = ParseReplayTarget(file.string());
  EXPECT_EQ(t.kind, ReplayTarget::Kind::kGenomeFile);
  EXPECT_EQ(ReplayName(t), "replay_target_champion");
}

TEST(ReplayTarget, BadTargetsNameWhatIsWrong) {
  const auto message = [](const std::string& what) {
    try {
      ParseReplayTarget(what);
    } catch (const InvalidReplayTarget& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("walrus/1").find("unknown encoding 'walrus'"), std::string::npos);
  EXPECT_NE(message("supg/-1").find("replicate '-1'"), std::string::npos);
  EXPECT_NE(message("supg/1/k=1/x").find("mutant index 'x'"), std::string::npos);
  EXPECT_NE(message("supg/1/scenario=0/best").find("count from 1"), std::string::npos);
  EXPECT_NE(message("supg/1/scenario=2/worst").find("scenario=S/best"), std::string::npos);
  EXPECT_NE(message("supg/1/g=2/3").find("neither k=K nor scenario=S"), std::string::npos);
  EXPECT_NE(message("supg").find("not a file"), std::string::npos);
}

}  // namespace
}  // namespace evosig::replay
