// guideway PDF report. All report data arrives as JSON in sys.inputs.data and the figures as
// SVG bytes in sys.inputs.figures; nothing from the design file is ever part of this markup,
// so user text prints as text. The date is in the data: do not use datetime.today().

#let data = json(bytes(sys.inputs.data))
#let figs = sys.inputs.figures
#let c = data.cover
#let passed = c.status == "PASS"
#let ink = rgb("#1d2433")
#let muted = rgb("#5b6475")
#let rule = luma(205)
#let soft = rgb("#f1f3f7")
#let pass-color = rgb("#176b32")
#let fail-color = rgb("#b42318")
#let bar-color = rgb("#2f6db5")
#let verdict-color = if passed { pass-color } else { fail-color }

#set document(title: c.project, author: "guideway " + c.guideway_version)
#set text(font: ("DejaVu Sans", "Libertinus Serif"), size: 8.5pt, fill: ink, lang: "en", hyphenate: false)
#set par(justify: false, leading: 0.5em, spacing: 0.9em)
#set page(
  paper: "a4",
  margin: (x: 16mm, top: 21mm, bottom: 17mm),
  header: context {
    set text(7.5pt, fill: muted)
    grid(
      columns: (1fr, auto),
      gutter: 6mm,
      align(left)[#c.project#if data.at("document_id", default: "") != "" [ · #data.document_id]],
      align(right)[guideway report · #text(fill: verdict-color, weight: "bold", c.status) · #c.date],
    )
    v(-0.3em)
    line(length: 100%, stroke: 0.4pt + rule)
  },
  footer: context {
    set text(7.5pt, fill: muted)
    line(length: 100%, stroke: 0.4pt + rule)
    v(-0.3em)
    grid(
      columns: (1fr, auto),
      [guideway #c.guideway_version · rule set #c.rules_id v#c.rules_version],
      counter(page).display("1 / 1", both: true),
    )
  },
)

#show heading.where(level: 1): it => block(above: 1.4em, below: 0.7em, width: 100%, {
  set text(11.5pt, weight: "bold")
  it.body
  v(-0.55em)
  line(length: 100%, stroke: 0.9pt + ink)
})
#show heading.where(level: 2): it => block(above: 1.1em, below: 0.5em, text(9.5pt, weight: "bold", it.body))

#set table(
  stroke: (x, y) => if y == 0 { (bottom: 0.7pt + ink) } else { (bottom: 0.3pt + rule) },
  fill: (x, y) => if y == 0 { soft },
  inset: (x: 4pt, y: 3.2pt),
)
// Header rows are bold; tables without a header (method, provenance) are not.
#show table.header: set text(weight: "bold")

#let status-text(s) = text(weight: "bold", fill: if s == "PASS" { pass-color } else if s == "INFO" { muted } else { fail-color }, s)
#let bar(r) = box(width: 1.5cm, height: 0.62em, stroke: 0.4pt + luma(120), baseline: 0.05em,
  if r.bar > 0 {
    box(width: r.bar * 100%, height: 100%, fill: if r.over { fail-color } else { bar-color })
  })
#let fig(key, caption) = figure(
  image(figs.at(key), format: "svg", width: 100%),
  caption: text(7.8pt, fill: muted, caption),
  kind: image,
  supplement: [Figure],
  gap: 0.5em,
)
#show figure.caption: set align(left)

// ---------------------------------------------------------------- cover
#text(8pt, fill: muted, tracking: 0.05em)[GUIDEWAY DYNAMIC CHECK REPORT]
#v(0.1em)
#block(text(15pt, weight: "bold", c.project))
#v(0.4em)
#block(width: 100%, inset: (x: 10pt, y: 8pt), radius: 3pt, stroke: 2pt + verdict-color,
  fill: if passed { rgb("#eaf6ee") } else { rgb("#fdeceb") },
  grid(columns: (auto, 1fr), gutter: 12pt, align: horizon,
    text(22pt, weight: "bold", fill: verdict-color, tracking: 0.06em, c.status),
    text(10pt)[#data.n_pass of #data.n_counted checks pass#if data.n_fail > 0 [, #data.n_fail fail]#if data.n_info > 0 [; #data.n_info informative, not counted]#if c.at("governing_train", default: none) != none [ · governing train: #c.governing_train] · rule set #c.rules_id v#c.rules_version],
  ))
