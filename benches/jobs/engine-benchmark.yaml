# The engine benchmark's case (benches/sweep.rs) as a design file, for the job benchmark's
# `sweep` and `check` rows: two continuous 25 m spans, 18 t/m, f1 = 6.77 Hz, 2 % damping,
# modes up to 30 Hz; ten cars of 24.768 m and 690 kN with 8 forces per car; 18 to 600 km/h
# every 1 km/h (583 speeds: the engine benchmark's 20 to 600 km/h, started where SHM-DAF's
# range starts, 97 % of f1 d / 4 with d the 3.096 m force spacing); the Shanghai rule set.
project:
  name: Job benchmark, the engine benchmark's 2 x 25 m maglev guideway beam
bridge:
  spans: [25 m, 25 m]
  mass: 18 t/m
  f1: 6.77 Hz
  damping: 2 %
  modes: {max_frequency: 30 Hz}
train:
  name: High-speed maglev, 10 sections
  cars: 10
  car_length: 24.768 m
  car_load: 690 kN
  forces_per_car: 8
speeds:
  design: 505 km/h
  sweep: {from: 18 km/h, to: 600 km/h, step: 1 km/h}
rules: shanghai-hsm
