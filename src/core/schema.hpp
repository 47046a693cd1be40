// A parameter struct described once: Schema<T> binds each parameter to a field of T (by member
// pointer) with its name, unit, range and meaning. The default is the field's in-class
// initialiser, read from a default-constructed T and never written again. From that one
// description come the type-erased ParamSpecs (what the scenario reader checks YAML against,
// what `formsim list` prints and the docs tables show) and the way back from a validated
// ParamSet to a T.
//
//   struct MyParams {
//     double speed = 0.3;  ///< m/s
//     void validate(const ParamSet& at) const;  // optional: cross-field rules, naming the key
//     static const Schema<MyParams>& schema();
//   };
//   const Schema<MyParams>& MyParams::schema() {
//     static const Schema<MyParams> s = Schema<MyParams>().number(
//         "speed", &MyParams::speed, "m/s", Range::closed(0.0, 10.0), "forward speed");
//     return s;
//   }
//   MyParams p = MyParams::schema().from(params);  // in Controller::configure
//
// Header-only and free of YAML, so plugins can describe their parameters the same way.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/params.hpp"
#include "core/pose.hpp"

namespace formsim {

/// The interval a number (or each element of a vector) must lie in. Finite: the Schema refuses
/// an infinite or NaN bound, so no parameter accepts a huge or non-finite value.
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool min_exclusive = false;
  bool max_exclusive = false;

  static constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// (lo, hi]: e.g. a length that must be positive.
  static constexpr Range above(double lo, double hi) { return {lo, hi, true, false}; }
  /// [lo, hi): e.g. a probability that must stay below 1.
  static constexpr Range below(double lo, double hi) { return {lo, hi, false, true}; }
};

/// The conventional bounds for coordinates in the world (m) and for angles (rad). 10 km: Box2D
/// works in metres in floats, whose spacing at 1e4 is about 1 mm, so a world much larger would
/// lose the physics' precision (and its sensing grid would pass kMaxGridCells long before).
inline constexpr Range kWorldCoordinate = Range::closed(-1e4, 1e4);
inline constexpr Range kAngleRange = Range::closed(-1e3, 1e3);

/// A field of T, directly (`&T::x`) or one struct down (`{&T::gains, &Gains::h}`).
template <class T, class M>
struct Member {
  Member(M T::*m)  // NOLINT: implicit, so `&T::x` reads as a Member
      : get([m](const T& t) -> const M& { return t.*m; }), ref([m](T& t) -> M& { return t.*m; }) {}
  template <class S>
  Member(S T::*s, M S::*m)
      : get([s, m](const T& t) -> const M& { return (t.*s).*m; }),
        ref([s, m](T& t) -> M& { return (t.*s).*m; }) {}

  std::function<const M&(const T&)> get;
  std::function<M&(T&)> ref;
};

namespace schema_detail {

inline ParamValue toValue(double v) {
  ParamValue p;
  p.type = ParamType::kNumber;
  p.number = v;
  return p;
}
template <class I>
requires std::is_integral_v<I> ParamValue toValue(I v) {
  ParamValue p;
  p.type = ParamType::kInteger;
  p.number = static_cast<double>(v);
  return p;
}
inline ParamValue toValue(bool v) {
  ParamValue p;
  p.type = ParamType::kBool;
  p.flag = v;
  return p;
}
inline ParamValue toValue(const std::string& v) {
  ParamValue p;
  p.type = ParamType::kString;
  p.text = v;
  return p;
}
inline ParamValue toValue(const std::vector<double>& v) {
  ParamValue p;
  p.type = ParamType::kVector;
  p.vec = v;
  return p;
}
inline ParamValue toValue(const Vec2& v) { return toValue(std::vector<double>{v.x(), v.y()}); }
inline ParamValue toValue(const Pose2& v) {
  return toValue(std::vector<double>{v.x, v.y, v.theta});
}
inline ParamValue toValue(const std::vector<Vec2>& pts) {
  ParamValue p;
  p.type = ParamType::kPoints;
  for (const Vec2& q : pts) {
    p.vec.push_back(q.x());
    p.vec.push_back(q.y());
  }
  return p;
}

inline void fromValue(const ParamValue& p, double& v) { v = p.number; }
template <class I>
requires std::is_integral_v<I>
void fromValue(const ParamValue& p, I& v) { v = static_cast<I>(p.number); }
inline void fromValue(const ParamValue& p, bool& v) { v = p.flag; }
inline void fromValue(const ParamValue& p, std::string& v) { v = p.text; }
inline void fromValue(const ParamValue& p, std::vector<double>& v) { v = p.vec; }
inline void fromValue(const ParamValue& p, Vec2& v) { v = Vec2(p.vec.at(0), p.vec.at(1)); }
inline void fromValue(const ParamValue& p, Pose2& v) {
  v = {p.vec.at(0), p.vec.at(1), p.vec.at(2)};
}
inline void fromValue(const ParamValue& p, std::vector<Vec2>& v) {
  v.clear();
  for (std::size_t i = 0; i + 1 < p.vec.size(); i += 2) v.emplace_back(p.vec[i], p.vec[i + 1]);
}

}  // namespace schema_detail

template <class T>
class Schema {
 public:
  Schema() = default;

