#include "physics/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "spatial/point_grid.hpp"
#include "spatial/uniform_grid.hpp"

namespace formsim {

namespace {
// Fixture user data: robot index + 1, 0 for static geometry.
constexpr std::uintptr_t kStaticTag = 0;
constexpr std::uint16_t kRobotCategory = 0x0002;
constexpr std::uint16_t kStaticCategory = 0x0001;
// With robot-robot collisions off, a sensor fixture per robot still reports overlaps, so they
// are counted like contacts (never ignored) without pushing the bodies apart.
constexpr std::uint16_t kOverlapCategory = 0x0004;

// Box2D 2.4 fills its table of contact kinds (b2Contact::s_registers) lazily, at the first
// contact any world creates, behind a plain bool: two sweep workers meeting their first contact
// at once would both write the table while the other reads it. So the first PhysicsWorld makes
// one contact in a throwaway world, under std::call_once, before any world of formsim steps.
void prepareBox2dContactTables() {
  static std::once_flag once;
  std::call_once(once, [] {
    // The reference that links box2d_timer.cpp's stopped clock into every program with a world.
    static_cast<void>(box2dClockStopped());
    b2World scratch(b2Vec2(0.0f, 0.0f));
    b2CircleShape disc;
    disc.m_radius = 1.0f;
    b2BodyDef def;
    def.type = b2_dynamicBody;
    scratch.CreateBody(&def)->CreateFixture(&disc, 1.0f);
    scratch.CreateBody(&def)->CreateFixture(&disc, 1.0f);  // on the first: they overlap
    scratch.Step(0.01f, 1, 1);
  });
}
}  // namespace

// Buffers contacts during the step; they are handled after it, as Box2D advises (bodies must
// not be changed inside callbacks).
class ContactBuffer : public b2ContactListener {
 public:
  struct Pair {
    int a, b;  // robot index or -1
  };
  std::vector<Pair> begun;
  std::vector<int> touching;

  static int robotOf(b2Fixture* f) { return static_cast<int>(f->GetUserData().pointer) - 1; }
  void BeginContact(b2Contact* c) override {
    const int a = robotOf(c->GetFixtureA()), b = robotOf(c->GetFixtureB());
    begun.push_back({a, b});
    if (a >= 0) ++touching[a];
    if (b >= 0) ++touching[b];
  }
  void EndContact(b2Contact* c) override {
    const int a = robotOf(c->GetFixtureA()), b = robotOf(c->GetFixtureB());
    if (a >= 0) --touching[a];
    if (b >= 0) --touching[b];
  }
};

struct PhysicsWorld::Impl {
  explicit Impl(double step) : world(b2Vec2(0.0f, 0.0f)), dt(step) {
    prepareBox2dContactTables();  // before this world can make a contact
    world.SetContactListener(&contacts);
    const b2BodyDef ground_def;
    ground = world.CreateBody(&ground_def);
  }
  b2World world;
  double dt;
  b2Body* ground = nullptr;
  std::vector<b2Body*> robots;
  // Per robot the double-precision pose (theta unwrapped, like Box2D's angle) and the arc's end
  // the next step aims at. Box2D keeps float positions: at a few metres one float step rounds
  // by ~1e-7 m, which over 50,000 ticks (800 Hz, 60 s) could add up to millimetres. So the
  // velocity is aimed from Box2D's float pose at the double target, and a step without
  // contacts adopts the target; a step with contacts takes Box2D's pose, the collision's truth.
  std::vector<Pose2> exact, target;
  std::vector<bool> driven;
  std::vector<bool> hit;  // scratch of step(): a contact began this step (sized with robots)
  ContactBuffer contacts;
  bool robot_collisions = true;
  bool step_every_body = false;
  // Box2D's recommended solver iterations for a stable, repeatable step (setSolver).
  int velocity_iterations = 8, position_iterations = 3;
  bool continuous = true;

