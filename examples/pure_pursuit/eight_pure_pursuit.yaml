# The Eight driven by the pure_pursuit example plugin. Build the plugin first (see
# CMakeLists.txt beside this file); the path below is relative to this file.
name: eight_pure_pursuit
seed: 1
duration: 120
plugins: [build/pure_pursuit.so]
world:
  walls:
    - points: [[-6.5, -3.5], [6.5, -3.5], [6.5, 3.5], [-6.5, 3.5]]
      closed: true
robots:
  solo:
    start: [0.0, 0.0, 0.7853981633974483]
    localization: truth
    path: {type: eight}
    controller:
      type: pure_pursuit
      speed: 0.3
      lookahead: 0.5
