// hvi sweep's cases (include/hvi/sweep/sweep.hpp): ranges and lists, variables used as {name} in
// --set values, the combinations in order, and the errors that name --vary.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hvi/core/error.hpp"
#include "hvi/sweep/sweep.hpp"

namespace hvi::sweep {
namespace {

using Strings = std::vector<std::string>;

TEST(SweepCases, RangesIncludeTheirEndWithoutRoundOff) {
  EXPECT_EQ(parse_variation("v=600:900:50", {"b.x=[0, 0, {v}]"}).values,
            (Strings{"600", "650", "700", "750", "800", "850", "900"}));
  // 0.1 + 2 x 0.1 is 0.30000000000000004 in binary; the value written is the range's 0.3.
  EXPECT_EQ(parse_variation("run.end_time=0.1:0.3:0.1", {}).values, (Strings{"0.1", "0.2", "0.3"}));
  EXPECT_EQ(parse_variation("body.p.spacing=1e-3:0.25e-3:-0.25e-3", {}).values,
            (Strings{"0.001", "0.00075", "0.0005", "0.00025"}));
  // A STOP the steps do not reach exactly is not passed.
  EXPECT_EQ(parse_variation("run.end_time=1:2:0.4", {}).values, (Strings{"1", "1.4", "1.8"}));
}

TEST(SweepCases, ListsOfTomlValues) {
  EXPECT_EQ(parse_variation("sph.kernel=\"cubic\",\"wendland\"", {}).values, (Strings{"\"cubic\"", "\"wendland\""}));
  // With a ';' the list is split there: arrays keep their commas.
  EXPECT_EQ(parse_variation("body.b.velocity=[0, 0, 1]; [0, 0, 2]", {}).values,
            (Strings{"[0, 0, 1]", "[0, 0, 2]"}));
  EXPECT_FALSE(parse_variation("body.b.spacing=1e-3,2e-3", {}).variable);
  EXPECT_TRUE(parse_variation("speed=100,200", {"body.b.velocity=[0, 0, -{speed}]"}).variable);
}

TEST(SweepCases, CombinationsFirstVariationOutermost) {
  const std::vector<Variation> variations = {parse_variation("speed=100,200", {"body.b.velocity=[0, 0, -{speed}]"}),
                                             parse_variation("body.t.spacing=1e-3,2e-3,4e-3", {})};
  const auto cases = all_cases(variations);
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[0], (Strings{"100", "1e-3"}));
  EXPECT_EQ(cases[2], (Strings{"100", "4e-3"}));
  EXPECT_EQ(cases[3], (Strings{"200", "1e-3"}));
  EXPECT_EQ(case_overrides(variations, cases[4], {"run.end_time=1e-5", "body.b.velocity=[0, 0, -{speed}]"}),
            (Strings{"run.end_time=1e-5", "body.b.velocity=[0, 0, -200]", "body.t.spacing=2e-3"}));
}

TEST(SweepCases, BadVariationsNameTheOption) {
  const auto message_of = [](const std::string& spec) {
    try {
      parse_variation(spec, {});
    } catch (const InputError& error) {
      EXPECT_EQ(error.key(), "--vary");
      return error.message();
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of("run.end_time").find("expected NAME=START:STOP:STEP or NAME=V1,V2,..."), std::string::npos);
  EXPECT_NE(message_of("run.end_time=1:2").find("a range is START:STOP:STEP"), std::string::npos);
  EXPECT_NE(message_of("run.end_time=2:1:0.5").find("the STEP must lead from START to STOP"), std::string::npos);
  EXPECT_NE(message_of("run.end_time=1:2:0").find("the STEP must lead"), std::string::npos);
  EXPECT_NE(message_of("run.end_time=0:1:1e-6").find("more than 10 000 values"), std::string::npos);
  EXPECT_NE(message_of("run.end_time=1,,2").find("an empty value"), std::string::npos);
  EXPECT_NE(message_of("speed=1,2").find("'speed' is neither a deck path (table.key, e.g. run.end_time) nor a {speed}"),
            std::string::npos);
}

}  // namespace
}  // namespace hvi::sweep
