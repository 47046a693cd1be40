#include "core/params.hpp"

#include <gtest/gtest.h>

namespace formsim {
namespace {

TEST(ParamSet, DefaultsAndErrorsNameTheKey) {
  const std::vector<ParamSpec> specs = {
      ParamSpec::number("speed", 0.3, "m/s", "forward speed", 0.0, 1.0),
      ParamSpec::boolean("safety", true, "use the rule")};
  ParamSet p = defaultParams(specs);
  EXPECT_DOUBLE_EQ(p.number("speed"), 0.3);
  EXPECT_TRUE(p.flag("safety"));
  EXPECT_THROW(p.number("nope"), std::logic_error);

  ParamSet located("s.yaml", "robots.a.controller");
  ParamValue v;
  v.number = 2.0;
  v.line = 17;
  located.set("h", v);
  const ConfigError e = located.error("h", "must be > 1");
  EXPECT_EQ(e.file(), "s.yaml");
  EXPECT_EQ(e.line(), 17);
  EXPECT_EQ(e.key(), "robots.a.controller.h");
  EXPECT_STREQ(e.what(), "s.yaml:17: key 'robots.a.controller.h': must be > 1");
}

TEST(ParamSpec, DefaultText) {
  EXPECT_EQ(ParamSpec::number("x", 0.25, "m", "", 0.0, 1.0).defaultText(), "0.25");
  EXPECT_EQ(ParamSpec::vector("o", {1, 1}, 2, "m", "").defaultText(), "[1, 1]");
  EXPECT_EQ(ParamSpec::choice("c", "off", {"off", "on"}, "").defaultText(), "off");
}

}  // namespace
}  // namespace formsim
