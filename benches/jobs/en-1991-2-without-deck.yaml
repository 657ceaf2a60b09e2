# The shipped en-1991-2 rule set without the two checks that read the envelope along the
# deck (EN-ACC: deck acceleration; EN-PHI: design load effects along the deck), for the job
# benchmark's reference row: the EN check with its deck-reading checks removed. Everything
# else (mode cut-off, resonance refinement, the other checks) as in rules/en-1991-2.yaml.
id: en-1991-2-without-deck
title: EN 1991-2 / EN 1990 Annex A2 dynamic analysis of railway bridges (high-speed)
version: "2003.1"
source: EN 1991-2:2003 section 6.4 and Annex C; EN 1990:2002/A1:2005 Annex A2
note: >-
  Speeds up to 1.2 times the design (maximum line) speed, EN 1991-2:2003 6.4.6.2(1); the
  sweep is refined near the resonance speeds v = f_n d / j of each train's regular spacing,
  and every mode up to max(30 Hz, 1.5 f1, f3) is included, 6.4.6.5(3). The load-effect
  comparison with LM71 of 6.4.6.5(3) is informative (no capacity is given; a project adds
  max_bending_moment / max_shear). Not checked here: deck twist, vertical deflection for
  passenger comfort (no citable values of A2.4.4.3 Figure A2.3), end rotations, and the
  fatigue checks of 6.4.6.6.
not_checked:
  - deck twist
  - vertical deflection for passenger comfort
  - end rotations
  - fatigue (EN 1991-2:2003 6.4.6.6)
  - a capacity for the design moment and shear of 6.4.6.5(3) (informative here)
analysis:
  # EN 1991-2:2003 6.4.6.5(3): modes up to the largest of 30 Hz, 1.5 f1 and f3.
  mode_cutoff: en-1991-2
  # EN 1991-2:2003 6.4.6.2(4) and 6.4.6.5: check at the resonance speeds v = f_n d / j, with
  # lambda_i = d / i, i = 1 to 4 in eq. (6.9) as we read it; speeds at 1 km/h within ±3 % of
  # each predicted resonance speed.
  resonance_refinement: {step: 1 km/h, band: 3 %, harmonics: 4}
  # EN 1991-2:2003 6.4.6.2(3), as we read it: the series of speeds runs from 40 m/s up to the
  # maximum design speed of 6.4.6.2(1); every check's speed range starts here.
  lowest_speed: {speed: 40 m/s, clause: "EN 1991-2:2003 6.4.6.2(3), from 40 m/s"}
checks:
  - code: EN-DAMP
    title: "Damping used against the code lower bound"
    clause: "EN 1991-2:2003 6.4.6.3.1, Table 6.6, with the additional damping of equation (6.13) for L < 30 m (6.4.6.3.1(3))"
    kind: max_code_damping
    with_interaction: true
  - code: EN-F1
    title: "First natural frequency against the limits of Figure 6.10"
    clause: "EN 1991-2:2003 6.4.4, Figure 6.10 (informative here: a dynamic analysis is made)"
    kind: first_frequency_limits
    required: false
  - code: EN-DEFL
    title: "Vertical deflection under Φ3 × α (LM71, and SW/0 on a continuous beam) against L/600"
    clause: "EN 1990:2002/A1:2005 A2.4.4.2.3(1) (L/600 under LM71, and SW/0 for continuous beams, × Φ and α; EN 1991-2:2003 6.4.5.2, Table 6.2)"
    source: "L/600 with the classified loads × Φ as quoted from DS/EN 1990/A1 Annex A2 at http://www.icdas.dk/viewpage.php?page_id=269"
    kind: lm71_deflection_ratio
    limit: 600
    maintenance: standard
  - code: EN-TRAINS
    title: "Trains run against the trains the code requires"
    clause: "EN 1991-2:2003 6.4.6.1.1 and Table 6.4 (HSLM-A1 to A10 for continuous beams and simple spans of 7 m or more, HSLM-B under 7 m; real trains in addition)"
    kind: train_selection
