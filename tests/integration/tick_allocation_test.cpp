// Once a run has started its tick loop allocates nothing (issue 12): a counting global operator
// new in this test binary counts the allocations of a stretch of ticks of each kind of scenario
// (formation followers and their messages, AMCL with a laser, a laser swarm, a platoon).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <new>
#include <string>

#include "scenario/loader.hpp"
#include "scenario_runs.hpp"
#include "sim/simulation.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// Every form the library may call, so that what one form allocates another frees (the
// standard library's temporary buffers use the nothrow form; ASan checks the pairs).
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return operator new(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void* operator new(std::size_t size, std::align_val_t align) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  const auto a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace formsim {
namespace {

using testing_support::loadShipped;

// Allocations during `ticks` ticks after `warmup` ticks of the scenario.
long allocationsWhileTicking(const ScenarioSpec& spec, int warmup, int ticks) {
  ControllerRegistry registry = builtinControllers();
  Simulation sim(spec, registry);
  for (int i = 0; i < warmup && !sim.done(); ++i) sim.step();
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < ticks && !sim.done(); ++i) sim.step();
  g_counting = false;
  return g_allocations.load();
}

TEST(TickAllocations, TheCounterCounts) {
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<int>(100);
  g_counting = false;
  delete v;
  EXPECT_EQ(g_allocations.load(), 2);
}

TEST(TickAllocations, NoneInFollowerScenarios) {
  for (const char* name : {"eight_single", "eight_distance", "eight_offset"})
    EXPECT_EQ(allocationsWhileTicking(loadShipped(name), 200, 3000), 0) << name;
}

TEST(TickAllocations, NoneWithAmclAndTheLaser) {
  EXPECT_EQ(allocationsWhileTicking(loadShipped("eight_offset_amcl"), 200, 1500), 0);
}

// Recorder::reserve makes room for rate x duration x max_particles particles before the run.
TEST(TickAllocations, NoneWhileKeepingParticleCloudsAndEvents) {
  const ScenarioSpec spec = loadShipped(
      "eight_offset_amcl", {"robots.leader.amcl.record_particles=25",
                            "robots.follower.amcl.record_particles=25", "record.events=true"});
  ASSERT_EQ(spec.robots[0].amcl->record_particles_every, 4u);
  ASSERT_EQ(spec.robots[1].amcl->record_particles_every, 4u);
  EXPECT_EQ(allocationsWhileTicking(spec, 200, 3000), 0);
}

TEST(TickAllocations, NoneInAPlatoonOrAVFormation) {
  EXPECT_EQ(allocationsWhileTicking(loadShipped("platoon_10"), 200, 2000), 0);
  EXPECT_EQ(allocationsWhileTicking(loadShipped("v_formation"), 200, 2000), 0);
}

// Wandering robots reading a 24-beam laser every tick, scans recorded, in a walled box.
TEST(TickAllocations, NoneInALaserSwarmThatRecordsItsScans) {
  std::string text =
      "name: crowd\nduration: 60\nrecord: {every: 1}\nworld:\n  walls:\n"
      "    - points: [[-4, -4], [4, -4], [4, 4], [-4, 4]]\n      closed: true\nrobots:\n";
  for (int i = 0; i < 16; ++i)
    text += "  r" + std::to_string(i) + ":\n    start: [" + std::to_string(-3 + 2 * (i % 4)) +
            ", " + std::to_string(-3 + 2 * (i / 4)) +
            ", 0]\n    localization: odometry\n"
            "    laser: {beams: 24, every: 1, range_max: 4, record: true, noise_sigma: 0.01}\n"
            "    controller: {type: wander}\n";
  const std::string file = ::testing::TempDir() + "/crowd.yaml";
  std::ofstream(file) << text;
  ControllerRegistry registry = builtinControllers();
  const ScenarioSpec spec = loadScenario(file, {}, registry);
  EXPECT_EQ(allocationsWhileTicking(spec, 200, 2000), 0);
}

// Issue 24: the safety filters' announcements, QPs and series.
TEST(TickAllocations, NoneWithSafetyFilters) {
  EXPECT_EQ(allocationsWhileTicking(loadShipped("swap8_barrier"), 200, 2000), 0);
}
}  // namespace
}  // namespace formsim