#v(0.3em)
#grid(columns: (auto, 1fr), column-gutter: 10pt, row-gutter: 0.55em,
  text(fill: muted)[Bridge], c.bridge,
  text(fill: muted)[Train], c.train,
  ..if c.at("governing_train", default: none) != none {
    (text(fill: muted)[Governing train], [#c.governing_train#if c.governing_train_note != none [ (#c.governing_train_note)]])
  },
  text(fill: muted)[Rule set], [#c.rules_title (#c.rules_id, version #c.rules_version)],
  text(fill: muted)[Date], c.date,
  text(fill: muted)[guideway], [version #c.guideway_version, source revision #text(font: "DejaVu Sans Mono", size: 7.5pt, c.at("source_revision", default: ""))],
)
#v(0.3em)
#let doc = c.at("document", default: (:))
#let field(k) = doc.at(k, default: "")
#let sig(k) = doc.at(k, default: (name: "", date: ""))
#block(width: 100%, inset: (left: 8pt, y: 3pt), stroke: (left: 2pt + rule), text(8pt)[
  *What this verdict covers.* Rule set #c.rules_title (#c.rules_id, version #c.rules_version). Source: #c.at("rules_source", default: "").#if c.at("rules_note", default: none) != none [ Note: #c.rules_note]
  #linebreak()
  Not checked: #if c.at("rules_not_checked", default: ()).len() > 0 [#c.rules_not_checked.join("; ").] else [not listed by the rule set; only the checks in the summary were made.]
])
#v(0.3em)
#grid(columns: (1fr, 1fr), column-gutter: 8pt,
  text(7.5pt, table(
    columns: (auto, 1fr),
    stroke: 0.3pt + rule,
    inset: 3pt,
    [*Document number*], field("number"),
    [*Revision*], field("revision"),
    [*Client*], field("client"),
    [*Structure*], field("structure"),
    [*Design stage*], field("stage"),
  )),
  text(7.5pt, table(
    columns: (auto, 1fr, auto, 1fr),
    stroke: 0.3pt + rule,
    inset: 3pt,
    [], [*Name*], [*Date*], [*Signature*],
    ..("prepared", "checked", "approved").map(k => (
      [*#upper(k.first())#k.slice(1)*], sig(k).name, sig(k).date, box(height: 1.2em),
    )).flatten(),
  )),
)
#if doc.at("history", default: ()).len() > 0 {
  v(0.2em)
  text(7.5pt, table(
    columns: (auto, auto, 1fr),
    stroke: 0.3pt + rule,
    inset: 3pt,
    [*Revision*], [*Date*], [*Description*],
    ..doc.history.map(h => (h.revision, h.date, h.description)).flatten(),
  ))
}

= 1 Summary of checks
#table(
  columns: (auto, 1fr, auto, auto, auto, auto, auto),
  align: (x, y) => if x in (2, 3) and y > 0 { right } else { left },
  table.header[Code][Check · clause · governing case][Value][Limit][Unit][Utilization][Status],
  ..data.rows.map(r => (
    text(font: "DejaVu Sans Mono", r.code),
    {
      text(weight: "bold", r.title)
      linebreak()
      text(7.5pt, fill: muted, r.clause)
      linebreak()
      text(7.5pt, fill: muted)[Governing: #r.governing]
    },
    r.value_text,
    r.limit_text,
    r.unit,
    if r.at("informative", default: false) [—] else [#bar(r) #h(2pt) #r.utilization_text],
    status-text(r.status),
  )).flatten(),
)
#text(7.5pt, fill: muted)[Utilization is value / limit, or limit / value for a minimum; above 1.00 the check fails. INFO: an informative check, its value printed beside the reference it is read against (no inequality, no utilization), neither a pass nor a fail, and not counted in the verdict.]

// ---------------------------------------------------------------- working of each check
// One block per check: every step with its formula, the numbers substituted and the result.
#if data.rows.any(r => r.at("working", default: ()).len() > 0) [
  == Working of each check
  #for r in data.rows.filter(r => r.at("working", default: ()).len() > 0) {
    block(breakable: false, above: 0.8em, below: 0.4em, {
      text(font: "DejaVu Sans Mono", weight: "bold", r.code)
      h(4pt)
      text(weight: "bold", r.title)
      h(4pt)
      status-text(r.status)
      linebreak()
      text(7.5pt, fill: muted, r.clause)
      v(-0.2em)
      text(7.8pt, table(
        columns: (auto, 1.3fr, 1.5fr, auto),
        align: (x, y) => if x == 3 and y > 0 { right } else { left },
        table.header[Step][Formula or source][Substituted][Result],
        ..r.working.map(w => (w.quantity, w.formula, w.substituted, w.result)).flatten(),
      ))
    })
  }
]

