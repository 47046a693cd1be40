# The lab room of the Eight scenarios; regenerate with make_lab_map.py.
image: lab.pgm
mode: trinary
resolution: 0.05
origin: [-7.0, -4.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
