//! The `bridge` section: spans, section and mass (EI given or derived from f1), damping, type
//! and track, the mode selection and the evaluation points; or, in place of the spans, a row
//! of girders (`bridge.girders`, each with its own spans and optionally its own mass, EI or
//! f1 and damping, a gap after it and a count), the evaluation points then on the first.

use super::*;

/// Largest gap at a joint of a row of girders, m.
pub const MAX_JOINT_GAP: f64 = 10.0;

/// One girder as read: (beam, damping ratio, f1 as given, gap after it in m).
type GirderRead = (dynamics::Beam, f64, Option<f64>, f64);

/// One beam as read, before EI is derived from a given f1.
#[derive(Clone)]
struct BeamRead {
    beam: dynamics::Beam,
    damping: f64,
    f1: Option<f64>,
    f1_path: String,
    f1_at: serde_saphyr::Location,
    spans_path: String,
    spans_at: serde_saphyr::Location,
}

/// A field that may be absent, with the path it is read from.
fn located(s: &Option<S<Scalar>>, path: String) -> Option<(&S<Scalar>, String)> {
    s.as_ref().map(|s| (s, path))
}

/// The fields that make one beam, each with the path it was read from (a girder's own or the
/// bridge's).
struct BeamFields<'a> {
    spans: &'a S<Vec<S<ScalarOr<RawSpan>>>>,
    spans_path: String,
    mass: Option<(&'a S<Scalar>, String)>,
    ei: Option<(&'a S<Scalar>, String)>,
    f1: Option<(&'a S<Scalar>, String)>,
    damping: Option<(&'a S<Scalar>, String)>,
}

impl Validator<'_> {
    #[allow(clippy::type_complexity)]
    pub(super) fn bridge(
        &mut self,
        b: &S<RawBridge>,
    ) -> Option<(Bridge, dynamics::ModeSelection, Vec<EvalPoint>)> {
        let rb = &b.value;
        // Where the `bridge` section is, for errors about a field it lacks (such as a
        // `bridge.type` a rule set needs).
        self.locations
            .push(("bridge".into(), b.referenced.line(), b.referenced.column()));
        let at = |s, path: &str| located(s, path.to_string());
        let girders = match (&rb.spans, &rb.girders) {
            (Some(spans), None) => {
                let fields = BeamFields {
                    spans,
                    spans_path: "bridge.spans".into(),
                    mass: at(&rb.mass, "bridge.mass"),
                    ei: at(&rb.ei, "bridge.ei"),
                    f1: at(&rb.f1, "bridge.f1"),
                    damping: at(&rb.damping, "bridge.damping"),
                };
                let read = self.beam_fields(&fields);
                vec![(read, 0.0)]
            }
            (None, Some(list)) => self.girders(rb, list)?,
            (Some(spans), Some(_)) => {
                self.errors.push(
                    "bridge.girders",
                    &spans.referenced,
                    "both `spans` and `girders` are given",
                    Some("either `spans` (one girder) or `girders` (a row of girders)".into()),
                );
                return None;
            }
            (None, None) => {
                self.errors.push(
                    "bridge.spans",
                    &b.referenced,
                    "no spans given",
                    Some("a list of span lengths such as [25 m, 25 m], or `girders`".into()),
                );
                return None;
            }
        };
        let modes = self.modes(rb.modes.as_ref())?;
        let mut scaled: Vec<GirderRead> = vec![];
        // Equal girders (a `count`) are scaled once: deriving EI from f1 solves for modes.
        let mut last: Option<(dynamics::Beam, Option<f64>, dynamics::Beam)> = None;
        for (read, gap) in girders {
            let read = read?;
            let beam = match &last {
                Some((raw, f1, done)) if *raw == read.beam && *f1 == read.f1 => done.clone(),
                _ => {
                    let raw = read.beam.clone();
                    let (done, _, _) = self.scale_to_given_f1(read.clone(), &modes)?;
                    last = Some((raw, read.f1, done.clone()));
                    done
                }
            };
            scaled.push((beam, read.damping, read.f1, gap));
        }
        let girders = scaled;
        let (beam, damping, f1, _) = girders[0].clone();
        let row = dynamics::Row {
            girders: girders
                .iter()
                .map(|(beam, damping, _, gap)| dynamics::Girder {
                    beam: beam.clone(),
                    damping: *damping,
                    gap_after: *gap,
                })
                .collect(),
        };
        let points = self.points(rb.evaluation_points.as_ref(), &beam)?;
        let kind = rb
            .kind
            .as_ref()
            .and_then(|k| match k.value.parse::<BridgeType>() {
                Ok(v) => {
                    self.record("bridge.type", k.value.clone(), false);
                    Some(v)
                }
                Err(_) => {
                    self.errors.push(
                        "bridge.type",
                        &k.referenced,
                        format!("unknown bridge type `{}`", k.value),
                        Some(BridgeType::NAMES.into()),
                    );
                    None
                }
            });
        let track = rb
            .track
            .as_ref()
            .and_then(|t| match t.value.parse::<TrackType>() {
                Ok(v) => {
                    self.record("bridge.track", t.value.clone(), false);
                    Some(v)
                }
                Err(_) => {
                    self.errors.push(
                        "bridge.track",
                        &t.referenced,
                        format!("unknown track form `{}`", t.value),
                        Some(TrackType::NAMES.into()),
                    );
                    None
                }
            });
        Some((
            Bridge {
                name: rb
                    .name
                    .as_ref()
                    .map(|n| self.text(n, "bridge.name", crate::sanitize::MAX_NAME_CHARS, false)),
                beam,
                f1_given: f1,
                kind,
                track,
                damping,
                row,
            },
            modes,
            points,
        ))
    }

    /// The girders of `bridge.girders`, each (beam, damping, f1 as given, gap after it), a
    /// girder with `count: n` repeated n times; a field a girder leaves out is the bridge's.
    fn girders(
        &mut self,
        rb: &RawBridge,
        list: &S<Vec<S<RawGirder>>>,
    ) -> Option<Vec<(Option<BeamRead>, f64)>> {
        if list.value.is_empty() {
            self.errors.push(
                "bridge.girders",
                &list.referenced,
                "no girders given",
                Some("a list of girders such as [{spans: [25 m, 25 m], count: 3}]".into()),
            );
            return None;
        }
        let mut out = vec![];
        let mut ok = true;
        for (i, g) in list.value.iter().enumerate() {
            let rg = &g.value;
            let path = format!("bridge.girders[{i}]");
            let own = |s, name: &str| located(s, format!("{path}.{name}"));
            let shared = |s, name: &str| located(s, format!("bridge.{name}"));
            let fields = BeamFields {
                spans: &rg.spans,
                spans_path: format!("{path}.spans"),
                mass: own(&rg.mass, "mass").or(shared(&rb.mass, "mass")),
                // EI and f1 are alternatives: a girder giving one does not inherit the other.
                ei: own(&rg.ei, "ei").or(if rg.f1.is_some() {
                    None
                } else {
                    shared(&rb.ei, "ei")
                }),
                f1: own(&rg.f1, "f1").or(if rg.ei.is_some() {
                    None
                } else {
                    shared(&rb.f1, "f1")
                }),
                damping: own(&rg.damping, "damping").or(shared(&rb.damping, "damping")),
            };
            let count = match &rg.count {
                Some(c) => self.count(c, &format!("{path}.count"), 1, dynamics::row::MAX_GIRDERS),
                None => Some(1),
            };
            let gap = match &rg.gap {
                Some(s) => {
                    let p = format!("{path}.gap");
                    match self.quantity(s, &p, Dimension::Length) {
                        Some(x) if (0.0..=MAX_JOINT_GAP).contains(&x) => Some(x),
                        Some(x) => {
                            self.errors.push(
                                p,
                                &s.referenced,
                                format!("a gap at a joint must be from 0 m to {MAX_JOINT_GAP} m (got {x} m)"),
                                Some(format!("a length from 0 m to {MAX_JOINT_GAP} m")),
                            );
                            None
                        }
                        None => None,
                    }
                }
                None => Some(0.0),
            };
            match (self.beam_fields(&fields), count, gap) {
                (Some(read), Some(count), Some(gap)) => {
                    if out.len() + count > dynamics::row::MAX_GIRDERS {
                        self.errors.push(
                            "bridge.girders",
                            &list.referenced,
                            format!(
                                "more than {} girders in the row",
                                dynamics::row::MAX_GIRDERS
                            ),
                            Some(format!("at most {} girders", dynamics::row::MAX_GIRDERS)),
                        );
                        return None;
                    }
                    for _ in 0..count {
                        out.push((Some(read.clone()), gap));
                    }
                }
                _ => ok = false,
            }
        }
        ok.then_some(out)
    }

    /// One beam from its span list, mass, EI or f1 and damping (each with the field path it
    /// was read from), EI not yet derived from a given f1 ([`Self::scale_to_given_f1`]).
    fn beam_fields(&mut self, fields: &BeamFields<'_>) -> Option<BeamRead> {
        let sp = &fields.spans_path;
        let mass = fields
            .mass
            .as_ref()
            .and_then(|(m, p)| self.positive(m, p, Dimension::MassPerLength));
        let ei = fields
            .ei
            .as_ref()
            .and_then(|(e, p)| self.positive(e, p, Dimension::BendingStiffness));
        let f1 = fields
            .f1
            .as_ref()
            .and_then(|(f, p)| self.positive(f, p, Dimension::Frequency));
        if let (Some((e, ep)), Some(_)) = (&fields.ei, &fields.f1) {
            self.errors.push(
                ep.clone(),
                &e.referenced,
                "both `f1` and `ei` are given; the one is derived from the other",
                Some("either `f1` (Hz) or `ei` (N*m^2), not both".into()),
            );
        }
        let f1_path = fields
            .f1
            .as_ref()
            .map(|(_, p)| p.clone())
            .unwrap_or_else(|| "bridge.f1".into());
        if fields.spans.value.is_empty() {
            self.errors.push(
                sp.clone(),
                &fields.spans.referenced,
                "no spans given",
                Some("a list of span lengths such as [25 m, 25 m]".into()),
            );
            return None;
        }
        if fields.spans.value.len() > MAX_SPANS {
            self.errors.push(
                sp.clone(),
                &fields.spans.referenced,
                format!(
                    "{} spans are more than the {MAX_SPANS} one beam may have",
                    fields.spans.value.len()
                ),
                Some(format!(
                    "at most {MAX_SPANS} spans (each span takes at least {} of the {} finite elements of a beam); a row of separate girders is `bridge.girders`",
                    dynamics::modes::MIN_ELEMENTS_PER_SPAN,
                    dynamics::modes::MAX_ELEMENTS
                )),
            );
            return None;
        }
        let mut spans = vec![];
        let mut ok = true;
        for (i, s) in fields.spans.value.iter().enumerate() {
            let path = format!("{sp}[{i}]");
            let (length, sei, smass) = match &s.value {
                ScalarOr::Scalar(sc) => {
                    let spanned = S::new(sc.clone(), s.referenced, s.defined);
                    (
                        self.positive(&spanned, &path, Dimension::Length),
                        None,
                        None,
                    )
                }
                ScalarOr::Map(m) => {
                    let l = self.positive(&m.length, &format!("{path}.length"), Dimension::Length);
                    let e = m.ei.as_ref().and_then(|e| {
                        self.positive(e, &format!("{path}.ei"), Dimension::BendingStiffness)
                    });
                    if let (Some(e), Some(_)) = (&m.ei, &fields.f1) {
                        self.errors.push(
                            format!("{path}.ei"),
                            &e.referenced,
                            format!("`{f1_path}` is given, so EI is derived from it and cannot be given per span"),
                            Some(format!("either `{f1_path}` or EI (per span or for the bridge)")),
                        );
                    }
                    let ms = m.mass.as_ref().and_then(|x| {
                        self.positive(x, &format!("{path}.mass"), Dimension::MassPerLength)
                    });
                    (l, e, ms)
                }
            };
            let span_mass = smass.or(mass);
            if span_mass.is_none()
                && fields.mass.is_none()
                && !matches!(&s.value, ScalarOr::Map(m) if m.mass.is_some())
            {
                self.errors.push(
                    format!("{path}.mass"),
                    &s.referenced,
                    "no mass per length for this span",
                    Some("`bridge.mass` (such as 18 t/m) or a `mass` for the span".into()),
                );
            }
            let span_ei = sei.or(ei).or(f1.map(|_| 1.0));
            if span_ei.is_none()
                && fields.ei.is_none()
                && fields.f1.is_none()
                && !matches!(&s.value, ScalarOr::Map(m) if m.ei.is_some())
            {
                self.errors.push(
                    format!("{path}.ei"),
                    &s.referenced,
                    "no bending stiffness for this span",
                    Some("`bridge.f1` (Hz) or `bridge.ei` (N*m^2), or an `ei` for the span".into()),
                );
            }
            match (length, span_ei, span_mass) {
                (Some(length), Some(ei), Some(mass)) => spans.push(Span { length, ei, mass }),
                _ => ok = false,
            }
        }
        // Per-span EI overrides the bridge value where given; that is allowed and recorded.
        let damping = match &fields.damping {
            Some((d, p)) => {
                let z = self.quantity(d, p, Dimension::Ratio)?;
                if !(0.0..1.0).contains(&z) {
                    self.errors.push(
                        p.clone(),
                        &d.referenced,
                        format!("damping ratio must be >= 0 % and < 100 % (got {})", d.value),
                        Some("a ratio such as `2 %` or 0.02 (0 % is undamped)".into()),
                    );
                    return None;
                }
                z
            }
            None => {
                let p = sp.strip_suffix(".spans").unwrap_or("bridge");
                self.record(&format!("{p}.damping"), "2 %".into(), true);
                DEFAULT_DAMPING
            }
        };
        if !ok {
            return None;
        }
        Some(BeamRead {
            beam: dynamics::Beam { spans },
            damping,
            f1,
            f1_path,
            f1_at: fields
                .f1
                .as_ref()
                .map(|(f, _)| f.referenced)
                .unwrap_or(serde_saphyr::Location::UNKNOWN),
            spans_path: sp.clone(),
            spans_at: fields.spans.referenced,
        })
    }

    /// The beam of `read` with EI derived from its given f1 under the mode selection (as
    /// read when no f1 is given): (beam, damping, f1 as given).
    fn scale_to_given_f1(
        &mut self,
        read: BeamRead,
        modes: &dynamics::ModeSelection,
    ) -> Option<(dynamics::Beam, f64, Option<f64>)> {
        let mut beam = read.beam;
        if let Some(f1) = read.f1 {
            match scale_to_f1(&mut beam, f1, modes) {
                Ok(()) => {}
                // The mesh that resolves the modes asked for is too large: the spans and the
                // mode selection cause it, not f1.
                Err(dynamics::AnalysisError::InvalidModeSelection { reason }) => {
                    let given = self
                        .locations
                        .iter()
                        .find(|(p, ..)| p.starts_with("bridge.modes"))
                        .map(|(p, ..)| p.clone());
                    self.errors.push(
                        read.spans_path.clone(),
                        &read.spans_at,
                        format!(
                            "{} spans of {} m in all with {}: {reason}",
                            beam.spans.len(),
                            format_sig(beam.length(), 6),
                            match &given {
                                Some(p) => format!("the modes of `{p}`"),
                                None => "the default modes (up to 30 Hz, at least 3)".into(),
                            }
                        ),
                        Some("fewer or shorter spans, or fewer modes (`bridge.modes`)".into()),
                    );
                    return None;
                }
                Err(e) => {
                    self.errors.push(
                        read.f1_path.clone(),
                        &read.f1_at,
                        format!("cannot derive EI from f1: {e}"),
                        None,
                    );
                    return None;
                }
            }
            let p = read.f1_path.strip_suffix(".f1").unwrap_or("bridge");
            self.record(
                &format!("{p}.ei (derived from f1)"),
                format!("{} N*m^2", format_sig(beam.spans[0].ei, 4)),
                false,
            );
        }
        Some((beam, read.damping, read.f1))
    }

    pub(super) fn modes(
        &mut self,
        m: Option<&S<ScalarOr<RawModes>>>,
    ) -> Option<dynamics::ModeSelection> {
        let Some(m) = m else {
            self.record(
                "bridge.modes",
                format!("all modes up to {DEFAULT_MAX_FREQUENCY} Hz, at least {DEFAULT_MIN_MODES}"),
                true,
            );
            return Some(dynamics::ModeSelection::UpTo {
                max_frequency_hz: DEFAULT_MAX_FREQUENCY,
                min_count: DEFAULT_MIN_MODES,
            });
        };
        match &m.value {
            ScalarOr::Scalar(s) => {
                let spanned = S::new(s.clone(), m.referenced, m.defined);
                self.count(&spanned, "bridge.modes", 1, 200)
                    .map(dynamics::ModeSelection::Count)
            }
            ScalarOr::Map(rm) => match (&rm.max_frequency, &rm.count) {
                (Some(_), Some(c)) => {
                    self.errors.push(
                        "bridge.modes.count",
                        &c.referenced,
                        "both `max_frequency` and `count` are given",
                        Some("either `max_frequency` (Hz) or `count`".into()),
                    );
                    None
                }
                (None, Some(c)) => self
                    .count(c, "bridge.modes.count", 1, 200)
                    .map(dynamics::ModeSelection::Count),
                (f, None) => {
                    let max = match f {
                        Some(f) => {
                            self.positive(f, "bridge.modes.max_frequency", Dimension::Frequency)?
                        }
                        None => DEFAULT_MAX_FREQUENCY,
                    };
                    let min = match &rm.min_count {
                        Some(c) => self.count(c, "bridge.modes.min_count", 1, 200)?,
                        None => DEFAULT_MIN_MODES,
                    };
                    Some(dynamics::ModeSelection::UpTo {
                        max_frequency_hz: max,
                        min_count: min,
                    })
                }
            },
        }
    }

    pub(super) fn points(
        &mut self,
        p: Option<&S<Vec<S<Scalar>>>>,
        beam: &dynamics::Beam,
    ) -> Option<Vec<EvalPoint>> {
        let Some(p) = p else {
            let pts: Vec<EvalPoint> = beam
                .midspans()
                .into_iter()
                .enumerate()
                .map(|(i, x)| EvalPoint {
                    label: format!("span{}-mid", i + 1),
                    x,
                    span: i,
                })
                .collect();
            let list: Vec<String> = pts
                .iter()
                .map(|p| format!("{} m", format_sig(p.x, 6)))
                .collect();
            self.record(
                "bridge.evaluation_points",
                format!("mid-span of every span: {}", list.join(", ")),
                true,
            );
            return Some(pts);
        };
        if p.value.is_empty() {
            self.errors.push(
                "bridge.evaluation_points",
                &p.referenced,
                "the list is empty",
                Some("distances from the left abutment, such as [12.5 m]".into()),
            );
            return None;
        }
        if p.value.len() > MAX_EVALUATION_POINTS {
            self.errors.push(
                "bridge.evaluation_points",
                &p.referenced,
                format!(
                    "{} evaluation points are more than {MAX_EVALUATION_POINTS}",
                    p.value.len()
                ),
                Some(format!(
                    "at most {MAX_EVALUATION_POINTS} distances from the left abutment"
                )),
            );
            return None;
        }
        let supports = beam.supports();
        let total = beam.length();
        let mut out = vec![];
        for (i, s) in p.value.iter().enumerate() {
            let path = format!("bridge.evaluation_points[{i}]");
            let x = self.quantity(s, &path, Dimension::Length)?;
            let on_support = supports.iter().any(|&xs| (x - xs).abs() < 1e-9 * total);
            if !(0.0..=total).contains(&x) || on_support {
                self.errors.push(
                    &path,
                    &s.referenced,
                    format!(
                        "{} m is {}",
                        format_sig(x, 6),
                        if on_support {
                            "on a support, where the deflection is zero"
                        } else {
                            "outside the beam"
                        }
                    ),
                    Some(format!(
                        "a distance from the left abutment strictly between supports, inside 0..{} m",
                        format_sig(total, 6)
                    )),
                );
                continue;
            }
            let span = beam.span_index(x);
            let mid = 0.5 * (supports[span] + supports[span + 1]);
            let label = if (x - mid).abs() < 1e-9 * total {
                format!("span{}-mid", span + 1)
            } else {
                format!("span{}-x{}", span + 1, format_sig(x, 6))
            };
            if out
                .iter()
                .any(|p: &EvalPoint| (p.x - x).abs() < 1e-9 * total)
            {
                self.errors.push(
                    &path,
                    &s.referenced,
                    format!("{} m is listed twice", format_sig(x, 6)),
                    Some("each evaluation point once".into()),
                );
                continue;
            }
            out.push(EvalPoint { label, x, span });
        }
        Some(out)
    }
}

/// Scales every span's EI by one factor so that the beam's first frequency is `f1` (Hz).
/// f1 scales with sqrt(EI) for a fixed mesh; the mesh the engine picks depends on the
/// frequencies, so the scaling is repeated, with the analysis's own mode selection, until f1
/// agrees to 5e-11, about the accuracy of the dense eigen solve (two or three rounds).
fn scale_to_f1(
    beam: &mut dynamics::Beam,
    f1: f64,
    modes: &dynamics::ModeSelection,
) -> Result<(), dynamics::AnalysisError> {
    // Start from the simply supported formula on the longest span, EI = m (2 l^2 f1 / pi)^2,
    // so that the first mesh is already the right one.
    let l = beam.longest_span();
    let m = beam.spans.iter().map(|s| s.mass).fold(0.0, f64::max);
    let ei0 = m * (2.0 * l * l * f1 / std::f64::consts::PI).powi(2);
    let base = beam.spans.iter().map(|s| s.ei).fold(0.0, f64::max);
    for s in &mut beam.spans {
        s.ei *= ei0 / base;
    }
    for _ in 0..8 {
        let now = dynamics::compute_modes(beam, modes)?.frequencies_hz[0];
        let scale = (f1 / now).powi(2);
        for s in &mut beam.spans {
            s.ei *= scale;
        }
        if (scale - 1.0).abs() < 1e-10 {
            break;
        }
    }
    Ok(())
}