= 2 Derived quantities
Design speed #data.derived.design_speed_text\; first natural frequency f1 = #data.derived.f1_text\; #data.derived.length_note.

#table(
  columns: (1.4fr, 1.6fr, auto, auto),
  align: (x, y) => if x == 2 and y > 0 { right } else { left },
  table.header[Quantity][Formula][Value][Source],
  ..data.derived.formulas.map(f => (f.quantity, text(font: "DejaVu Sans Mono", f.formula), f.value_text, f.source)).flatten(),
)

== Natural frequencies
#table(
  columns: (auto, auto, auto),
  align: (x, y) => if y > 0 { right } else { left },
  table.header[Mode][Frequency (Hz)][Period (s)],
  ..data.derived.frequencies.map(f => (str(f.mode), f.frequency_text, f.period_text)).flatten(),
)
// modes included and why: the rule set's cut-off stated where the modes are listed
#if data.derived.at("modes_note", default: "") != "" [#text(7.5pt, fill: muted, data.derived.modes_note)]

// ---------------------------------------------------------------- figures
#pagebreak()
= 3 Figures
#fig("daf", [#data.captions.daf_lead#data.captions.daf])
#fig("acceleration", [Peak deck acceleration against speed.#data.captions.acceleration])
#fig("deflection", [Peak dynamic deflection against speed.#data.captions.deflection])
#if data.measured.len() > 0 [
  == Measured against computed
  #table(
    columns: (auto, auto, auto, auto, auto, auto, auto, 1fr),
    align: (x, y) => if x in (0, 3, 4, 6) and y > 0 { right } else { left },
    table.header[Speed (km/h)][Point][Quantity][Measured][Computed][Unit][Ratio][Source],
    ..data.measured.map(m => (m.speed_text, m.point, m.quantity, m.measured_text, m.computed_text, m.unit, if m.at("outside_band", default: false) [#m.ratio_text #text(weight: "bold", fill: fail-color)[outside band]] else [#m.ratio_text], m.source)).flatten(),
  )
  #text(7.5pt, fill: muted)[Computed: the peak of the envelope over trains at that point, at the nearest analysed speed (train: #data.measured.first().train).#if data.measured.any(m => m.quantity == "f1") [ Computed f1: mode 1 of the analysis.] Ratio = measured / computed.]
  // measured against computed: the band of agreement and the comment on ratios outside it
  #if data.at("measured_note", default: "") != "" [#block(inset: (left: 6pt, y: 2pt), stroke: (left: 2pt + fail-color), text(7.8pt, data.measured_note))]
]
#fig("resonance", [Resonance diagram: natural frequencies against the passing frequencies v / L of the train's characteristic lengths and their multiples j v / L; circles mark the resonance speeds v = f L / j.])

== Resonance speeds inside the sweep range (#data.resonance_range)
#if data.resonance_speeds.len() > 0 {
  table(
    columns: (auto, auto, auto, auto, auto, auto),
    align: (x, y) => if x != 2 and y > 0 { right } else { left },
    table.header[Mode][f (Hz)][Length][L (m)][j][v = f L / j (km/h)],
    ..data.resonance_speeds.map(r => (str(r.mode), r.frequency_text, r.length_name, r.length_text, str(r.harmonic), r.speed_text)).flatten(),
  )
} else [None: no natural frequency is crossed inside the sweep range.]

#fig("modes", [#data.captions.modes])
#if data.has_history {
  fig("history", [#data.captions.history])
}
#for (i, m) in data.plots.at("measured_histories", default: ()).enumerate() {
  fig("measured-history-" + str(i), [Measured against computed deflection history at #m.point_label, #m.speed_text~km/h (#m.train); measured: #m.file, #m.note.])
}

// ---------------------------------------------------------------- row of girders: end rotations and joint kinks
#let row = data.at("row", default: none)
#if row != none [
  == Row of girders: end rotations and joint kinks
  #row.summary
  #fig("row", [Row of girders. The girders in the direction of travel on their supports (triangles); dashed lines mark the joints, the governing joint in red.])
  #fig("kink", [Peak kink w'(next girder, start) − w'(girder, end) at every joint against speed, envelope over the trains.])
  #table(
    columns: (1fr, auto, auto, auto, auto, auto),
    align: (x, y) => if x > 0 and y > 0 { right } else { left },
    table.header[Joint][Peak kink (mrad)][Static (mrad)][DAF][Speed (km/h)][Head at (m)],
    ..row.joints.map(j => (if j.governing [#j.line.what (governing)] else [#j.line.what], j.line.peak_text, j.line.static_text, j.line.daf_text, j.line.speed_text, j.line.head_text)).flatten(),
  )
  #for g in row.girders [
    === #g.label: #g.description
    #table(
      columns: (1fr, auto, auto, auto, auto, auto, auto),
      align: (x, y) => if x > 1 and y > 0 { right } else { left },
      table.header[Quantity and position][Unit][Peak][Static][DAF][Speed (km/h)][Head at (m)],
      ..g.lines.map(l => (l.what, l.unit, l.peak_text, l.static_text, l.daf_text, l.speed_text, l.head_text)).flatten(),
    )
  ]
  #text(7.5pt, fill: muted)[Rotations w' are positive where the deflection grows in the direction of travel; peaks are signed, the extreme of larger magnitude over speeds and trains. Head at: the position of the train's head, from the start of the row, at that instant.]
]
// ---------------------------------------------------------------- end of row of girders
// ---------------------------------------------------------------- EN 1991-2 6.4.6.5(3) load-effect comparison
#if data.at("load_effects", default: none) != none {
  let le = data.load_effects
  [== Design load effects, EN 1991-2:2003 6.4.6.5(3)
  #("At every section along the deck the design bending moment and shear are the more unfavourable of the trains' dynamic effect, (1 + φ'dyn + φ''/2) × their static effect, and Φ × α (LM71 \"+\" SW/0) at its most adverse position. " + le.factors_text + ".")]
  fig("load-moment", [Design bending moment along the deck (sagging positive), with the trains' side and the static side; dots: sections where the trains govern.])
  fig("load-shear", [Design shear along the deck, likewise.])
  table(
    columns: (auto, auto, auto, auto, 1fr, auto, auto),
    align: (x, y) => if x in (1, 3, 5, 6) and y > 0 { right } else { left },
    table.header[Effect][Design][Unit][x (m)][Governs][Trains][#"Φ × α LM71 \"+\" SW/0"],
    ..le.maxima.map(r => (r.effect, r.design_text, r.unit, r.x_text, r.governs, r.trains_text, r.static_text)).flatten(),
  )
  text(7.5pt, fill: muted)[Every section's values are in the JSON result under `load_effect_comparison`.]
}
// ---------------------------------------------------------------- end of the load-effect comparison
// ---------------------------------------------------------------- envelope along the deck
#if data.at("deck", default: none) != none {
  let dk = data.deck
  // The heading stays with its first figure.
  block(breakable: false)[
    == Envelope along the deck
    The largest and smallest value over every speed and train at every span/20 along the deck, each support included, beside the quasi-static crawl for moment and shear. Every position's values: `guideway envelope`.
    #fig("deck-acceleration", [Deck acceleration along the deck (downward positive); ring: the governing extreme.])
  ]
  fig("deck-moment", [Bending moment along the deck (sagging positive), dynamic and crawl; ring: the governing extreme.])
  fig("deck-shear", [Shear along the deck (positive where the moment grows toward +x), dynamic and crawl; ring: the governing extreme.])
  table(
    columns: (1fr, auto, auto, auto, auto, auto, auto),
    align: (x, y) => if x in (1, 2, 3, 4, 6) and y > 0 { right } else { left },
    table.header[Quantity][Extreme][x (m)][Span][Speed (km/h)][Train][Crawl],
    ..dk.maxima.map(r => (r.quantity, r.value_text, r.x_text, r.span_text, r.speed_text, r.train, r.crawl_text)).flatten(),
  )
  text(7.5pt, fill: muted)[Extreme: the signed value of larger magnitude over speeds, trains and time at the position of larger magnitude along the deck (a reaction: at its support); crawl: the quasi-static value of the same sign there.]
}
// ---------------------------------------------------------------- end of the envelope along the deck

// ---------------------------------------------------------------- inputs and method
// No page break before: the figures' last page is often half empty.
= 4 Inputs as interpreted
#table(
  columns: (auto, 1fr, auto),
  table.header[Field][Value][Source],
  ..data.inputs.map(i => (text(font: "DejaVu Sans Mono", i.path), i.value, if i.default { text(fill: muted)[default] } else if i.at("derived", default: false) { text(fill: muted)[derived] } else [design file])).flatten(),
)

// ---------------------------------------------------------------- model sketch and axle diagrams
#let model = data.at("model", default: none)
#if model != none and "model" in figs [
  == Model sketch
  #fig("model", [The beam as analysed: spans with their lengths, supports, evaluation points (labelled above the beam) and section properties per span#if model.joints_m.len() > 0 [; dashed red: the joints between girders]. #model.supports_note])
  #table(
    columns: (auto, auto, auto, auto, auto),
    align: (x, y) => if x in (1, 2, 3) and y > 0 { right } else { left },
    table.header[Span][Length][EI][m][EI from],
    ..model.spans.map(s => (s.label, s.length_text, s.ei_text, s.mass_text, if s.ei_derived [derived from f1] else [design file])).flatten(),
  )
]
#if "axles" in figs [
  == Trains: axle diagrams
  #fig("axles", [The loads of each train against the distance behind its head: stems are concentrated forces (kN), shaded bands uniform loads (kN/m); one chart per train on common axes.])
]
// ---------------------------------------------------------------- end of model sketch and axle diagrams

= 5 Method and assumptions
#table(
  columns: (auto, 1fr),
  stroke: (x, y) => (bottom: 0.3pt + rule),
  fill: none,
  ..data.method.map(m => (text(weight: "bold", m.label), m.text)).flatten(),
)

