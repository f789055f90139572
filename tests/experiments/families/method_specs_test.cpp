#include "experiments/families/method_specs.h"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "methods/register_builtin.h"

namespace perceptbench::experiments {
namespace {

ConfigNode MethodsNode(const std::string& yaml) {
  auto root = ConfigNode::LoadString(yaml, "m.yaml");
  EXPECT_TRUE(root.ok()) << root.status().message();
  return root.value().Child("methods").value();
}

Result<std::vector<MethodSpec>> ReadWithRegistry(const std::string& yaml) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  return ReadMethodSpecs(MethodsNode(yaml), [&](const ConfigNode& item, MethodSpec* m) {
    return CheckCreatable(registries.classifiers, *m, item);
  });
}

TEST(MethodSpecsTest, LabelDefaultsToTheNameAndParamsAreKept) {
  auto specs = ReadWithRegistry(
      "methods:\n"
      "  - {name: pcl_vfh_nn}\n"
      "  - {name: pcl_vfh_nn, label: vfh_l1, params: {metric: l1}}\n");
  ASSERT_TRUE(specs.ok()) << specs.status().message();
  ASSERT_EQ(specs->size(), 2u);
  EXPECT_EQ((*specs)[0].label, "pcl_vfh_nn");
  EXPECT_TRUE((*specs)[0].params.empty());
  EXPECT_EQ((*specs)[1].label, "vfh_l1");
  EXPECT_EQ((*specs)[1].params.at("metric"), "l1");
}

TEST(MethodSpecsTest, RejectsDuplicateAndNonSnakeCaseLabelsAtTheElement) {
  auto twice = ReadWithRegistry("methods:\n  - {name: pcl_vfh_nn}\n  - {name: pcl_vfh_nn}\n");
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.status().message().find("m.yaml:3:"), std::string::npos) << twice.status().message();
  EXPECT_NE(twice.status().message().find("listed twice"), std::string::npos);

  auto bad_label = ReadWithRegistry("methods:\n  - {name: pcl_vfh_nn, label: \"VFH 1\"}\n");
  ASSERT_FALSE(bad_label.ok());
  EXPECT_NE(bad_label.status().message().find("not snake_case"), std::string::npos);

  auto empty = ReadWithRegistry("methods: []\n");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.status().message().find("list at least one method"), std::string::npos);
}

TEST(MethodSpecsTest, UnknownNamesAndBadParamsFailAtPlanningTime) {
  auto unknown = ReadWithRegistry("methods:\n  - {name: no_such_method}\n");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.status().message().find("valid names"), std::string::npos) << unknown.status().message();

  auto bad_param = ReadWithRegistry("methods:\n  - {name: pcl_vfh_nn, params: {no_such_key: 1}}\n");
  ASSERT_FALSE(bad_param.ok());
  EXPECT_NE(bad_param.status().message().find("m.yaml:2:"), std::string::npos) << bad_param.status().message();
  EXPECT_NE(bad_param.status().message().find("no_such_key"), std::string::npos);
}

TEST(RunOnceTest, RunsTheWorkOnceAndEveryCallerSeesItsStatus) {
  RunOnce once;
  std::atomic<int> runs{0};
  std::vector<std::thread> threads;
  std::vector<Status> seen(4);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      seen[t] = once.Run([&] {
        ++runs;
        return InvalidInput("training failed");
      });
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(runs.load(), 1);
  for (const Status& s : seen) EXPECT_EQ(s.message(), "training failed");
  EXPECT_EQ(once.Run([] { return Status::Ok(); }).message(), "training failed");  // not run again
}

}  // namespace
}  // namespace perceptbench::experiments
