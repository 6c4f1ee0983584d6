# The factory floor and physics stepping.
control_hz: 10.0          # paper 4.2: 10 Hz data rate
substeps: 5               # physics at 50 Hz; SAPIEN tracks the kinematic model to < 1 cm (tests)
floor_half_size: 40.0     # m: an 80 x 80 m hall; a 20 s episode at 1.5 m/s covers 30 m
floor_friction: 0.8       # concrete floor
wall_height: 1.0          # m
wall_thickness: 0.3       # m
obstacles: []             # empty = the default racks and pillars along the walls (repro/sim/world.py)
