# One Volksbot drives the thesis's Eight (Figure 3.1) with the Giovanni controller, steering on
# wheel odometry with realistic encoder noise and small systematic wheel errors.
name: eight_single
seed: 1
duration: 120          # s; the run ends earlier when the path is done
physics:
  rate: 100            # Hz, one tick = 10 ms
record:
  every: 1             # ticks between recorded samples

world:
  walls:
    - points: [[-6.5, -3.5], [6.5, -3.5], [6.5, 3.5], [-6.5, 3.5]]
      closed: true

robots:
  solo:
    start: [0.0, 0.0, 0.7853981633974483]   # P(0,0), heading to the top-right (45 deg)
    body:
      e_d: 1.002       # UMBmark: right wheel 0.2 % larger than the left
      e_b: 1.01        # true wheel base 1 % wider than nominal
    encoders:
      # Per distance of wheel travel, so physics.rate does not change the drift: the former
      # 1 % of each increment and 0.001 slips per tick at 100 Hz and 0.3 m/s (3 mm a tick).
      noise_density: 0.00055   # m/sqrt(m): 0.01 * sqrt(0.003 m)
      slip_rate: 0.33          # 1/m: 0.001 / 0.003 m, each slip 3 mm (slip_length) long
      slip_fraction: 0.2
    localization: odometry
    path:
      type: eight
      radius: 1.5
      big_curve_angle: 300
      spacing_straight: 0.5
      spacing_curve: 0.15
    controller:
      type: giovanni
      speed: 0.3
      h: 2.0
      beta: 2.5
