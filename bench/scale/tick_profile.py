#!/usr/bin/python3
# Folds a profile of the tick into its parts (docs/performance.md, "The bare tick"): the share of
# the samples under Simulation::step that each part takes, from `perf script` of a perf record
# made with DWARF call graphs. Usage:
#   perf record --call-graph dwarf,16384 -F 1000 -o tick.data build/release/bench/scale/scale_bench \
#       --benchmark_filter=BM_Wander/robots:100/contacts:1/footbot:0/solver:0 --benchmark_min_time=1
#   perf script -i tick.data | bench/scale/tick_profile.py
import sys, re, collections
rules = [
    ("Box2D: profiling clock (b2Timer, gettimeofday)", ("b2Timer", "gettimeofday")),
    ("Box2D: time of impact (SolveTOI)", ("b2World::SolveTOI",)),
    ("Box2D: narrowphase (ContactManager::Collide)", ("b2ContactManager::Collide",)),
    ("Box2D: broadphase (fixtures sync, new pairs)", ("SynchronizeFixtures", "UpdatePairs", "FindNewContacts", "b2DynamicTree")),
    ("Box2D: islands and contact solver (Solve)", ("b2World::Solve",)),
    ("Box2D: rest of Step", ("b2World::Step",)),
    ("adapter: drive (arc aim, Box2D velocity)", ("PhysicsWorld::drive",)),
    ("adapter: free flight, contacts, poses", ("PhysicsWorld",)),
    ("encoders and odometry", ("WheelEncoders", "Odometry", "integrateWheelStep")),
    ("drive model (wheel targets, limits, twist)", ("trueBodyTwist", "wheelTargets", "limitAcceleration")),
    ("metrics (RunMetrics::add)", ("RunMetrics", "TrackingMetrics", "SeparationMetrics", "FormationMetrics")),
    ("recorder", ("Recorder",)),
    ("record view (tickView)", ("tickView",)),
    ("network", ("Network",)),
    ("controller", ("Controller", "controlStep")),
]
tick = 0; cat = collections.Counter(); block = []
def flush():
    global tick
    fr = []
    for line in block[1:]:
        p = line.strip().split(None, 1)
        if len(p) == 2: fr.append(p[1])
    s = " ".join(fr)
    if "Simulation::step" not in s and "Simulation::State::step" not in s: return
    tick += 1
    # the part nearest the leaf wins for adapter vs Box2D: scan rules in order
    for name, keys in rules:
        if any(k in s for k in keys):
            cat[name] += 1; return
    cat["simulation loop (sense, localize, control, actuate: inlined)"] += 1
for line in sys.stdin:
    if line.strip() == "":
        if block: flush()
        block = []
    else: block.append(line.rstrip("\n"))
if block: flush()
for name, _ in rules + [("simulation loop (sense, localize, control, actuate: inlined)", ())]:
    print(f"{100*cat[name]/max(tick,1):5.1f}\t{name}")
print(f"tick samples\t{tick}")
