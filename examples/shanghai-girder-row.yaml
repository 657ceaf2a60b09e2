# Three Shanghai-type 25 m + 25 m double-span guideway girders in a row, each on its own
# bearings, under the five-section high-speed maglev train from 20 to 505 km/h: the end
# rotations of every girder and the kink between adjacent girder ends at both joints (the
# angle the levitation gap of 8 to 10 mm has to ride over). The girder and the vehicle are
# those of shanghai-double-span-n4.yaml, after Ji et al. (2024), Sensors 24(17), 5527:
#   - f1 = 6.77 Hz (sec. 2.2), damping 2 % (Table 1), 18 t/m assumed (the paper gives no mass);
#   - 690 kN per section, section length 24.768 m, 4 forces per section (secs. 2.2, 4.2, 5);
#   - 505 km/h, the line's design speed (sec. 2.2); the sweep starts below the lowest
#     predicted resonance, f1 d / 4 with d the 6.19 m force spacing (37.7 km/h), as every
#     check's speed range does.
# The girders are butted (no gap at the joints). The rule set's deflection and DAF checks
# read the first girder (every girder is the same); the row results (end rotations, joint
# kinks, the governing joint) are in the JSON (`row`) and the report. No limit is checked on
# the kinks: see rules/README.md.
# Verdict: FAIL, as for the one double-span beam of shanghai-double-span-n4.yaml: the DAF up to
# the design speed is 1.208<!-- n: . checks/SHM-DAF/value 3 --> at
# 237<!-- n: . checks/SHM-DAF/governing/speed_kmh 0 --> km/h (mode 2 meeting the force spacing),
# over the limit of 1.2.
project:
  name: Shanghai demonstration line, three 25 m double-span girders in a row
bridge:
  mass: 18 t/m               # shared by every girder
  f1: 6.77 Hz                # each girder's EI is derived from it
  damping: 2 %
  girders:
    - {spans: [25 m, 25 m], count: 3}   # three equal girders; `gap: 0.1 m` would open the joints
  modes: {max_frequency: 30 Hz}
train:
  name: High-speed maglev, 5 sections
  cars: 5
  car_length: 24.768 m
  car_load: 690 kN
  forces_per_car: 4
speeds:
  design: 505 km/h
  sweep: {from: 20 km/h, to: 505 km/h, step: 5 km/h}
rules: shanghai-hsm
