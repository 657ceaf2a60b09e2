# The 25 m + 25 m double-span guideway beam of the Shanghai high-speed maglev demonstration
# line with a five-section high-speed maglev train, after Ji et al. (2024), Sensors 24(17), 5527:
#   - f1 = 6.77 Hz: the ANSYS value of the line's design documents (sec. 2.2);
#   - 690 kN per section, section length 24.768 m (secs. 2.2, 3 and 4.2);
#   - damping 2 % (Table 1);
#   - design speed 505 km/h (sec. 2.2);
#   - N = 8 concentrated force(s) per section (sec. 4.1 compares N = 1 ... 8).
# The beam mass of 18 t/m is an assumed typical value for this guideway girder (the paper does
# not give it); with f1 given, EI is derived from it (EI = m (2 l^2 f1 / pi)^2).
project:
  name: Shanghai demonstration line, 25 m double-span guideway beam, N = 8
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
  forces_per_car: 8
speeds:
  design: 505 km/h
  sweep: {from: 10 km/h, to: 600 km/h, step: 5 km/h}
rules: shanghai-hsm          # a rule set shipped in rules/, or a path to a rules file
