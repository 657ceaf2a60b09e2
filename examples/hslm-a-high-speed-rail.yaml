# A high-speed rail bridge checked to EN 1991-2 with all ten HSLM-A universal trains.
# Illustrative numbers, not a real bridge: a 20 m simply supported prestressed-concrete span
# carrying ballasted track, with values typical of such decks rather than taken from a design:
#   - mass 15 t/m (deck, ballast and track; EN 1991-2:2003 6.4.6.3.2 asks for lower and upper
#     estimates of the mass, one value is used here);
#   - f1 = 5 Hz, inside the Figure 6.10 limits for L = 20 m (4.0 Hz to 10.1 Hz);
#   - damping 1.0 %, the EN 1991-2:2003 Table 6.6 lower bound for prestressed concrete at
#     L >= 20 m (the Δζ of equation 6.13 is allowed on top; not used, to be conservative);
#   - line speed 300 km/h; the rule set looks at speeds up to 1.2 × 300 = 360 km/h.
# The 10 km/h sweep step is refined by the rule set (1 km/h within ±3 %) near the resonance
# speeds v = f_n D / j of the coach lengths D = 18 m to 27 m, and modes up to
# max(30 Hz, 1.5 f1, f3) = 45 Hz are used.
# This deck FAILS the acceleration check, as such a light, soft 20 m span
# would: HSLM-A3 (D = 20 m) is in first resonance at f1 D = 100 m/s = 360 km/h, inside the
# range, and HSLM-A1/A2 at 324 and 342 km/h. Figure 6.10 alone would have allowed the static
# method (for v <= 200 km/h), which is why EN 1991-2 asks for the dynamic analysis above it.
# Result (HSLM-A1..A10 of 6.4.6.1.1 with the end coaches placed as in Figure 6.12, 397.525 m
# first to last axle for A3): peak deck acceleration 35.48<!-- n: . checks/EN-ACC/value 2 -->
# m/s² (HSLM-A3 at 359.8<!-- n: . checks/EN-ACC/governing/speed_kmh 1 --> km/h) against
# 3.5 m/s²; the informative load-effect comparison of 6.4.6.5(3) finds the trains' dynamic
# moment 3.086<!-- n: . checks/EN-PHI/value 3 --> times that of Φ3 × LM71.
project:
  name: High-speed rail bridge, 20 m simply supported prestressed-concrete span
bridge:
  spans: [20 m]
  mass: 15 t/m
  f1: 5 Hz
  damping: 1.0 %
  type: prestressed_concrete
  track: ballasted
trains: en-1991-2      # the trains EN 1991-2 Table 6.4 requires here: HSLM-A1 to A10
speeds:
  design: 300 km/h
  sweep: {from: 100 km/h, to: 360 km/h, step: 10 km/h}
rules: en-1991-2