  // Free flight (see step()). Per robot: the radius of a circle about its centre that holds
  // its fixtures with Box2D's skin; whether Box2D's centre of mass is its origin exactly, which
  // makes Box2D's integration of a free body reproducible here; and this step's scratch.
  std::vector<float> reach;
  std::vector<bool> centred;
  std::vector<bool> in_box2d;
  std::vector<b2Vec2> next_position;
  std::vector<float> next_angle;
  std::vector<b2Vec2> held_v;
  std::vector<float> held_w;

  // The prefilter of decideFree's queries. A static fixture's tree box is its AABB widened by
  // b2_aabbExtension (the ground never moves). A robot's tree box holds its current AABB, which
  // holds its centre, and was made as the AABB swept over one step (at most 2 reach + d wide),
  // widened by b2_aabbExtension and by b2_aabbMultiplier (4) times that step's displacement d:
  // so it lies within 2 reach + 2 extension + 5 d_max of the centre, d_max the largest step
  // any robot has made.
  bool query_prefilter = true;
  std::vector<b2AABB> static_boxes;
  UniformGrid static_grid;
  std::vector<std::uint32_t> static_first, static_items;  // cell c: items [first[c], first[c+1])
  bool statics_indexed = false;
  std::vector<Vec2> centres, last_centres;
  PointGrid robot_grid;
  bool robot_grid_built = false;  // this step
  std::size_t grid_room = 0;      // robots robot_grid has room for
  float moved_max = 0.0f, reach_max = 0.0f;
  // Each robot's clearance at its last full check: the least Chebyshev distance from its
  // centre to another robot's centre less that robot's 2 reach, and to a static tree box (each
  // capped at what the check searched), with `travel` and `moves_by_hand` then. No robot moves
  // by more than the travel since, so the clearances shrink by at most twice and once that.
  struct Clearance {
    double robots = 0.0, statics = 0.0, travel = 0.0;
    std::uint64_t moves_by_hand = ~std::uint64_t{0};
  };
  std::vector<Clearance> clearance;
  double travel = 0.0;  // the sum over steps of the largest step any robot made
  std::uint64_t moves_by_hand = 0;

  void indexStatics();
  // False when no fixture's tree box can overlap `box`, robot `self`'s query box.
  bool queryMayFind(std::size_t self, const b2AABB& box);
  bool decideFree(Stats& stats);
  void stepBox2d(Stats& stats);

  b2FixtureDef staticFixture(const b2Shape* shape) const {
    b2FixtureDef fd;
    fd.shape = shape;
    fd.friction = 0.5f;
    fd.filter.categoryBits = kStaticCategory;
    fd.filter.maskBits = kRobotCategory;
    fd.userData.pointer = kStaticTag;
    return fd;
  }
};

PhysicsWorld::PhysicsWorld(double dt) : impl_(std::make_unique<Impl>(dt)) {}
PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::addBox(const Vec2& center, const Vec2& size, double angle) {
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * size.x()), static_cast<float>(0.5 * size.y()),
               b2Vec2(static_cast<float>(center.x()), static_cast<float>(center.y())),
               static_cast<float>(angle));
  const b2FixtureDef fd = impl_->staticFixture(&box);
  impl_->ground->CreateFixture(&fd);
  impl_->statics_indexed = false;
}

void PhysicsWorld::addBoxes(const std::vector<std::pair<Vec2, Vec2>>& boxes) {
  for (const auto& [center, size] : boxes) addBox(center, size, 0.0);
}

void PhysicsWorld::addWall(const std::vector<Vec2>& points, bool closed) {
  std::vector<b2Vec2> v;
  for (const Vec2& p : points) v.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  for (std::size_t i = 0; i + 1 < v.size() + (closed ? 1 : 0); ++i) {
    // Separate two-sided edges: a chain's one-sided ghost edges would let robots pass from
    // the back side.
    b2EdgeShape edge;
    edge.SetTwoSided(v[i], v[(i + 1) % v.size()]);
    const b2FixtureDef fd = impl_->staticFixture(&edge);
    impl_->ground->CreateFixture(&fd);
  }
  impl_->statics_indexed = false;
}

