// run.json: a manifest round-trips exactly; what a merge must not trust (a missing or mistyped key, an
// id that would name a folder outside the output root, a shard outside 0 <= index < count, a trial
// listed twice, a size that is not quick/default/full, a data file that is not a string) is a "corrupt
// manifest" error naming the file.
#include "experiments/runner/run_manifest.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

namespace perceptbench::experiments {
namespace {

RunManifest Sample() {
  RunManifest m;
  m.id = "p15_table2";
  m.spec_file = "/repo/experiments/p15_vosch/table2.yaml";
  m.quick = true;
  m.size = "quick";
  m.seed = 18446744073709551615ull;
  m.config_hash = "ab12";
  m.git_commit = "c68d053";
  m.git_dirty = true;
  m.shard_index = 1;
  m.shard_count = 3;
  m.trial_ids = {"angle_deg=000/object=cup", "angle_deg=015/object=cup"};
  m.complete = true;
  m.data_files = {"/data/ycb/002_master_chef_can/textured_simple_reoriented.obj", "/data/osd/README.md"};
  return m;
}

TEST(RunManifestTest, RoundTripsEveryField) {
  const RunManifest m = Sample();
  auto back = ParseRunManifest(RunManifestJson(m), "run.json");
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->id, m.id);
  EXPECT_EQ(back->spec_file, m.spec_file);
  EXPECT_EQ(back->quick, m.quick);
  EXPECT_EQ(back->seed, m.seed);
  EXPECT_EQ(back->config_hash, m.config_hash);
  EXPECT_EQ(back->git_commit, m.git_commit);
  EXPECT_EQ(back->git_dirty, m.git_dirty);
  EXPECT_EQ(back->shard_index, 1);
  EXPECT_EQ(back->shard_count, 3);
  EXPECT_EQ(back->trial_ids, m.trial_ids);
  EXPECT_EQ(back->complete, true);
  EXPECT_EQ(back->size, "quick");
  EXPECT_EQ(back->data_files, m.data_files);
}

TEST(RunManifestTest, ManifestsWithoutSizeOrDataFilesReadTheirQuickFlag) {
  for (const bool quick : {true, false}) {
    RunManifest m = Sample();
    m.quick = quick;
    nlohmann::json j = nlohmann::json::parse(RunManifestJson(m));
    j.erase("size");
    j.erase("data_files");
    auto back = ParseRunManifest(j.dump(), "run.json");
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(back->size, quick ? "quick" : "full");
    EXPECT_TRUE(back->data_files.empty());
  }
}

TEST(RunManifestTest, UntrustworthyManifestsAreCorruptNamingTheFile) {
  const std::string good = RunManifestJson(Sample());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
  };
  const std::string cases[] = {
      "{}",                                                      // no key at all
      "[1, 2]",                                                  // not an object
      "{\"id\": \"x\"",                                          // truncated
      with("\"index\": 1", "\"index\": \"1\""),                  // wrong type
      with("\"id\": \"p15_table2\"", "\"id\": \"../../etc\""),   // a path, not an id
      with("\"id\": \"p15_table2\"", "\"id\": \"\""),            // empty id
      with("\"index\": 1", "\"index\": 3"),                      // index >= count
      with("\"count\": 3", "\"count\": 0"),                      // no shards
      with("\"index\": 1", "\"index\": -1"),                     // negative index
      with("angle_deg=015/object=cup", "angle_deg=000/object=cup"),  // a trial listed twice
      with("\"index\": 1", "\"index\": 1e999"),                    // a number past double's range
      with("\"size\": \"quick\"", "\"size\": \"medium\""),           // not a run size
      with("\"/data/osd/README.md\"", "7"),                          // a data file that is not a path
  };
  for (const std::string& text : cases) {
    auto m = ParseRunManifest(text, "out/e/shard_1_of_3/run.json");
    ASSERT_FALSE(m.ok()) << text;
    EXPECT_EQ(m.status().code(), StatusCode::kInvalidInput) << text;
    EXPECT_EQ(m.status().message().rfind("out/e/shard_1_of_3/run.json: corrupt manifest: ", 0), 0u)
        << m.status().message();
    EXPECT_EQ(m.status().message().find('\n'), std::string::npos) << m.status().message();
  }
}

}  // namespace
}  // namespace perceptbench::experiments
