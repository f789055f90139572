// run.json: a manifest round-trips exactly; what a merge must not trust (a missing or mistyped key, an
// id that would name a folder outside the output root, a shard outside 0 <= index < count, a trial
// listed twice) is a "corrupt manifest" error naming the file.
#include "experiments/runner/run_manifest.h"

#include <gtest/gtest.h>

#include <string>

namespace perceptbench::experiments {
namespace {

RunManifest Sample() {
  RunManifest m;
  m.id = "p15_table2";
  m.spec_file = "/repo/experiments/p15_vosch/table2.yaml";
  m.quick = true;
  m.seed = 18446744073709551615ull;
  m.config_hash = "ab12";
  m.git_commit = "c68d053";
  m.git_dirty = true;
  m.shard_index = 1;
  m.shard_count = 3;
  m.trial_ids = {"angle_deg=000/object=cup", "angle_deg=015/object=cup"};
  m.complete = true;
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