int PhysicsWorld::addRobot(const Pose2& start, double length, double width, double mass) {
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position.Set(static_cast<float>(start.x), static_cast<float>(start.y));
  bd.angle = static_cast<float>(start.theta);
  bd.allowSleep = false;
  bd.bullet = impl_->continuous;  // robots must not tunnel through each other
  b2Body* body = impl_->world.CreateBody(&bd);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * length), static_cast<float>(0.5 * width));
  b2FixtureDef fd;
  fd.shape = &box;
  fd.density = static_cast<float>(mass / (length * width));
  fd.friction = 0.3f;
  fd.filter.categoryBits = kRobotCategory;
  fd.filter.maskBits = kStaticCategory | (impl_->robot_collisions ? kRobotCategory : 0);
  fd.userData.pointer = impl_->robots.size() + 1;
  body->CreateFixture(&fd);
  if (!impl_->robot_collisions) {
    b2FixtureDef sensor = fd;
    sensor.isSensor = true;
    sensor.density = 0.0f;
    sensor.filter.categoryBits = kOverlapCategory;
    sensor.filter.maskBits = kOverlapCategory;
    body->CreateFixture(&sensor);
  }
  impl_->robots.push_back(body);
  impl_->reach.push_back(
      static_cast<float>(0.5 * std::hypot(length, width) + 2.0 * b2_polygonRadius));
  impl_->reach_max = std::max(impl_->reach_max, impl_->reach.back());
  impl_->centres.emplace_back(start.x, start.y);
  impl_->clearance.emplace_back();
  ++impl_->moves_by_hand;  // a new robot: every clearance is to be checked again
  impl_->last_centres.emplace_back(body->GetPosition().x, body->GetPosition().y);
  if (impl_->robots.size() > impl_->grid_room) {  // room that grows geometrically
    impl_->grid_room = 2 * impl_->robots.size();
    impl_->robot_grid.reserve(impl_->grid_room);
  }
  impl_->centred.push_back(body->GetLocalCenter() == b2Vec2(0.0f, 0.0f));
  impl_->in_box2d.push_back(true);
  impl_->next_position.emplace_back(0.0f, 0.0f);
  impl_->next_angle.push_back(0.0f);
  impl_->held_v.emplace_back(0.0f, 0.0f);
  impl_->held_w.push_back(0.0f);
  impl_->exact.push_back(start);
  impl_->target.push_back(start);
  impl_->driven.push_back(false);
  impl_->contacts.touching.push_back(0);
  return static_cast<int>(impl_->robots.size()) - 1;
}

void PhysicsWorld::setSolver(int velocity_iterations, int position_iterations, bool continuous) {
  if (!impl_->robots.empty())
    throw std::logic_error("setSolver must be called before robots are added");
  if (velocity_iterations < 1 || position_iterations < 1)
    throw std::invalid_argument("Box2D's solver needs at least one iteration of each kind");
  impl_->velocity_iterations = velocity_iterations;
  impl_->position_iterations = position_iterations;
  impl_->continuous = continuous;
  impl_->world.SetContinuousPhysics(continuous);
}

void PhysicsWorld::setRobotCollisions(bool enabled) {
  if (!impl_->robots.empty())
    throw std::logic_error("setRobotCollisions must be called before robots are added");
  impl_->robot_collisions = enabled;
}

namespace {
// sin(x)/x, with its series near 0 where the quotient loses digits.
double sinc(double x) {
  if (std::abs(x) < 1e-4) return 1.0 - x * x / 6.0;
  return std::sin(x) / x;
}
}  // namespace

void PhysicsWorld::drive(int robot, const Twist& body) {
  Impl& m = *impl_;
  b2Body* b = m.robots[robot];
  const Pose2& p = m.exact[robot];
  const double half = 0.5 * body.omega * m.dt;
  const double chord = body.v * m.dt * sinc(half);
  const double mid = p.theta + half;
  Pose2& t = m.target[robot];
  t = {p.x + chord * std::cos(mid), p.y + chord * std::sin(mid), p.theta + 2.0 * half};
  m.driven[robot] = true;
  // The velocity that carries Box2D's float pose to the target in one step: the chord velocity
  // at the midpoint heading, corrected by the float rounding of the last step.
  const b2Vec2 at = b->GetPosition();
  b->SetLinearVelocity(
      b2Vec2(static_cast<float>((t.x - at.x) / m.dt), static_cast<float>((t.y - at.y) / m.dt)));
  b->SetAngularVelocity(static_cast<float>((t.theta - b->GetAngle()) / m.dt));
}