// ---------------------------------------------------------------- assumptions
#if data.at("assumptions", default: ()).len() > 0 [
  == Assumptions
  #table(
    columns: (auto, 1fr),
    stroke: (x, y) => (bottom: 0.3pt + rule),
    fill: none,
    ..data.assumptions.map(m => (text(weight: "bold", m.label), m.text)).flatten(),
  )
]

= 6 Provenance
#table(
  columns: (auto, 1fr),
  stroke: (x, y) => (bottom: 0.3pt + rule),
  fill: none,
  [*guideway version*], data.provenance.guideway_version,
  [*Source revision*], text(font: "DejaVu Sans Mono", size: 7.5pt, c.at("source_revision", default: "")),
  [*Design file*], data.provenance.design_file,
  [*Design file SHA-256*], text(font: "DejaVu Sans Mono", size: 7.5pt, data.provenance.design_sha256),
  [*Rules*], data.provenance.rules_file,
  [*Rules SHA-256*], text(font: "DejaVu Sans Mono", size: 7.5pt, data.provenance.rules_sha256),
  [*Date*], data.provenance.date,
)
#v(1em)
#text(7.5pt, fill: muted)[Made by guideway #c.guideway_version on #c.date. This report is a calculation record; the checking engineer remains responsible for the design basis and the rule set.]

