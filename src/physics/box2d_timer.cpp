// Box2D's profiling clock, stopped. Box2D 2.4 times every b2World::Step and every island it
// solves with b2Timer (gettimeofday, 6 calls an island): on a 100-robot swarm in contact that
// was ~13 % of the tick (docs/performance.md), for a b2Profile that formsim never reads.
// Box2D 2.4 has no switch for it, but it exports b2Timer and calls it through its PLT, so the
// definitions below, in the program that links Box2D, are the ones its calls bind to (ELF
// symbol interposition; tests/unit/physics/box2d_timer_test.cpp checks it is in effect).
// The clock feeds nothing but b2Profile, so no result can move. Linked into the same object
// as PhysicsWorld through box2dClockStopped(), so a program that uses the world gets it.
#include <box2d/b2_timer.h>

#include "physics/world.hpp"

#if defined(__linux__)
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }
#endif

namespace formsim {

bool box2dClockStopped() {
#if defined(__linux__)
  return true;
#else
  return false;
#endif
}

}  // namespace formsim
