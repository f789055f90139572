#include "experiments/spec/config_node.h"

#include <gtest/gtest.h>

#include <string>

namespace perceptbench::experiments {
namespace {

ConfigNode Load(const std::string& text) {
  auto n = ConfigNode::LoadString(text, "x.yaml");
  EXPECT_TRUE(n.ok()) << n.status().message();
  return n.value();
}

TEST(ConfigNodeTest, NonFiniteNumbersStayTextInJson) {
  EXPECT_EQ(Load("a: nan\nb: -inf\nc: 1.5\nd: NaN\n").ToJsonText(), R"({"a":"nan","b":"-inf","c":1.5,"d":"NaN"})");
}

TEST(ConfigNodeTest, SyntaxErrorNamesLineAndColumn) {
  auto n = ConfigNode::LoadString("id: a\nmethods: [1, 2\n", "bad.yaml");
  ASSERT_FALSE(n.ok());
  EXPECT_EQ(n.status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(n.status().message().rfind("bad.yaml:", 0), 0u) << n.status().message();
  EXPECT_NE(n.status().message().find(":3:"), std::string::npos) << n.status().message();
}

TEST(ConfigNodeTest, DuplicateKeyIsRejectedWithLocation) {
  auto n = ConfigNode::LoadString("id: a\nviews:\n  level: 1\n  level: 2\n", "dup.yaml");
  ASSERT_FALSE(n.ok());
  EXPECT_EQ(n.status().message(), "dup.yaml:4:3: views.level: duplicate key");
}

TEST(ConfigNodeTest, UnknownKeyIsReportedAfterReads) {
  ConfigNode root = Load("id: a\nviews:\n  level: 1\n  radius: 2\n");
  ASSERT_TRUE(root.Child("id").ok());
  int level = 0;
  ASSERT_TRUE(root.Child("views").value().Read("level", &level).ok());
  EXPECT_EQ(level, 1);
  EXPECT_EQ(root.CheckAllKeysUsed().message(), "x.yaml:4:3: views.radius: unknown key (keys read here: level)");
}

TEST(ConfigNodeTest, WrongTypeAndRangeNameTheKey) {
  ConfigNode root = Load("level: one\nradius_m: -1\nflag: maybe\nname: \"12\"\n");
  int level = 0;
  EXPECT_EQ(root.Read("level", &level).message(), "x.yaml:1:8: level: expected an integer, got 'one'");
  double r = 0;
  EXPECT_EQ(root.Read("radius_m", &r, 0.0).message(), "x.yaml:2:11: radius_m: value -1 is out of range [0, inf]");
  bool flag = false;
  EXPECT_EQ(root.Read("flag", &flag).message(), "x.yaml:3:7: flag: expected true or false, got 'maybe'");
  // A quoted number is a string, not a number.
  EXPECT_FALSE(root.Child("name").value().AsDouble().ok());
  EXPECT_EQ(root.Child("name").value().AsString().value(), "12");
}

TEST(ConfigNodeTest, MissingRequiredKey) {
  ConfigNode root = Load("id: a\n");
  EXPECT_EQ(root.Child("task").status().message(), "x.yaml:1:1: missing required key 'task'");
}

TEST(ConfigNodeTest, AcceptedSubtreeIsNotReportedAsUnknown) {
  ConfigNode root = Load("paper:\n  table:\n    anything: [1, 2]\n    goes: here\n");
  root.Child("paper").value().Child("table").value().AcceptSubtree();
  EXPECT_TRUE(root.CheckAllKeysUsed().ok());
}

TEST(ConfigNodeTest, AliasBombIsCapped) {
  std::string text = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  std::string prev = "a";
  for (int i = 0; i < 8; ++i) {
    const std::string name = "l" + std::to_string(i);
    text += name + ": &" + name + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", *" : "*") + prev;
    text += "]\n";
    prev = name;
  }
  auto n = ConfigNode::LoadString(text, "bomb.yaml");
  ASSERT_FALSE(n.ok());
  EXPECT_NE(n.status().message().find("alias expansion"), std::string::npos) << n.status().message();
}

TEST(ConfigNodeTest, DeepNestingFailsCleanly) {
  const std::string text = "a: " + std::string(3000, '[') + std::string(3000, ']') + "\n";
  auto n = ConfigNode::LoadString(text, "deep.yaml");
  EXPECT_FALSE(n.ok());
}

// Bytes that are not UTF-8 (yaml-cpp passes them through; the JSON view and the config hash cannot
// write them) are refused at their position, without echoing them (found by experiment_file_fuzzer).
TEST(ConfigNodeTest, TextThatIsNotUtf8IsRejectedAtItsPosition) {
  EXPECT_EQ(ConfigNode::LoadString("id: x\ntitle: \"caf\xe9\"\n", "latin1.yaml").status().message(),
            "latin1.yaml:2:8: title: not UTF-8 text");
  EXPECT_EQ(ConfigNode::LoadString("id: x\nm\xff: 1\n", "key.yaml").status().message(),
            "key.yaml:2:1: a key that is not UTF-8 text");
  EXPECT_TRUE(ConfigNode::LoadString("id: x\ntitle: \"caf\xc3\xa9 \xe2\x80\x94 ok\"\n", "utf8.yaml").ok());
}

TEST(ConfigNodeTest, NonMappingDocumentIsRejected) {
  EXPECT_EQ(ConfigNode::LoadString("- 1\n- 2\n", "list.yaml").status().message(),
            "list.yaml: the document must be a mapping of keys");
}

}  // namespace
}  // namespace perceptbench::experiments