// ---------------------------------------------------------------- results tables
#let tables = data.at("tables", default: (trains: (), key_speeds: (), speeds: ()))
#let many = tables.trains.len() > 1
#let dash = text(fill: muted)[–]
#let where(p) = if p == none { "" } else if many [#p.point · #p.train] else { p.point }
#let peak3(p) = if p == none { (dash, "", "") } else { (p.text, p.speed_text, p.point) }
#let peak2(p) = if p == none { (dash, "") } else { (p.text, where(p)) }
// They follow the provenance on its page (no break: that page is otherwise half empty).
#if tables.trains.len() > 0 [
  = 7 Results tables
  Quantities at every evaluation point: DAF (peak dynamic / peak static deflection), peak dynamic deflection and peak deck acceleration. The same tables are in the workbook that `report --xlsx` writes.

  == Maxima per train
  #text(7.5pt, table(
    columns: (1fr, auto, auto, auto, auto, auto, auto, auto, auto, auto),
    align: (x, y) => if x in (1, 2, 4, 5, 7, 8) and y > 0 { right } else { left },
    table.header[Train][DAF (-)][at (km/h)][point][Deflection (mm)][at (km/h)][point][Acceleration (m/s²)][at (km/h)][point],
    ..tables.trains.map(r => ((r.train,) + peak3(r.daf) + peak3(r.deflection_mm) + peak3(r.acceleration_m_s2))).flatten(),
  ))

  == At the design speed, 1.2 × the design speed and the predicted resonance speeds
  #text(7.5pt, table(
    columns: (3.6cm, auto, auto, auto, 1fr, auto, 1fr, auto, 1fr),
    align: (x, y) => if x in (1, 2, 3, 5, 7) and y > 0 { right } else { left },
    table.header[Speed named][v (km/h)][analysed at (km/h)][DAF (-)][point#if many [ · train]][Deflection (mm)][point#if many [ · train]][Acceleration (m/s²)][point#if many [ · train]],
    ..tables.key_speeds.map(r => ((r.label, r.speed_text, r.analysed_text) + peak2(r.daf) + peak2(r.deflection_mm) + peak2(r.acceleration_m_s2))).flatten(),
  ))
  #text(7.5pt, fill: muted)[Each value is the largest over the evaluation points#if many [ and the trains] at the analysed speed nearest to the speed named; resonance speeds v = f L / j as in the resonance diagram.]
]

