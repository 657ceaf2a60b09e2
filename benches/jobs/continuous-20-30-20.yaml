# The three-span continuous beam of the job benchmark (`cargo bench --bench jobs`), kept here
# rather than in examples/ so that the example-wide tests do not pay for it: 20 + 30 + 20 m,
# 15 t/m, f1 = 4 Hz, damping 1 %, prestressed concrete, ballasted track, every HSLM-A train
# (`trains: en-1991-2`), line speed 250 km/h, swept from 144 to 300 km/h every 4 km/h and
# checked with the shipped EN 1991-2 rule set (modes to max(30 Hz, 1.5 f1, f3), speeds refined
# near every resonance speed). Illustrative numbers, not a real bridge.
project:
  name: Job benchmark, 20 + 30 + 20 m continuous prestressed-concrete beam
bridge:
  spans: [20 m, 30 m, 20 m]
  mass: 15 t/m
  f1: 4 Hz
  damping: 1 %
  type: prestressed_concrete
  track: ballasted
trains: en-1991-2
speeds:
  design: 250 km/h
  sweep: {from: 144 km/h, to: 300 km/h, step: 4 km/h}
rules: en-1991-2