  Schema& number(std::string name, Member<T, double> f, std::string unit, Range r,
                 std::string meaning) {
    return add(std::move(name), std::move(f), std::move(unit), r, std::move(meaning));
  }
  Schema& integer(std::string name, Member<T, int> f, Range r, std::string meaning) {
    return add(std::move(name), std::move(f), "", r, std::move(meaning));
  }
  Schema& integer(std::string name, Member<T, long> f, Range r, std::string meaning) {
    return add(std::move(name), std::move(f), "", r, std::move(meaning));
  }
  Schema& integer(std::string name, Member<T, std::uint64_t> f, Range r, std::string meaning) {
    return add(std::move(name), std::move(f), "", r, std::move(meaning));
  }
  Schema& boolean(std::string name, Member<T, bool> f, std::string meaning) {
    return add(std::move(name), std::move(f), "", Range{}, std::move(meaning));
  }
  /// A string from a fixed list; an empty list accepts any text.
  Schema& choice(std::string name, Member<T, std::string> f, std::vector<std::string> choices,
                 std::string meaning) {
    add(std::move(name), std::move(f), "", Range{}, std::move(meaning));
    fields_.back().spec.choices = std::move(choices);
    return *this;
  }
  Schema& vec2(std::string name, Member<T, Vec2> f, std::string unit, Range r,
               std::string meaning) {
    return sized(2, add(std::move(name), std::move(f), std::move(unit), r, std::move(meaning)));
  }
  /// [x, y, theta]; `r` bounds every element.
  Schema& pose(std::string name, Member<T, Pose2> f, std::string unit, Range r,
               std::string meaning) {
    return sized(3, add(std::move(name), std::move(f), std::move(unit), r, std::move(meaning)));
  }
  Schema& vector(std::string name, Member<T, std::vector<double>> f, std::size_t size,
                 std::string unit, Range r, std::string meaning) {
    return sized(size, add(std::move(name), std::move(f), std::move(unit), r, std::move(meaning)));
  }
  /// A list of at least `min_points` [x, y] points; `r` bounds every coordinate.
  Schema& points(std::string name, Member<T, std::vector<Vec2>> f, std::size_t min_points,
                 std::string unit, Range r, std::string meaning) {
    return sized(min_points,
                 add(std::move(name), std::move(f), std::move(unit), r, std::move(meaning)));
  }
  /// Every field of `sub`, bound to the member `outer` (shared parameter groups).
  template <class S>
  Schema& include(S T::*outer, const Schema<S>& sub) {
    // On the heap: GCC 12 misreads a local T's string members as maybe uninitialised here.
    const auto defaults = std::make_unique<const T>();
    for (const auto& f : sub.fields_) {
      Field g;
      g.spec = f.spec;
      g.spec.def = f.get((*defaults).*outer);
      g.get = [outer, get = f.get](const T& t) { return get(t.*outer); };
      g.set = [outer, set = f.set](T& t, const ParamValue& v) { set(t.*outer, v); };
      fields_.push_back(std::move(g));
    }
    return *this;
  }
  /// The last field added has no default: the key must be given.
  Schema& required() {
    fields_.back().spec.required = true;
    return *this;
  }

  /// The type-erased descriptions, in declaration order (the order YAML is read and written).
  std::vector<ParamSpec> specs() const {
    std::vector<ParamSpec> s;
    for (const Field& f : fields_) s.push_back(f.spec);
    return s;
  }
  /// The same with the defaults taken from `base` (e.g. a link inheriting `network`).
  std::vector<ParamSpec> specs(const T& base) const {
    std::vector<ParamSpec> s;
    for (const Field& f : fields_) {
      s.push_back(f.spec);
      s.back().def = f.get(base);
    }
    return s;
  }
  const ParamSpec* spec(const std::string& name) const {
    for (const Field& f : fields_)
      if (f.spec.name == name) return &f.spec;
    return nullptr;
  }

  /// The struct from validated values: fields missing from `params` keep their defaults; then
  /// T::validate(params), when T has one, checks the cross-field rules.
  T from(const ParamSet& params) const {
    T t{};
    for (const Field& f : fields_)
      if (params.has(f.spec.name)) f.set(t, params.value(f.spec.name));
    if constexpr (requires { t.validate(params); }) t.validate(params);
    return t;
  }
  /// The values of `t` as a ParamSet (what a scenario omitting every key would give for T{}).
  ParamSet params(const T& t = T{}) const {
    ParamSet p;
    for (const Field& f : fields_) p.set(f.spec.name, f.get(t));
    return p;
  }

 private:
  template <class>
  friend class Schema;

  struct Field {
    ParamSpec spec;
    std::function<ParamValue(const T&)> get;
    std::function<void(T&, const ParamValue&)> set;
  };

  template <class M>
  Schema& add(std::string name, Member<T, M> f, std::string unit, Range r, std::string meaning) {
    if (!std::isfinite(r.min) || !std::isfinite(r.max) || r.min > r.max)
      throw std::logic_error("parameter '" + name + "' needs a finite range");
    Field field;
    field.spec.name = std::move(name);
    field.spec.unit = std::move(unit);
    field.spec.description = std::move(meaning);
    field.spec.min = r.min;
    field.spec.max = r.max;
    field.spec.min_exclusive = r.min_exclusive;
    field.spec.max_exclusive = r.max_exclusive;
    const T defaults{};
    field.spec.def = schema_detail::toValue(f.get(defaults));
    field.get = [g = f.get](const T& t) { return schema_detail::toValue(g(t)); };
    field.set = [s = f.ref](T& t, const ParamValue& v) { schema_detail::fromValue(v, s(t)); };
    fields_.push_back(std::move(field));
    return *this;
  }
  Schema& sized(std::size_t n, Schema& self) {
    fields_.back().spec.vec_size = n;
    return self;
  }

  std::vector<Field> fields_;
};

/// A named section of parameters, type-erased: what `formsim list <section>` prints.
struct SectionInfo {
  std::string name;         ///< "amcl", "body", "paths.eight" ...
  std::string key;          ///< where it sits in a scenario: "robots.<name>.amcl"
  std::string description;  ///< one line
  std::vector<ParamSpec> params;
};

}  // namespace formsim