// ---------------------------------------------------------------- per-train small multiples
#for (k, what) in (("daf", [DAF]), ("acceleration", [Peak deck acceleration]), ("deflection", [Peak dynamic deflection])) {
  let tc = data.plots.sweep.at(k + "_panels", default: none)
  let lim = data.plots.sweep.at((daf: "daf_limit", acceleration: "acceleration_limit_m_s2", deflection: "deflection_limit_mm").at(k), default: none)
  if tc != none and (k + "-panels") in figs {
    fig(k + "-panels", [#what of each of the #tc.train_count trains against speed at #data.plots.sweep.points.at(tc.point).label, one chart per train on common axes, highest peak first; #if lim != none [dashed red: the limit, ]dashed grey: the design speed.])
  }
}

// ---------------------------------------------------------------- appendix: every analysed speed
#if tables.speeds.len() > 0 [
  #pagebreak(weak: true)
  = Appendix A Results at every analysed speed
  #text(7pt, table(
    columns: (auto, auto, 1fr, auto, 1fr, auto, 1fr),
    inset: (x: 3pt, y: 1.8pt),
    align: (x, y) => if x in (0, 1, 3, 5) and y > 0 { right } else { left },
    table.header[v (km/h)][DAF (-)][point#if many [ · train]][Deflection (mm)][point#if many [ · train]][Acceleration (m/s²)][point#if many [ · train]],
    ..tables.speeds.map(r => ((r.speed_text,) + peak2(r.daf) + peak2(r.deflection_mm) + peak2(r.acceleration_m_s2))).flatten(),
  ))
]
