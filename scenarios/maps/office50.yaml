# A generated office floor; regenerate with: make_office_map.py --size 50 --seed 1 --name office50
image: office50.pgm
mode: trinary
resolution: 0.05
origin: [-0.55, -0.55, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
