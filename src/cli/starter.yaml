# A starter design for guideway. As written it passes its own check (exit 0): the 25 m + 25 m
# double-span guideway beam of the Shanghai high-speed maglev demonstration line with a
# five-section maglev train of eight forces per section, against the Shanghai rule set. With
# four forces per section (the paper's recommended model) the same beam fails the DAF check
# (1.208 at 237 km/h against 1.2, exit 1): see examples/shanghai-double-span-n4.yaml.
#
# Check it:  guideway check design.yaml        (from a clone: cargo run -- check design.yaml)
# Report it: guideway report design.yaml --out-dir out
# Every field: guideway schema; the README's "The design file" section; examples/.
#
# Sources (Ji et al. 2024, Sensors 24(17), 5527): f1 = 6.77 Hz (sec. 2.2), 690 kN per
# section of 24.768 m (secs. 2.2, 3 and 4.2), damping 2 % (Table 1), design speed 505 km/h
# (sec. 2.2). The beam mass of 18 t/m is an assumed typical value (the paper does not give
# it); with f1 given, EI is derived from it (EI = m (2 l^2 f1 / pi)^2).
project:
  name: Starter design, 25 m double-span guideway beam
bridge:
  spans: [25 m, 25 m]        # one span: simply supported; several: continuous
  mass: 18 t/m               # mass per unit length
  f1: 6.77 Hz                # give f1 or EI (N*m^2), not both: the other is derived
  damping: 2 %
  modes: {max_frequency: 30 Hz}   # or {count: 5}
train:
  name: High-speed maglev, 5 sections
  cars: 5
  car_length: 24.768 m
  car_load: 690 kN           # or car_mass
  forces_per_car: 8          # or distributed; or an explicit `forces:` list of offset/load
speeds:
  design: 505 km/h
  sweep: {from: 10 km/h, to: 600 km/h, step: 5 km/h}
rules: shanghai-hsm          # a rule set shipped in rules/, or a path to a rules file
