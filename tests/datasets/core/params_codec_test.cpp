#include "datasets/core/params_codec.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace perceptbench {
namespace {

using nlohmann::json;

enum class Shape { kPlane, kSphere };
std::vector<std::pair<Shape, const char*>> EnumNames(Shape) { return {{Shape::kPlane, "plane"}, {Shape::kSphere, "sphere"}}; }

struct Inner {
  double radius_m = 0.02;  // metres
  int iterations = 5;
  Status Validate() const { return params::RequireGreater("radius_m", radius_m, 0.0); }
  template <class F>
  void VisitFields(F&& f) {
    f("radius_m", radius_m);
    f("iterations", iterations);
  }
};

struct TestParams {
  bool enabled = true;
  int count = 3;
  uint32_t small_unsigned = 7;
  uint64_t seed = 42;
  float gain = 0.5f;
  double voxel_m = 0.005;
  std::string name = "default";
  Shape shape = Shape::kSphere;
  std::vector<double> thresholds = {0.1, 0.2};
  std::vector<Shape> shapes = {Shape::kPlane};
  std::vector<bool> flags = {true, false};
  Inner inner;

  Status Validate() const {
    PB_RETURN_IF_ERROR(params::RequireGreater("voxel_m", voxel_m, 0.0));
    PB_RETURN_IF_ERROR(params::RequireAtLeast("count", count, 1));
    PB_RETURN_IF_ERROR(params::Nested("inner", inner.Validate()));
    return Status::Ok();
  }
  template <class F>
  void VisitFields(F&& f) {
    f("enabled", enabled);
    f("count", count);
    f("small_unsigned", small_unsigned);
    f("seed", seed);
    f("gain", gain);
    f("voxel_m", voxel_m);
    f("name", name);
    f("shape", shape);
    f("thresholds", thresholds);
    f("shapes", shapes);
    f("flags", flags);
    f("inner", inner);
  }
};

bool operator==(const TestParams& a, const TestParams& b) { return params::ToJson(a) == params::ToJson(b); }

/// The error message of FromJson(j), "" when it succeeded.
std::string ErrorOf(const json& j) {
  Result<TestParams> r = params::FromJson<TestParams>(j);
  if (r.ok()) return "";
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  return r.status().message();
}

TEST(ParamsTest, ToJsonListsEveryFieldWithEnumsAsNames) {
  const json j = params::ToJson(TestParams{});
  EXPECT_EQ(j.size(), 12u);
  EXPECT_EQ(j["enabled"], true);
  EXPECT_EQ(j["count"], 3);
  EXPECT_EQ(j["seed"], 42u);
  EXPECT_EQ(j["voxel_m"], 0.005);
  EXPECT_EQ(j["name"], "default");
  EXPECT_EQ(j["shape"], "sphere");
  EXPECT_EQ(j["shapes"], json::array({"plane"}));
  EXPECT_EQ(j["flags"], json::array({true, false}));
  EXPECT_EQ(j["inner"], json({{"radius_m", 0.02}, {"iterations", 5}}));
  EXPECT_EQ(params::FieldNames<TestParams>().front(), "enabled");
  EXPECT_EQ(params::FieldNames<TestParams>().back(), "inner");
}

TEST(ParamsTest, NullAndEmptyObjectGiveDefaults) {
  for (const json& j : {json(nullptr), json::object()}) {
    Result<TestParams> r = params::FromJson<TestParams>(j);
    ASSERT_TRUE(r.ok()) << r.status().message();
    EXPECT_TRUE(r.value() == TestParams{});
  }
}

TEST(ParamsTest, RoundTripsNonDefaultValuesExactly) {
  TestParams p;
  p.enabled = false;
  p.count = 11;
  p.small_unsigned = 4000000000u;
  p.seed = 18446744073709551615ull;
  p.gain = 0.1f;  // not exactly representable: must survive float -> JSON double -> float
  p.voxel_m = 1.0 / 3.0;
  p.name = "with \"quotes\" and unicode \xc3\xa9";
  p.shape = Shape::kPlane;
  p.thresholds = {};
  p.shapes = {Shape::kSphere, Shape::kPlane};
  p.flags = {false};
  p.inner.radius_m = 0.125;
  p.inner.iterations = 100;
  const json j = params::ToJson(p);
  // Through text as well (what summary.json and experiment files hold).
  Result<TestParams> back = params::FromJson<TestParams>(json::parse(j.dump()));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back.value().gain, p.gain);
  EXPECT_EQ(back.value().voxel_m, p.voxel_m);
  EXPECT_EQ(back.value().seed, p.seed);
  EXPECT_EQ(back.value().small_unsigned, p.small_unsigned);
  EXPECT_EQ(back.value().name, p.name);
  EXPECT_TRUE(back.value() == p);
  EXPECT_EQ(params::ToJson(back.value()), j);
}

TEST(ParamsTest, PartialObjectOverridesOnlyGivenKeys) {
  Result<TestParams> r = params::FromJson<TestParams>(json{{"count", 9}, {"inner", {{"iterations", 2}}}});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(r.value().count, 9);
  EXPECT_EQ(r.value().inner.iterations, 2);
  EXPECT_EQ(r.value().inner.radius_m, 0.02);  // default kept
  EXPECT_EQ(r.value().voxel_m, 0.005);
}

