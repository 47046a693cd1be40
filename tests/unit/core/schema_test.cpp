#include "core/schema.hpp"

#include <gtest/gtest.h>

namespace formsim {
namespace {

struct Inner {
  double gain = 2.0;
};

struct Demo {
  double speed = 0.3;
  int count = 7;
  bool on = true;
  std::string mode = "off";
  Vec2 offset = Vec2(1.0, -1.0);
  Pose2 start{1.0, 2.0, 0.5};
  Inner inner;

  void validate(const ParamSet& at) const {
    if (inner.gain <= speed) throw at.error("gain", "must exceed speed");
  }
  static const Schema<Demo>& schema() {
    static const Schema<Demo> s =
        Schema<Demo>()
            .number("speed", &Demo::speed, "m/s", Range::above(0.0, 1.0), "forward speed")
            .integer("count", &Demo::count, Range::closed(1, 10), "how many")
            .boolean("on", &Demo::on, "switch")
            .choice("mode", &Demo::mode, {"off", "on"}, "mode")
            .vec2("offset", &Demo::offset, "m", Range::closed(-5.0, 5.0), "offset")
            .pose("start", &Demo::start, "m, m, rad", kWorldCoordinate, "start")
            .number("gain", {&Demo::inner, &Inner::gain}, "", Range::closed(0.0, 10.0), "gain");
    return s;
  }
};

TEST(Schema, DefaultsComeFromTheInClassInitialisers) {
  const std::vector<ParamSpec> specs = Demo::schema().specs();
  ASSERT_EQ(specs.size(), 7u);
  EXPECT_EQ(specs[0].name, "speed");
  EXPECT_DOUBLE_EQ(specs[0].def.number, 0.3);
  EXPECT_EQ(specs[1].def.type, ParamType::kInteger);
  EXPECT_DOUBLE_EQ(specs[1].def.number, 7.0);
  EXPECT_TRUE(specs[2].def.flag);
  EXPECT_EQ(specs[3].def.text, "off");
  EXPECT_EQ(specs[3].choices, (std::vector<std::string>{"off", "on"}));
  EXPECT_EQ(specs[4].def.vec, (std::vector<double>{1.0, -1.0}));
  EXPECT_EQ(specs[4].vec_size, 2u);
  EXPECT_EQ(specs[5].def.vec, (std::vector<double>{1.0, 2.0, 0.5}));
  EXPECT_DOUBLE_EQ(specs[6].def.number, 2.0);  // nested field
  EXPECT_EQ(specs[0].rangeText(), "(0, 1]");
  EXPECT_EQ(specs[4].rangeText(), "[-5, 5]");
}

TEST(Schema, FromSetsEveryFieldIncludingNestedOnes) {
  ParamSet p = Demo::schema().params();
  ParamValue v = p.value("gain");
  v.number = 4.0;
  p.set("gain", v);
  v = p.value("offset");
  v.vec = {3.0, 4.0};
  p.set("offset", v);
  const Demo d = Demo::schema().from(p);
  EXPECT_DOUBLE_EQ(d.inner.gain, 4.0);
  EXPECT_DOUBLE_EQ(d.offset.x(), 3.0);
  EXPECT_DOUBLE_EQ(d.offset.y(), 4.0);
  EXPECT_EQ(d.count, 7);
  EXPECT_DOUBLE_EQ(d.start.theta, 0.5);
}

TEST(Schema, ValidateNamesTheKey) {
  ParamSet p("s.yaml", "robots.a");
  ParamValue v = Demo::schema().spec("gain")->def;
  v.number = 0.1;
  v.line = 12;
  p.set("gain", v);
  try {
    Demo::schema().from(p);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "robots.a.gain");
    EXPECT_EQ(e.line(), 12);
  }
}

TEST(Schema, ParamsRoundTripsAStruct) {
  Demo d;
  d.speed = 0.7;
  d.mode = "on";
  d.inner.gain = 9.0;
  const Demo back = Demo::schema().from(Demo::schema().params(d));
  EXPECT_DOUBLE_EQ(back.speed, 0.7);
  EXPECT_EQ(back.mode, "on");
  EXPECT_DOUBLE_EQ(back.inner.gain, 9.0);
}

struct Unbounded {
  double x = 0.0;
};

TEST(Schema, RefusesAnInfiniteRange) {
  EXPECT_THROW(
      Schema<Unbounded>().number("x", &Unbounded::x, "m",
                                 Range::closed(0.0, std::numeric_limits<double>::infinity()), ""),
      std::logic_error);
  EXPECT_THROW(Schema<Unbounded>().number("x", &Unbounded::x, "m", Range::closed(1.0, 0.0), ""),
               std::logic_error);
}

TEST(ParamSpec, InRangeHonoursExclusiveEnds) {
  ParamSpec s = ParamSpec::number("x", 0.5, "", "", 0.0, 1.0);
  EXPECT_TRUE(s.inRange(0.0));
  s.min_exclusive = true;
  EXPECT_FALSE(s.inRange(0.0));
  EXPECT_TRUE(s.inRange(1.0));
  s.max_exclusive = true;
  EXPECT_FALSE(s.inRange(1.0));
  EXPECT_FALSE(s.inRange(std::numeric_limits<double>::quiet_NaN()));
}

}  // namespace
}  // namespace formsim