// Finds the robots Box2D must step this tick: those with a contact (touching or not), those
// whose motion Box2D would clamp, and every pair whose swept discs, widened by a margin, reach
// another body's fixture in Box2D's broadphase. The margin covers the other body's own motion
// this step (at most `farthest`), so a pair that could touch is always found by both queries.
bool PhysicsWorld::Impl::decideFree(Stats& stats) {
  const float h = static_cast<float>(dt);
  float farthest = 0.0f;
  bool any_free = false;
  double step_max = 0.0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    b2Body* b = robots[i];
    centres[i] = {b->GetPosition().x, b->GetPosition().y};
    const double moved = (centres[i] - last_centres[i]).norm();
    step_max = std::max(step_max, moved);
    moved_max = std::max(moved_max, static_cast<float>(moved));
    last_centres[i] = centres[i];
    const b2Vec2 v = b->GetLinearVelocity();
    const float w = b->GetAngularVelocity();
    // Box2D's position integration for a body without contacts, force, gravity or damping
    // (b2Island::Solve): the same float operations in the same order, so the state below is
    // the one Box2D's step would leave.
    const b2Vec2 translation = h * v;
    const float rotation = h * w;
    const bool clamped = b2Dot(translation, translation) > b2_maxTranslationSquared ||
                         rotation * rotation > b2_maxRotationSquared;
    next_position[i] = b->GetPosition() + translation;
    next_angle[i] = b->GetAngle() + rotation;
    in_box2d[i] =
        step_every_body || !driven[i] || !centred[i] || clamped || b->GetContactList() != nullptr;
    any_free = any_free || !in_box2d[i];
    farthest = std::max(farthest, translation.Length() + std::abs(rotation) * reach[i]);
  }
  travel += step_max;
  if (!any_free) return false;

  struct Query : b2QueryCallback {
    const b2Body* self = nullptr;
    bool found = false;
    std::vector<bool>* in_box2d = nullptr;
    bool ReportFixture(b2Fixture* f) override {
      const b2Body* other = f->GetBody();
      if (other == self) return true;
      found = true;
      const int robot = ContactBuffer::robotOf(f);
      if (robot >= 0) (*in_box2d)[static_cast<std::size_t>(robot)] = true;
      return true;  // every robot it reaches is handed to Box2D too
    }
  } query;
  query.in_box2d = &in_box2d;
  const float margin = 2.0f * farthest + 2.0f * b2_linearSlop;
  if (query_prefilter && !statics_indexed) indexStatics();
  robot_grid_built = false;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    // A robot Box2D steps anyway need not look: every free robot it could reach finds it.
    if (in_box2d[i]) continue;
    const b2Vec2 a = robots[i]->GetPosition(), z = next_position[i];
    const float r = reach[i] + margin;
    b2AABB box;
    box.lowerBound = b2Vec2(std::min(a.x, z.x) - r, std::min(a.y, z.y) - r);
    box.upperBound = b2Vec2(std::max(a.x, z.x) + r, std::max(a.y, z.y) + r);
    if (query_prefilter && !queryMayFind(i, box)) {
      ++stats.queries_skipped;
      continue;
    }
    ++stats.broadphase_queries;
    query.self = robots[i];
    query.found = false;
    world.QueryAABB(&query, box);
    if (query.found) in_box2d[i] = true;
  }
  for (std::size_t i = 0; i < robots.size(); ++i)
    if (!in_box2d[i]) return true;
  return false;
}

