//! The `train:` / `trains:` sections: inline trains, library names, the set a code requires
//! (`trains: en-1991-2`) and trains files named next to the design.

use super::*;
use crate::trains::hslm_b;

impl Validator<'_> {
    pub(super) fn trains(
        &mut self,
        train: Option<&S<ScalarOr<RawTrain>>>,
        trains: Option<&S<ScalarOrList<S<ScalarOr<RawTrain>>>>>,
        bridge: &S<RawBridge>,
    ) -> Option<Vec<TrainSpec>> {
        // Where the trains are given, for refusals found after validation that the train's
        // length causes (a load table too large).
        for (name, at) in [
            ("train", train.map(|t| t.referenced)),
            ("trains", trains.map(|t| t.referenced)),
        ] {
            if let Some(at) = at {
                self.locations
                    .push((name.to_string(), at.line(), at.column()));
            }
        }
        match (train, trains) {
            (Some(_), Some(t)) => {
                self.errors.push(
                    "trains",
                    &t.referenced,
                    "both `train` and `trains` are given",
                    Some("either `train` (one) or `trains` (a list or a group name)".into()),
                );
                None
            }
            (None, None) => {
                self.errors.push(
                    "train",
                    &bridge.referenced,
                    "no train is given",
                    Some("a `train:` section (cars, car_length, car_load, forces_per_car), a library name such as `hslm-a4`, or `trains:`".into()),
                );
                None
            }
            (Some(t), None) => self.train(t, "train"),
            (None, Some(ts)) => match &ts.value {
                ScalarOrList::Scalar(s) => {
                    let spanned = S::new(ScalarOr::Scalar(s.clone()), ts.referenced, ts.defined);
                    self.train(&spanned, "trains")
                }
                ScalarOrList::List(list) => {
                    if list.is_empty() {
                        self.errors.push(
                            "trains",
                            &ts.referenced,
                            "the list is empty",
                            Some("at least one train".into()),
                        );
                        return None;
                    }
                    self.hslm_b_listed = list
                        .iter()
                        .any(|t| matches!(&t.value, ScalarOr::Map(m) if m.hslm_b.is_some()));
                    let mut out = vec![];
                    let mut ok = true;
                    for (i, t) in list.iter().enumerate() {
                        match self.train(t, &format!("trains[{i}]")) {
                            Some(v) => out.extend(v),
                            None => ok = false,
                        }
                    }
                    ok.then_some(out)
                }
            },
        }
    }

    /// One train entry; a library group name gives several trains.
    pub(super) fn train(
        &mut self,
        t: &S<ScalarOr<RawTrain>>,
        path: &str,
    ) -> Option<Vec<TrainSpec>> {
        match &t.value {
            ScalarOr::Scalar(s) => {
                let name = s.to_string();
                if name.ends_with(".yaml") || name.ends_with(".yml") {
                    return self.train_file(&name, &t.referenced, path);
                }
                if name.trim().eq_ignore_ascii_case(CODE_TRAINS) {
                    return self.code_trains(&t.referenced, path);
                }
                if crate::trains::normalize(&name) == required::HSLM_B {
                    self.errors.push(
                        path,
                        &t.referenced,
                        "HSLM-B has no N and d of its own: they are read from EN 1991-2:2003 \
                         Figure 6.14 for the span",
                        Some(format!(
                            "`{}` with N a whole number from {} to {} and d from {} m to {} m, \
                             for example `{}`",
                            hslm_b::DESIGN_FORM,
                            hslm_b::N_MIN,
                            hslm_b::N_MAX,
                            hslm_b::D_MIN,
                            hslm_b::D_MAX,
                            hslm_b::EXAMPLE
                        )),
                    );
                    return None;
                }
                match super::library::resolve(&name) {
                    Some(list) => {
                        self.record(path, name, false);
                        Some(list)
                    }
                    None => {
                        self.errors.push(
                            path,
                            &t.referenced,
                            match crate::trains::count_problem(&name) {
                                Some(why) => format!("library train `{name}`: {why}"),
                                None => format!("unknown train `{name}`"),
                            },
                            Some(format!(
                                "a train of the library ({}), `{CODE_TRAINS}` (the trains EN 1991-2 Table 6.4 requires) or a mapping with cars, car_length, car_load",
                                super::library::names().join(", ")
                            )),
                        );
                        None
                    }
                }
            }
            ScalarOr::Map(m) => self.train_map(m, &t.referenced, path).map(|t| vec![t]),
        }
    }

    /// `trains: en-1991-2`: the trains EN 1991-2:2003 Table 6.4 requires for the bridge as
    /// validated ([`crate::trains::required`]; one span simply supported, several continuous).
    /// HSLM-B, required for a simple span under 7 m, takes its N and d from Figure 6.14, which
    /// the designer reads: it comes from an `hslm-b` entry of the same list, and without one
    /// `en-1991-2` is an error there whose hint says where N and d go.
    pub(super) fn code_trains(
        &mut self,
        at: &serde_saphyr::Location,
        path: &str,
    ) -> Option<Vec<TrainSpec>> {
        // An invalid bridge has its own errors; the set cannot be chosen without it.
        let (structure, span) = self.table_6_4?;
        let set = required::required_trains(structure, span).ok()?;
        let needs_b = set.ids.iter().any(|id| id == required::HSLM_B);
        if needs_b && !self.hslm_b_listed {
            self.errors.push(
                path,
                at,
                format!(
                    "`{CODE_TRAINS}` asks for HSLM-B here ({}; {}), whose N and d are read from \
                     EN 1991-2:2003 Figure 6.14 for the span and are not given",
                    set.reason, set.clause
                ),
                Some(format!(
                    "give HSLM-B beside it, `trains: [{CODE_TRAINS}, {}]`, with N (a whole \
                     number from {} to {}) and d ({} m to {} m) as Figure 6.14 reads them for \
                     L = {} m; for example `{}`",
                    hslm_b::DESIGN_FORM,
                    hslm_b::N_MIN,
                    hslm_b::N_MAX,
                    hslm_b::D_MIN,
                    hslm_b::D_MAX,
                    format_sig(span, 6),
                    hslm_b::EXAMPLE
                )),
            );
            return None;
        }
        let mut out = vec![];
        for id in set.ids.iter().filter(|id| *id != required::HSLM_B) {
            out.extend(super::library::resolve(id)?);
        }
        let from_b = if needs_b {
            " (HSLM-B from the `hslm-b` entry of this list)"
        } else {
            ""
        };
        self.record(
            path,
            format!("{CODE_TRAINS}: {}{from_b}", set.reason),
            false,
        );
        Some(out)
    }

    /// `hslm-b: {n, d}`: HSLM-B with the N and d the designer read from EN 1991-2:2003
    /// Figure 6.14, refused outside the figure's ranges (N 10 to 20, d 2.5 m to 3.5 m).
    fn hslm_b(
        &mut self,
        m: &RawTrain,
        b: &S<RawHslmB>,
        loc: &serde_saphyr::Location,
        path: &str,
    ) -> Option<TrainSpec> {
        let at = format!("{path}.hslm-b");
        let others = [
            ("name", m.name.is_some()),
            ("library", m.library.is_some()),
            ("cars", m.cars.is_some()),
            ("car_length", m.car_length.is_some()),
            ("car_load", m.car_load.is_some()),
            ("car_mass", m.car_mass.is_some()),
            ("forces_per_car", m.forces_per_car.is_some()),
            ("forces", m.forces.is_some()),
        ];
        if let Some((field, _)) = others.iter().find(|(_, given)| *given) {
            self.errors.push(
                format!("{path}.{field}"),
                loc,
                format!("`hslm-b` cannot be combined with `{field}`"),
                Some(format!(
                    "HSLM-B alone, its N and d read from Figure 6.14: `{}`, for example `{}`",
                    hslm_b::DESIGN_FORM,
                    hslm_b::EXAMPLE
                )),
            );
            return None;
        }
        let figure = format!(
            "read from EN 1991-2:2003 Figure 6.14 for the span (for example `{}`)",
            hslm_b::EXAMPLE
        );
        let n = match &b.value.n {
            None => {
                self.errors.push(
                    format!("{at}.n"),
                    &b.referenced,
                    "missing field `n`, HSLM-B's number of point forces N",
                    Some(format!("N, a whole number from 10 to 20, {figure}")),
                );
                None
            }
            Some(s) => {
                let n = match &s.value {
                    Scalar::Number(x)
                        if x.fract() == 0.0
                            && *x >= hslm_b::N_MIN as f64
                            && *x <= hslm_b::N_MAX as f64 =>
                    {
                        Some(*x as usize)
                    }
                    _ => None,
                };
                self.locations.push((
                    format!("{at}.n"),
                    s.referenced.line(),
                    s.referenced.column(),
                ));
                match n {
                    Some(n) => self.record(&format!("{at}.n"), n.to_string(), false),
                    None => self.errors.push(
                        format!("{at}.n"),
                        &s.referenced,
                        format!(
                            "`{}` is outside Figure 6.14's range of N (a whole number from {} to {})",
                            crate::sanitize::excerpt(&s.value.to_string(), 40),
                            hslm_b::N_MIN,
                            hslm_b::N_MAX
                        ),
                        Some(format!("N, a whole number from 10 to 20, {figure}")),
                    ),
                }
                n
            }
        };
        let d = match &b.value.d {
            None => {
                self.errors.push(
                    format!("{at}.d"),
                    &b.referenced,
                    "missing field `d`, HSLM-B's spacing of the point forces",
                    Some(format!("d, from 2.5 m to 3.5 m, {figure}")),
                );
                None
            }
            Some(s) => self
                .quantity(s, &format!("{at}.d"), Dimension::Length)
                .and_then(|d| match hslm_b::HslmB::new(hslm_b::N_MIN, d) {
                    Ok(_) => Some(d),
                    Err(_) => {
                        self.errors.push(
                            format!("{at}.d"),
                            &s.referenced,
                            format!(
                                "`{}` is outside Figure 6.14's range of d (2.5 m to 3.5 m, \
                                 bounds included)",
                                crate::sanitize::excerpt(&s.value.to_string(), 40)
                            ),
                            Some(format!("d, from 2.5 m to 3.5 m, {figure}")),
                        );
                        None
                    }
                }),
        };
        let t = hslm_b::HslmB::new(n?, d?).ok()?;
        let load = t.train();
        Some(TrainSpec {
            description: format!(
                "HSLM-B ({}): N = {} point forces of 170 kN at d = {} m, {}; {} forces, {} kN, {} m",
                hslm_b::SOURCE,
                t.n,
                format_sig(t.d, 6),
                hslm_b::DESIGNER_READING,
                load.forces.len(),
                format_sig(t.total_force() / 1e3, 5),
                format_sig(t.length(), 5)
            ),
            load,
            characteristic_lengths: t.characteristic_lengths(),
            // A train of point forces, like the other universal trains: no load per length.
            uniform_load: None,
        })
    }

    /// The trains of a trains file, validated as `train:` mappings; errors inside it are
    /// reported with the trains file's own lines and columns.
    pub(super) fn train_file(
        &mut self,
        name: &str,
        loc: &serde_saphyr::Location,
        path: &str,
    ) -> Option<Vec<TrainSpec>> {
        let Some(loader) = self.loader else {
            self.errors.push(
                path,
                loc,
                format!("trains file `{name}` cannot be read here"),
                Some("a library train or a train mapping".into()),
            );
            return None;
        };
        let (file, text) = match loader(name) {
            Ok(x) => x,
            Err(why) => {
                self.errors.push(
                    path,
                    loc,
                    format!("cannot read trains file `{name}`: {why}"),
                    Some(
                        "a YAML file next to the design file with one train or a list of trains"
                            .into(),
                    ),
                );
                return None;
            }
        };
        let list = match parse_trains_file(&text) {
            Ok(r) => r,
            Err(e) => {
                let inner = InputError::from_yaml(&file, &text, &e);
                self.errors
                    .push(path, loc, format!("in trains file: {inner}"), None);
                return None;
            }
        };
        let mut inner = Validator {
            errors: Errors::default(),
            inputs: vec![],
            locations: vec![],
            loader: None,
            table_6_4: None,
            hslm_b_listed: false,
        };
        let mut out = vec![];
        for (i, t) in list.iter().enumerate() {
            if let Some(spec) = inner.train_map(&t.value, &t.referenced, &format!("[{i}]")) {
                out.push(spec);
            }
        }
        if !inner.errors.is_empty() {
            for e in inner.errors.list {
                self.errors.push(
                    path,
                    loc,
                    format!("in trains file: {}", e.render(&file)),
                    None,
                );
            }
            return None;
        }
        self.record(path, format!("trains file {file}"), false);
        Some(out)
    }

    pub(super) fn train_map(
        &mut self,
        m: &RawTrain,
        loc: &serde_saphyr::Location,
        path: &str,
    ) -> Option<TrainSpec> {
        if let Some(b) = &m.hslm_b {
            return self.hslm_b(m, b, loc, path);
        }
        let name = match &m.name {
            Some(n) => self.text(
                n,
                &format!("{path}.name"),
                crate::sanitize::MAX_NAME_CHARS,
                false,
            ),
            None => "Train".into(),
        };
        self.record(&format!("{path}.name"), name.clone(), m.name.is_none());
        if let Some(lib) = &m.library {
            self.errors.push(
                format!("{path}.library"),
                &lib.referenced,
                "`library` cannot be combined with other train fields",
                Some(format!(
                    "write the library name alone: `{path}: {}`",
                    lib.value
                )),
            );
            return None;
        }
        if let Some(forces) = &m.forces {
            if let Some(c) = &m.cars {
                self.errors.push(
                    format!("{path}.cars"),
                    &c.referenced,
                    "`cars` and an explicit `forces` list are both given",
                    Some("either cars (with car_length, car_load) or a `forces` list".into()),
                );
                return None;
            }
            if forces.value.is_empty() {
                self.errors.push(
                    format!("{path}.forces"),
                    &forces.referenced,
                    "the list is empty",
                    Some("a list of {offset, load} entries".into()),
                );
                return None;
            }
            let mut list = vec![];
            for (i, f) in forces.value.iter().enumerate() {
                let p = format!("{path}.forces[{i}]");
                let off = self.quantity(&f.value.offset, &format!("{p}.offset"), Dimension::Length);
                let load = self.positive(&f.value.load, &format!("{p}.load"), Dimension::Force);
                let off = off.and_then(|o| {
                    if o < 0.0 {
                        Some(o)
                    } else {
                        self.plausible(
                            &f.value.offset,
                            &format!("{p}.offset"),
                            Dimension::Length,
                            o,
                        )
                    }
                });
                if off.is_none() {
                    continue;
                }
                if let Some(o) = off
                    && o < 0.0
                {
                    self.errors.push(
                        format!("{p}.offset"),
                        &f.value.offset.referenced,
                        format!(
                            "offset must be >= 0 m behind the head (got {})",
                            f.value.offset.value
                        ),
                        Some("a distance behind the first force, in m".into()),
                    );
                    continue;
                }
                if let (Some(offset), Some(force)) = (off, load) {
                    list.push(dynamics::PointForce { offset, force });
                }
            }
            if list.len() != forces.value.len() {
                return None;
            }
            let head = list.iter().map(|p| p.offset).fold(f64::INFINITY, f64::min);
            for p in &mut list {
                p.offset -= head;
            }
            list.sort_by(|a, b| a.offset.total_cmp(&b.offset));
            let total: f64 = list.iter().map(|p| p.force).sum();
            let description = format!(
                "{} forces, {} kN in all, {} m long",
                list.len(),
                format_sig(total / 1e3, 5),
                format_sig(list.last().map(|p| p.offset).unwrap_or(0.0), 5)
            );
            return Some(TrainSpec {
                load: dynamics::LoadTrain {
                    name,
                    forces: list,
                    patches: vec![],
                },
                description,
                characteristic_lengths: vec![],
                uniform_load: None,
            });
        }
        let need = |v: &mut Self, f: &Option<S<Scalar>>, field: &str| {
            if f.is_none() {
                v.errors.push(
                    format!("{path}.{field}"),
                    loc,
                    format!("missing field `{field}`"),
                    Some(
                        "cars, car_length, car_load (or car_mass) and forces_per_car, or a `forces` list"
                            .into(),
                    ),
                );
            }
        };
        need(self, &m.cars, "cars");
        need(self, &m.car_length, "car_length");
        if m.car_load.is_none() && m.car_mass.is_none() {
            need(self, &m.car_load, "car_load");
        }
        if let (Some(_), Some(cm)) = (&m.car_load, &m.car_mass) {
            self.errors.push(
                format!("{path}.car_mass"),
                &cm.referenced,
                "both `car_load` and `car_mass` are given",
                Some("either car_load (kN) or car_mass (t)".into()),
            );
            return None;
        }
        let cars = m
            .cars
            .as_ref()
            .and_then(|c| self.count(c, &format!("{path}.cars"), 1, 1000));
        let car_length = m
            .car_length
            .as_ref()
            .and_then(|c| self.positive(c, &format!("{path}.car_length"), Dimension::Length));
        let car_load = match (&m.car_load, &m.car_mass) {
            (Some(l), _) => self.positive(l, &format!("{path}.car_load"), Dimension::Force),
            (None, Some(cm)) => self
                .positive(cm, &format!("{path}.car_mass"), Dimension::Mass)
                .map(|mass| mass * units::G),
            _ => None,
        };
        let per_car = match &m.forces_per_car {
            None => {
                self.record(
                    &format!("{path}.forces_per_car"),
                    DEFAULT_FORCES_PER_CAR.to_string(),
                    true,
                );
                Some(Some(DEFAULT_FORCES_PER_CAR))
            }
            Some(s) if matches!(&s.value, Scalar::Text(t) if t == "distributed") => {
                self.record(
                    &format!("{path}.forces_per_car"),
                    "distributed".into(),
                    false,
                );
                Some(None)
            }
            Some(s) => match &s.value {
                Scalar::Number(_) => self
                    .count(s, &format!("{path}.forces_per_car"), 1, 1000)
                    .map(Some),
                Scalar::Text(t) => {
                    self.errors.push(
                        format!("{path}.forces_per_car"),
                        &s.referenced,
                        format!("`{t}` is neither a count nor `distributed`"),
                        Some(
                            "a whole number of forces per car (1 to 1000) or `distributed`".into(),
                        ),
                    );
                    None
                }
            },
        };
        let (cars, car_length, car_load, per_car) = (cars?, car_length?, car_load?, per_car?);
        if cars as f64 * car_length > MAX_TRAIN_LENGTH * (1.0 + 1e-12)
            && let Some(c) = &m.car_length
        {
            self.errors.push(
                format!("{path}.car_length"),
                &c.referenced,
                format!(
                    "{cars} cars of {} m make a train {} km long, longer than the {} km guideway analyses",
                    format_sig(car_length, 6),
                    format_sig(cars as f64 * car_length / 1e3, 4),
                    format_sig(MAX_TRAIN_LENGTH / 1e3, 3)
                ),
                Some(format!(
                    "a train up to {} km long (cars × car_length)",
                    format_sig(MAX_TRAIN_LENGTH / 1e3, 3)
                )),
            );
            return None;
        }
        let (load, description, mut lengths) = match per_car {
            Some(n) => (
                dynamics::LoadTrain::cars(&name, cars, car_length, car_load, n),
                format!(
                    "{cars} cars × {} m, {} kN per car, {n} equal forces per car",
                    format_sig(car_length, 6),
                    format_sig(car_load / 1e3, 5)
                ),
                vec![("car length".to_string(), car_length)],
            ),
            None => (
                dynamics::LoadTrain::distributed_cars(&name, cars, car_length, car_load),
                format!(
                    "{cars} cars × {} m, {} kN per car, uniformly distributed",
                    format_sig(car_length, 6),
                    format_sig(car_load / 1e3, 5)
                ),
                vec![("car length".to_string(), car_length)],
            ),
        };
        if let Some(n) = per_car
            && n > 1
        {
            lengths.push(("force spacing".to_string(), car_length / n as f64));
        }
        Some(TrainSpec {
            load,
            description,
            characteristic_lengths: lengths,
            uniform_load: Some(car_load / car_length),
        })
    }
}

/// Parses a trains file: one train mapping, or a list of them (the fields of a design's
/// `train:`). The shape is decided from the first line that holds YAML, so that errors inside
/// keep their own messages and locations.
fn parse_trains_file(text: &str) -> Result<Vec<S<RawTrain>>, serde_saphyr::Error> {
    let first = text
        .lines()
        .map(str::trim_start)
        .find(|l| !l.is_empty() && !l.starts_with('#') && !l.starts_with("---"));
    if first.is_some_and(|l| l.starts_with('-') || l.starts_with('[')) {
        serde_saphyr::from_str(text)
    } else {
        serde_saphyr::from_str::<S<RawTrain>>(text).map(|t| vec![t])
    }
}
