#include "app/cli_args.h"

#include <gtest/gtest.h>

namespace rubble::app {
namespace {

const std::vector<OptionSpec> kSpecs = {
    {"quakes", true, false, ""}, {"set", true, true, ""}, {"force", false, false, ""}};

TEST(CliArgs, PositionalsValuesAndFlags) {
  auto a = parseArgs("run", kSpecs,
                     {"scene.toml", "--quakes", "5", "--set=a.b=1", "--set", "c=2", "--force"});
  ASSERT_TRUE(a) << a.error().message;
  EXPECT_EQ(a->positional, std::vector<std::string>{"scene.toml"});
  EXPECT_EQ(*a->getInt("quakes", 0, 0, 10), 5);
  EXPECT_EQ(a->all("set"), (std::vector<std::string>{"a.b=1", "c=2"}));
  EXPECT_TRUE(a->has("force"));
}

TEST(CliArgs, Errors) {
  EXPECT_FALSE(parseArgs("run", kSpecs, {"--nope"}));
  EXPECT_FALSE(parseArgs("run", kSpecs, {"-x"}));
  EXPECT_FALSE(parseArgs("run", kSpecs, {"--quakes"}));
  EXPECT_FALSE(parseArgs("run", kSpecs, {"--quakes", "1", "--quakes", "2"}));
  EXPECT_FALSE(parseArgs("run", kSpecs, {"--force=yes"}));
  auto a = parseArgs("run", kSpecs, {"--quakes", "12x"});
  ASSERT_TRUE(a);
  auto q = a->getInt("quakes", 0, 0, 100);
  ASSERT_FALSE(q);
  EXPECT_NE(q.error().message.find("--quakes 12x"), std::string::npos);
  auto b = parseArgs("run", kSpecs, {"--quakes", "500"});
  EXPECT_FALSE(b->getInt("quakes", 0, 0, 100));
}

}  // namespace
}  // namespace rubble::app
