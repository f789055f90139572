#include "datasets/core/sha256.h"

#include <gtest/gtest.h>

namespace perceptbench {
namespace {

TEST(Sha256Test, MatchesFips180Vectors) {
  EXPECT_EQ(Sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256Test, BuilderSeparatesFields) {
  EXPECT_NE(Sha256Builder().Add("ab").Add("c").Hex(), Sha256Builder().Add("a").Add("bc").Hex());
  EXPECT_EQ(Sha256Builder().Add(0.1).Add(3LL).Hex(), Sha256Builder().Add(0.1).Add(3LL).Hex());
  EXPECT_NE(Sha256Builder().Add(0.1).Hex(), Sha256Builder().Add(0.1000000001).Hex());
}

}  // namespace
}  // namespace perceptbench
