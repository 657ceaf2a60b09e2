# A two-span continuous railway bridge, 2 × 20 m, under two HSLM-A trains: the example of the
# envelope along the deck (`guideway envelope`, and the report's figures along x).
# Illustrative numbers, not a real bridge: mass 15 t/m, f1 = 5 Hz, damping 1.0 % (the
# EN 1991-2:2003 Table 6.6 lower bound for prestressed concrete at L >= 20 m), ballasted track,
# line speed 250 km/h, speeds to 1.2 × 250 = 300 km/h, three modes (5 Hz, 7.81 Hz, 20 Hz: on
# two equal continuous spans mode 1 is antisymmetric, each span a simple span's half sine, and
# mode 2 symmetric, each span clamped at the inner support, with its crest about 0.42 l from
# the abutment).
# What the envelope shows:
#   - the hogging moment over the inner support (x = 20 m) is the smallest moment along the
#     deck, -3881<!-- n: . analysis/deck/quantities/2/smallest_min/min_kn_m 0 --> kN·m dynamic
#     (-1968<!-- n: . analysis/deck/quantities/2/points/20/crawl_min_kn_m 0 --> kN·m at a crawl);
#   - the largest deck acceleration, -4.74<!-- n: . analysis/deck/quantities/1/smallest_min/min_m_s2 2 -->
#     m/s² (HSLM-A4 at 295.4<!-- n: . analysis/deck/quantities/1/governing/peak_speed_kmh 1 --> km/h),
#     is at x = 32 m, 2 m from the mid-span of span 2: it is the second resonance j = 2 of
#     mode 2, v = f2 D / 2 = 7.81 Hz × 21 m / 2 = 82 m/s = 295 km/h; mode 1's first resonance,
#     f1 D = 378 km/h, lies above the speeds run, and its second, f1 D / 2 = 162 km/h for
#     HSLM-A1 (D = 18 m), gives the largest deflection. EN-ACC reads the same
#     4.74<!-- n: . checks/EN-ACC/value 2 --> m/s² and fails.
# The rules file beside this one (rules/en-1991-2-continuous.yaml) is a reduced EN set that
# keeps the example quick (two trains, three modes, guideway's default refinement near the
# resonance speeds); the shipped `en-1991-2` set asks for all ten HSLM-A trains and modes up to
# 30 Hz.
project:
  name: Two-span continuous railway bridge, 2 × 20 m, two HSLM-A trains
bridge:
  spans: [20 m, 20 m]
  mass: 15 t/m
  f1: 5 Hz
  damping: 1.0 %
  type: prestressed_concrete
  track: ballasted
  modes: {count: 3}
trains: [hslm-a1, hslm-a4]
speeds:
  design: 250 km/h
  sweep: {from: 144 km/h, to: 300 km/h, step: 10 km/h}
rules: rules/en-1991-2-continuous.yaml
