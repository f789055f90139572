#include "methods/api/method_registry.h"

#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "datasets/core/params_codec.h"
#include "methods/register_builtin.h"

namespace perceptbench {
namespace {

using nlohmann::json;

class Greeter {
 public:
  virtual ~Greeter() = default;
  virtual std::string Name() const = 0;
  virtual std::string Greet() const = 0;
};

struct HelloParams {
  std::string greeting = "hello";
  Status Validate() const { return greeting.empty() ? params::FieldError("greeting", "must not be empty") : Status(); }
  template <class F>
  void VisitFields(F&& f) {
    f("greeting", greeting);
  }
};

class Hello : public Greeter {
 public:
  explicit Hello(HelloParams p) : p_(std::move(p)) {}
  static Result<std::unique_ptr<Greeter>> Create(const json& j) {
    PB_ASSIGN_OR_RETURN(HelloParams p, params::FromJson<HelloParams>(j));
    return std::unique_ptr<Greeter>(std::make_unique<Hello>(p));
  }
  std::string Name() const override { return "hello"; }
  std::string Greet() const override { return p_.greeting; }

 private:
  HelloParams p_;
};

MethodRegistry<Greeter> MakeRegistry() {
  MethodRegistry<Greeter> r("greeting");
  r.Add("hello", "says hello", &Hello::Create);
  r.Add("thrower", "throws from its factory",
        [](const json&) -> Result<std::unique_ptr<Greeter>> { throw std::runtime_error("boom"); });
  return r;
}

TEST(MethodRegistryTest, CreatesByNameWithParams) {
  const auto r = MakeRegistry();
  Result<std::unique_ptr<Greeter>> g = r.Create("hello", json{{"greeting", "hi"}});
  ASSERT_TRUE(g.ok()) << g.status().message();
  EXPECT_EQ(g.value()->Greet(), "hi");
  Result<std::unique_ptr<Greeter>> d = r.Create("hello", json());
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.value()->Greet(), "hello");
}

TEST(MethodRegistryTest, UnknownNameListsValidNames) {
  const auto r = MakeRegistry();
  Result<std::unique_ptr<Greeter>> g = r.Create("helo", json::object());
  ASSERT_FALSE(g.ok());
  EXPECT_EQ(g.status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(g.status().message(), "unknown greeting method \"helo\"; valid names: hello, thrower");
  MethodRegistry<Greeter> empty("greeting");
  EXPECT_EQ(empty.Create("x", json()).status().message(),
            "unknown greeting method \"x\"; valid names: (none registered)");
}

TEST(MethodRegistryTest, FactoryErrorsGetTheMethodAsContext) {
  const auto r = MakeRegistry();
  EXPECT_EQ(r.Create("hello", json{{"greting", "x"}}).status().message(),
            "greeting method \"hello\": greting: unknown key; valid keys: greeting");
  EXPECT_EQ(r.Create("hello", json{{"greeting", ""}}).status().message(),
            "greeting method \"hello\": greeting: must not be empty");
  Result<std::unique_ptr<Greeter>> t = r.Create("thrower", json());
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().code(), StatusCode::kInternal);
  EXPECT_EQ(t.status().message(), "greeting method \"thrower\": factory threw: boom");
}

TEST(MethodRegistryTest, NamesListAndHas) {
  const auto r = MakeRegistry();
  EXPECT_EQ(r.Names(), (std::vector<std::string>{"hello", "thrower"}));
  EXPECT_TRUE(r.Has("hello"));
  EXPECT_FALSE(r.Has("Hello"));
  EXPECT_EQ(r.List().at("hello"), "says hello");
  EXPECT_EQ(r.family(), "greeting");
}

TEST(MethodRegistryTest, MethodNamesMustBeStableSnakeCase) {
  EXPECT_TRUE(IsValidMethodName("pcl_vfh_nn"));
  EXPECT_TRUE(IsValidMethodName("p01_cvfh"));
  for (const char* bad : {"", "PclVfh", "1abc", "_a", "a_", "a__b", "a-b", "a b", "vfh.nn"}) {
    EXPECT_FALSE(IsValidMethodName(bad)) << bad;
  }
}

TEST(MethodRegistryDeathTest, DuplicateOrBadNamesAreProgrammerErrors) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        auto r = MakeRegistry();
        r.Add("hello", "again", &Hello::Create);
      },
      "registered twice");
  EXPECT_DEATH(
      {
        MethodRegistry<Greeter> r("greeting");
        r.Add("Bad-Name", "", &Hello::Create);
      },
      "not stable snake_case");
}

TEST(MethodRegistryDeathTest, FactoryMustMakeTheNamedMethod) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(
      {
        MethodRegistry<Greeter> r("greeting");
        r.Add("other", "", &Hello::Create);  // makes a method named "hello"
        (void)r.Create("other", json());
      },
      "factory made a method named \"hello\"");
}

TEST(BuiltinMethodsTest, EveryFamilyRegistryIsFilledExplicitly) {
  Registries registries;
  RegisterBuiltinMethods(registries);
  EXPECT_TRUE(registries.classifiers.Has("pcl_vfh_nn"));
  EXPECT_EQ(registries.classifiers.family(), "classification");
  EXPECT_EQ(registries.pose_estimators.family(), "recognition");
  EXPECT_EQ(registries.surface_reconstructors.family(), "surface_reconstruction");
  for (const auto& [name, description] : registries.classifiers.List()) {
    EXPECT_TRUE(IsValidMethodName(name)) << name;
    EXPECT_FALSE(description.empty()) << name;
  }
}

}  // namespace
}  // namespace perceptbench