void PhysicsWorld::Impl::indexStatics() {
  static_boxes.clear();
  const b2Vec2 r(b2_aabbExtension, b2_aabbExtension), slack(1e-4f, 1e-4f);
  for (const b2Fixture* f = ground->GetFixtureList(); f != nullptr; f = f->GetNext()) {
    for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) {
      const b2AABB& a = f->GetAABB(c);
      b2AABB tree;
      tree.lowerBound = a.lowerBound - r - slack;
      tree.upperBound = a.upperBound + r + slack;
      static_boxes.push_back(tree);
    }
  }
  statics_indexed = true;
  ++moves_by_hand;  // new static geometry: every clearance is to be checked again
  static_first.assign(2, 0);
  static_items.clear();
  if (static_boxes.empty()) return;
  b2AABB all = static_boxes.front();
  for (const b2AABB& b : static_boxes) all.Combine(b);
  // At most 128 x 128 cells, at least 1 m: a wall spans few of them.
  const double extent =
      std::max(all.upperBound.x - all.lowerBound.x, all.upperBound.y - all.lowerBound.y);
  static_grid = UniformGrid::over(all.lowerBound.x, all.lowerBound.y, all.upperBound.x,
                                  all.upperBound.y, std::max(1.0, extent / 128.0));
  // Two passes over the cells each box overlaps: count, then fill.
  const auto cells = [&](const b2AABB& b, auto&& visit) {
    for (std::int64_t j = static_grid.cellY(b.lowerBound.y); j <= static_grid.cellY(b.upperBound.y);
         ++j)
      for (std::int64_t i = static_grid.cellX(b.lowerBound.x);
           i <= static_grid.cellX(b.upperBound.x); ++i)
        visit(static_grid.index(i, j));
  };
  static_first.assign(static_grid.cells() + 1, 0);
  for (const b2AABB& b : static_boxes) cells(b, [&](std::size_t c) { ++static_first[c + 1]; });
  for (std::size_t c = 1; c < static_first.size(); ++c) static_first[c] += static_first[c - 1];
  static_items.resize(static_first.back());
  std::vector<std::uint32_t> cursor(static_first.begin(), static_first.end() - 1);
  for (std::size_t k = 0; k < static_boxes.size(); ++k)
    cells(static_boxes[k],
          [&](std::size_t c) { static_items[cursor[c]++] = static_cast<std::uint32_t>(k); });
}

bool PhysicsWorld::Impl::queryMayFind(std::size_t self, const b2AABB& box) {
  // The box lies within `ext` (Chebyshev) of the robot's centre a. Another robot's tree box
  // lies within 2 reach + `grown` of its centre (see the members), with 1 mm for the float
  // rounding of the boxes; a static one is where it is.
  const Vec2 a = centres[self];
  const double ext = std::max({a.x() - box.lowerBound.x, box.upperBound.x - a.x(),
                               a.y() - box.lowerBound.y, box.upperBound.y - a.y()});
  const double grown = 2.0 * b2_aabbExtension + 5.0 * moved_max + 1e-3;
  Clearance& c = clearance[self];
  if (c.moves_by_hand == moves_by_hand) {
    const double since = travel - c.travel;
    if (c.robots - 2.0 * since > ext + grown && c.statics - since > ext) return false;
  }
  // A full check, out to `skin` beyond what this step needs, so that it lasts.
  constexpr double kSkin = 0.5;
  c = {ext + grown + kSkin,
       static_boxes.empty() ? std::numeric_limits<double>::infinity() : ext + kSkin, travel,
       moves_by_hand};
  if (!static_boxes.empty()) {
    const double r = ext + kSkin;
    for (std::int64_t j = static_grid.cellY(a.y() - r); j <= static_grid.cellY(a.y() + r); ++j)
      for (std::int64_t i = static_grid.cellX(a.x() - r); i <= static_grid.cellX(a.x() + r); ++i) {
        const std::size_t cell = static_grid.index(i, j);
        for (std::uint32_t k = static_first[cell]; k < static_first[cell + 1]; ++k) {
          const b2AABB& b = static_boxes[static_items[k]];
          const double dx = std::max({b.lowerBound.x - a.x(), 0.0, a.x() - b.upperBound.x});
          const double dy = std::max({b.lowerBound.y - a.y(), 0.0, a.y() - b.upperBound.y});
          c.statics = std::min(c.statics, std::max(dx, dy));
        }
      }
  }
  if (!robot_grid_built) {
    robot_grid.build(centres);
    robot_grid_built = true;
  }
  // Every robot within Chebyshev distance `cheb` of a is within sqrt(2) cheb of it.
  const double cheb = ext + grown + 2.0 * reach_max + kSkin;
  robot_grid.forEachWithin(a, std::sqrt(2.0) * cheb, [&](std::size_t j) {
    if (j == self) return;
    const double d = std::max(std::abs(centres[j].x() - a.x()), std::abs(centres[j].y() - a.y()));
    c.robots = std::min(c.robots, d - 2.0 * reach[j]);
  });
  return c.robots <= ext + grown || c.statics <= ext;
}

