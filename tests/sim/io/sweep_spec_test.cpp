#include "sim/io/sweep_spec.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/io/sweep_slurm.h"

namespace rubble::sim {
namespace {

SweepSpec parsed(const std::string& text) {
  auto spec = parseSweepSpec(text, "/data/sweeps/s.toml");
  EXPECT_TRUE(spec) << (spec ? "" : spec.error().message);
  return spec ? *spec : SweepSpec{};
}

std::string refusal(const std::string& text) {
  auto spec = parseSweepSpec(text, "s.toml");
  return spec ? std::string("<accepted>") : spec.error().message;
}

TEST(SweepSpec, GridExpandsInKeyOrderWithSeedsFastest) {
  const SweepSpec spec = parsed(
      "scene = \"base.toml\"\nquakes = 10\nseeds = [1, 2]\n[parameters]\n"
      "\"quake.duration\" = [1.0, 1.5]\n\"contact.mu\" = [0.3, 0.8]\n[set]\n\"field.g\" = 2\n");
  EXPECT_EQ(spec.scenePath, "/data/sweeps/base.toml");  // relative to the sweep file
  EXPECT_EQ(spec.name, "s");
  ASSERT_EQ(sweepJobCount(spec), 8u);
  auto jobs = expandSweep(spec, SceneDef{});
  ASSERT_TRUE(jobs) << jobs.error().message;
  ASSERT_EQ(jobs->size(), 8u);
  // Keys sorted (contact.mu before quake.duration), the last key varying fastest, then seeds.
  EXPECT_EQ((*jobs)[0].id, "000-mu0.3-duration1-seed1");
  EXPECT_EQ((*jobs)[1].id, "001-mu0.3-duration1-seed2");
  EXPECT_EQ((*jobs)[2].id, "002-mu0.3-duration1.5-seed1");
  EXPECT_EQ((*jobs)[7].id, "007-mu0.8-duration1.5-seed2");
  EXPECT_EQ((*jobs)[5].seed, 2u);
  const std::vector<std::string> sets = {"field.g=2", "contact.mu=0.8", "quake.duration=1",
                                         "backend=soft", "init.seed=2"};
  EXPECT_EQ((*jobs)[5].sets, sets);
  auto scene = jobScene(SceneDef{}, (*jobs)[5]);
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->contact.mu, 0.8);
  EXPECT_EQ(scene->quake.duration, 1.0);
  EXPECT_EQ(scene->field.g, 2.0);
  EXPECT_EQ(scene->init.seed, 2u);
  // The same text gives the same jobs.
  auto again = expandSweep(parsed("scene = \"base.toml\"\nquakes = 10\nseeds = [1, 2]\n"
                                  "[parameters]\n\"quake.duration\" = [1.0, 1.5]\n"
                                  "\"contact.mu\" = [0.3, 0.8]\n[set]\n\"field.g\" = 2\n"),
                           SceneDef{});
  ASSERT_TRUE(again);
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ((*again)[k].id, (*jobs)[k].id);
}

TEST(SweepSpec, ZipPairsTheIthValuesAndBackendsMultiply) {
  const SweepSpec spec = parsed(
      "scene = \"b.toml\"\nquakes = 5\nseeds = 3\ncombine = \"zip\"\nbackends = [\"soft\", "
      "\"box2d\"]\n[parameters]\n\"contact.mu\" = [0.3, 0.8]\n\"grains.inertia_scale\" = [1, "
      "\"inf\"]\n");
  EXPECT_EQ(spec.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  ASSERT_EQ(sweepJobCount(spec), 2u * 2u * 3u);
  auto jobs = expandSweep(spec, SceneDef{});
  ASSERT_TRUE(jobs) << jobs.error().message;
  EXPECT_EQ((*jobs)[0].id, "000-mu0.3-inertia_scale1-soft-seed1");
  EXPECT_EQ((*jobs)[3].id, "003-mu0.3-inertia_scale1-box2d-seed1");
  EXPECT_EQ((*jobs)[6].id, "006-mu0.8-inertia_scaleinf-soft-seed1");
  auto scene = jobScene(SceneDef{}, (*jobs)[6]);
  ASSERT_TRUE(scene);
  EXPECT_TRUE(std::isinf(scene->grains.inertiaScale));
}

TEST(SweepSpec, BadFilesAreRefusedWithTheReason) {
  const std::string head = "scene = \"b.toml\"\nquakes = 5\n";
  EXPECT_NE(refusal(head + "seed = 3\n").find("unknown key 'seed'"), std::string::npos);
  EXPECT_NE(refusal(head + "[parameters]\n\"contact.mu\" = []\n").find("empty list"),
            std::string::npos);
  EXPECT_NE(refusal(head + "seeds = []\n").find("empty list"), std::string::npos);
  EXPECT_NE(refusal(head + "[parameters]\n\"contact.friction\" = [0.1]\n")
                .find("'contact.friction' is not a scene key"),
            std::string::npos);
  EXPECT_NE(refusal(head + "[parameters]\n\"init.seed\" = [1, 2]\n").find("'seeds'"),
            std::string::npos);
  EXPECT_NE(refusal(head + "combine = \"zip\"\n[parameters]\n\"contact.mu\" = [0.1, 0.2]\n"
                           "\"field.g\" = [1]\n")
                .find("lists of one length"),
            std::string::npos);
  EXPECT_NE(refusal("quakes = 5\n").find("'scene'"), std::string::npos);
  EXPECT_NE(refusal(head + "[set]\n\"contact.mu\" = 0.2\n[parameters]\n\"contact.mu\" = [0.1]\n")
                .find("both set and varied"),
            std::string::npos);
  // A value out of the key's range is refused when the jobs are expanded, naming the job.
  auto jobs = expandSweep(parsed(head + "[parameters]\n\"contact.mu\" = [0.5, -1]\n"), SceneDef{});
  ASSERT_FALSE(jobs);
  EXPECT_NE(jobs.error().message.find("job 1"), std::string::npos) << jobs.error().message;
  EXPECT_NE(jobs.error().message.find("contact.mu"), std::string::npos) << jobs.error().message;
}

TEST(SweepSpec, JobCountBeyondTheLimitIsSeenWithoutExpanding) {
  std::string text = "scene = \"b.toml\"\nquakes = 5\nseeds = 11\n[parameters]\n";
  for (const char* key : {"contact.mu", "field.g", "quake.duration", "contact.kn"}) {
    text += std::string("\"") + key + "\" = [";
    for (int i = 1; i <= 10; ++i) text += (i > 1 ? ", " : "") + std::to_string(i);
    text += "]\n";
  }
  EXPECT_GT(sweepJobCount(parsed(text)), kMaxSweepJobs);  // 11 × 10⁴
}

TEST(SweepSlurm, ArrayRangesAndScript) {
  EXPECT_EQ(arrayRanges({0, 1, 2, 3, 7, 9, 10}), "0-3,7,9-10");
  EXPECT_EQ(arrayRanges({5}), "5");
  SlurmOptions o;
  o.partition = "short";
  o.time = "01:00:00";
  const std::string s = slurmArrayScript("mu", "/scratch/sw", "/opt/rubble", {0, 2, 3}, o);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(s.find("#SBATCH --array=0,2-3\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --output=/scratch/sw/logs/%a.log\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --partition=short\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --time=01:00:00\n"), std::string::npos);
  EXPECT_NE(s.find("exec '/opt/rubble' sweep --task \"$SLURM_ARRAY_TASK_ID\" '/scratch/sw'\n"),
            std::string::npos);
  EXPECT_EQ(s.find("--mem"), std::string::npos);  // unset options are left to the cluster
}

}  // namespace
}  // namespace rubble::sim
