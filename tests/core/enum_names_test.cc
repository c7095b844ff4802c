// The enum name tables' helpers (core/enum_names.h) on an enum of the test's own; each layer's tests check its
// own tables with testing::ExpectNamesEveryValue.
#include "core/enum_names.h"

#include <gtest/gtest.h>

#include "tests/test_helpers.h"

namespace rummage {
namespace {

enum class Fruit { kApple, kPear, kPlum };
constexpr EnumName<Fruit> kFruitNames[] = {{Fruit::kApple, "apple"}, {Fruit::kPear, "pear"}, {Fruit::kPlum, "plum"}};
constexpr EnumName<Fruit> kTwoFruitNames[] = {{Fruit::kPear, "pear"}, {Fruit::kApple, "apple"}};

TEST(EnumNamesTest, NamesParseAndListFromOneTable) {
  testing::ExpectNamesEveryValue(kFruitNames, Fruit::kPlum);
  static_assert(NameIn(kFruitNames, Fruit::kPear)[0] == 'p', "usable at compile time");
  EXPECT_STREQ(NameIn(kTwoFruitNames, Fruit::kApple), "apple");  // by value, not by position
  EXPECT_STREQ(NameIn(kTwoFruitNames, Fruit::kPlum), "unknown");
  Fruit fruit = Fruit::kPlum;
  EXPECT_FALSE(ParseIn(kFruitNames, "Apple", &fruit));  // exact spelling only
  EXPECT_FALSE(ParseIn(kFruitNames, "", &fruit));
  EXPECT_EQ(fruit, Fruit::kPlum);
  EXPECT_EQ(NameListIn(kFruitNames), "apple, pear or plum");
  EXPECT_EQ(NameListIn(kTwoFruitNames), "pear or apple");
}

}  // namespace
}  // namespace rummage