// Steps Box2D for the robots decideFree() handed to it; the others sleep through the step
// (Box2D leaves a sleeping body alone) and are then put where Box2D would have put them, with
// the velocity they had.
void PhysicsWorld::Impl::stepBox2d(Stats& stats) {
  const bool any_free = decideFree(stats);
  bool any_stepped = false;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    b2Body* b = robots[i];
    if (in_box2d[i]) {
      any_stepped = true;
      ++stats.robot_steps_in_box2d;
      if (!b->IsAwake()) b->SetAwake(true);  // Box2D collides awake bodies only
    } else {
      ++stats.robot_steps_free;
      held_v[i] = b->GetLinearVelocity();
      held_w[i] = b->GetAngularVelocity();
      b->SetAwake(false);
    }
  }
  if (any_stepped) {
    ++stats.box2d_steps;
    world.Step(static_cast<float>(dt), velocity_iterations, position_iterations);
  }
  if (!any_free) return;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (in_box2d[i]) continue;
    b2Body* b = robots[i];
    b->SetTransform(next_position[i], next_angle[i]);
    b->SetLinearVelocity(held_v[i]);
    b->SetAngularVelocity(held_w[i]);
  }
}

void PhysicsWorld::step() {
  Impl& m = *impl_;
  m.contacts.begun.clear();
  m.stepBox2d(stats_);
  begun_.clear();
  std::vector<bool>& hit = m.hit;
  hit.assign(m.robots.size(), false);  // no allocation: as many robots as at the last step
  for (const auto& p : m.contacts.begun) {
    if (p.a >= 0) begun_.push_back({p.a, p.b});
    if (p.b >= 0) begun_.push_back({p.b, p.a});
    if (p.a >= 0) hit[static_cast<std::size_t>(p.a)] = true;
    if (p.b >= 0) hit[static_cast<std::size_t>(p.b)] = true;
  }
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    // Without a contact nothing but the set velocity moved the body, so it is on the arc.
    const bool free = m.driven[i] && !hit[i] && m.contacts.touching[i] == 0;
    if (free) {
      m.exact[i] = m.target[i];
    } else {
      const b2Body* b = m.robots[i];
      m.exact[i] = {b->GetPosition().x, b->GetPosition().y, b->GetAngle()};
    }
    m.driven[i] = false;
  }
}

Pose2 PhysicsWorld::pose(int robot) const {
  const Pose2& p = impl_->exact[robot];
  return {p.x, p.y, wrapAngle(p.theta)};
}

void PhysicsWorld::setPose(int robot, const Pose2& p) {
  impl_->robots[robot]->SetTransform(b2Vec2(static_cast<float>(p.x), static_cast<float>(p.y)),
                                     static_cast<float>(p.theta));
  impl_->exact[robot] = p;
  // A move by hand is no step: Box2D makes the robot's tree box afresh, without displacement.
  // Every clearance is to be checked again.
  ++impl_->moves_by_hand;
  impl_->last_centres[static_cast<std::size_t>(robot)] = {impl_->robots[robot]->GetPosition().x,
                                                          impl_->robots[robot]->GetPosition().y};
}

void PhysicsWorld::setStepEveryBody(bool every) { impl_->step_every_body = every; }
void PhysicsWorld::setQueryPrefilter(bool on) { impl_->query_prefilter = on; }

int PhysicsWorld::touching(int robot) const { return impl_->contacts.touching[robot]; }
int PhysicsWorld::robotCount() const { return static_cast<int>(impl_->robots.size()); }

}  // namespace formsim
