# The EN 1991-2 dynamic checks of the shipped `en-1991-2` set that a quick continuous-beam
# example needs, without the set's mode cut-off (the design chooses its modes; the speeds near
# resonance are refined by guideway's default, 1 km/h within ±3 %, j = 1 to 4) and without
# EN-TRAINS (the example runs two HSLM-A trains, not the ten
# that Table 6.4 requires for a continuous beam). EN-PHI reads the envelope along the deck,
# so the report draws it. Same clauses and limits as the shipped set; see rules/en-1991-2.yaml.
id: en-1991-2-continuous-example
title: EN 1991-2 / EN 1990 Annex A2 checks for the continuous-beam example (two HSLM-A trains)
version: "2003.1"
source: EN 1991-2:2003 section 6.4; EN 1990:2002/A1:2005 Annex A2
note: >-
  A reduced set for a quick example: the trains, modes and speeds are the design's own, not the
  ten HSLM-A trains and the mode cut-off max(30 Hz, 1.5 f1, f3) that EN 1991-2:2003 6.4.6.1.1
  and 6.4.6.5(3) ask for. Use the shipped en-1991-2 set for a submission.
not_checked:
  - the trains of EN 1991-2:2003 Table 6.4 (two of ten HSLM-A trains run)
  - the mode cut-off of EN 1991-2:2003 6.4.6.5(3)
  - deck twist
  - end rotations
  - fatigue (EN 1991-2:2003 6.4.6.6)
analysis:
  # EN 1991-2:2003 6.4.6.2(3), as we read it: speeds from 40 m/s up to the maximum design speed.
  lowest_speed: {speed: 40 m/s, clause: "EN 1991-2:2003 6.4.6.2(3), from 40 m/s"}
checks:
  - code: EN-ACC
    title: "Peak deck acceleration for the track form"
    clause: "EN 1990:2002/A1:2005 A2.4.4.2.1(4)P (3.5 m/s² ballasted, 5 m/s² direct fastening); speeds to 1.2 × line speed, EN 1991-2:2003 6.4.6.2(1)"
    kind: max_deck_acceleration_by_track
    speed_factor: 1.2
  - code: EN-DAMP
    title: "Damping used against the code lower bound"
    clause: "EN 1991-2:2003 6.4.6.3.1, Table 6.6"
    kind: max_code_damping
  - code: EN-PHI
    title: "Design load effects: trains (1 + φ'dyn + φ''/2) against Φ3 × α (LM71 \"+\" SW/0)"
    clause: "EN 1991-2:2003 6.4.6.5(3) for bending moment and shear along the deck, with Φ3 of 6.4.5.2(2) equation (6.5) for L_Φ of Table 6.2, φ'' of Annex C, LM71 of 6.3.2 and SW/0 of 6.3.3 (informative: no capacity given)"
    kind: dynamic_factor_envelope
    maintenance: standard
    speed_factor: 1.2
  - code: EN-DEFL
    title: "Vertical deflection under Φ3 × α (LM71, and SW/0 on a continuous beam) against L/600"
    clause: "EN 1990:2002/A1:2005 A2.4.4.2.3(1) (L/600 under LM71 and SW/0 for continuous beams, × Φ and α; EN 1991-2:2003 6.4.5.2, Table 6.2)"
    kind: lm71_deflection_ratio
    limit: 600
    maintenance: standard
