# A room at 0.25 m a cell: coarser than AMCL's default localized_max_position_std of 0.2 m.
image: coarse_room.pgm
mode: trinary
resolution: 0.25
origin: [-2.5, -2.5, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