TEST(ParamsTest, UnknownKeysAreRejectedWithTheKeyAndTheValidKeys) {
  const std::string e = ErrorOf(json{{"voxel_mm", 5}});
  EXPECT_EQ(e.rfind("voxel_mm: unknown key; valid keys: ", 0), 0u) << e;
  EXPECT_EQ(e.substr(e.size() - 9), ", voxel_m") << e;
  EXPECT_NE(e.find("count"), std::string::npos) << e;
  const std::string nested = ErrorOf(json{{"inner", {{"radius", 1.0}}}});
  EXPECT_EQ(nested.rfind("inner.radius: unknown key; valid keys: iterations, radius_m", 0), 0u) << nested;
}

TEST(ParamsTest, WrongTypesAreRejectedNamingTheKey) {
  struct Case {
    json j;
    std::string prefix;
  };
  const std::vector<Case> cases = {
      {{{"enabled", 1}}, "enabled: expected true or false, got number 1"},
      {{{"count", 2.5}}, "count: expected an integer, got number 2.5"},
      {{{"count", 2.0}}, "count: expected an integer"},
      {{{"count", "3"}}, "count: expected an integer, got string \"3\""},
      {{{"voxel_m", "5mm"}}, "voxel_m: expected a number, got string \"5mm\""},
      {{{"voxel_m", nullptr}}, "voxel_m: expected a number, got null"},
      {{{"name", 3}}, "name: expected a string"},
      {{{"shape", 1}}, "shape: expected a string (one of plane, sphere)"},
      {{{"shape", "cube"}}, "shape: unknown value \"cube\"; valid values: plane, sphere"},
      {{{"thresholds", 0.1}}, "thresholds: expected an array"},
      {{{"thresholds", {0.1, "x"}}}, "thresholds[1]: expected a number"},
      {{{"shapes", {"plane", "cube"}}}, "shapes[1]: unknown value \"cube\""},
      {{{"inner", 3}}, "inner: expected an object"},
      {{{"inner", {{"iterations", true}}}}, "inner.iterations: expected an integer"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf(c.j);
    EXPECT_EQ(e.rfind(c.prefix, 0), 0u) << c.j.dump() << " -> " << e;
  }
}

TEST(ParamsTest, IntegerRangesAreChecked) {
  EXPECT_EQ(ErrorOf(json{{"count", 3000000000ll}}).rfind("count: integer 3000000000 out of range", 0), 0u);
  EXPECT_EQ(ErrorOf(json{{"small_unsigned", -1}}).rfind("small_unsigned: integer -1 out of range", 0), 0u);
  EXPECT_EQ(ErrorOf(json{{"small_unsigned", 5000000000ull}}).rfind("small_unsigned: integer", 0), 0u);
  EXPECT_EQ(ErrorOf(json{{"seed", -5}}).rfind("seed: integer -5 out of range", 0), 0u);
  EXPECT_EQ(ErrorOf(json{{"gain", 1e300}}).rfind("gain: number", 0), 0u);
  EXPECT_EQ(ErrorOf(json{{"count", -2147483648ll}}).rfind("count: must be >= 1", 0), 0u);  // in range, invalid
}

TEST(ParamsTest, NonObjectsAreRejected) {
  EXPECT_EQ(ErrorOf(json(5)), "params: expected an object, got number 5");
  EXPECT_EQ(ErrorOf(json::array()).rfind("params: expected an object, got array", 0), 0u);
}

TEST(ParamsTest, ValidateRunsAfterParsing) {
  EXPECT_EQ(ErrorOf(json{{"voxel_m", -0.01}}), "voxel_m: must be > 0 (got -0.01)");
  EXPECT_EQ(ErrorOf(json{{"inner", {{"radius_m", 0}}}}), "inner.radius_m: must be > 0 (got 0)");
}

TEST(ParamsTest, EnumHelpers) {
  EXPECT_EQ(params::EnumToString(Shape::kPlane), "plane");
  EXPECT_EQ(params::EnumValidNames<Shape>(), "plane, sphere");
  Result<Shape> s = params::ParseEnum<Shape>("sphere", "shape");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value(), Shape::kSphere);
  EXPECT_EQ(params::ParseEnum<Shape>("Sphere", "k").status().message(),
            "k: unknown value \"Sphere\"; valid values: plane, sphere");
}

TEST(ParamChecksTest, MessagesNameTheKey) {
  EXPECT_TRUE(params::RequireInRange("x", 0.5, 0, 1).ok());
  EXPECT_EQ(params::RequireInRange("x", 2, 0, 1).message(), "x: must be in [0, 1] (got 2)");
  EXPECT_EQ(params::RequireFinite("x", std::nan("")).message(), "x: must be finite (got nan)");
  EXPECT_FALSE(params::RequireGreater("x", std::nan(""), 0).ok());
  EXPECT_FALSE(params::RequireAtLeast("x", -std::numeric_limits<double>::infinity(), -1e300).ok());
}

}  // namespace
}  // namespace perceptbench
