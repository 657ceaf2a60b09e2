//! The raw serde mirror of the design file: exactly what the YAML says, with the source
//! location of every value, and nothing checked beyond the shape. Unknown and duplicate keys
//! are rejected here; [`super::validate`] turns this into the typed [`super::Design`].

use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use serde_saphyr::Spanned;
use std::fmt;

/// A scalar as written: a number (SI base units) or a string (a quantity with its unit, a
/// name, or a keyword such as `distributed`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Scalar {
    Number(f64),
    Text(String),
}

impl fmt::Display for Scalar {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Scalar::Number(v) => write!(f, "{v}"),
            Scalar::Text(s) => write!(f, "{s}"),
        }
    }
}

struct ScalarVisitor;

impl<'de> Visitor<'de> for ScalarVisitor {
    type Value = Scalar;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a number or a string such as \"25 m\"")
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Scalar, E> {
        Ok(Scalar::Number(v))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Scalar, E> {
        Ok(Scalar::Number(v as f64))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Scalar, E> {
        Ok(Scalar::Number(v as f64))
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Scalar, E> {
        Ok(Scalar::Text(v.to_string()))
    }
    fn visit_string<E: de::Error>(self, v: String) -> Result<Scalar, E> {
        Ok(Scalar::Text(v))
    }
}

impl<'de> Deserialize<'de> for Scalar {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ScalarVisitor)
    }
}

/// A value with its place in the file.
pub type S<T> = Spanned<T>;

/// Either a scalar (`train: hslm-a4`, `forces_per_car: distributed`, `spans: [25 m]`) or a
/// mapping with more detail. Deserialized by hand so that errors inside the mapping keep their
/// own messages and locations.
#[derive(Debug, Clone, PartialEq)]
pub enum ScalarOr<T> {
    Scalar(Scalar),
    Map(T),
}

struct ScalarOrVisitor<T>(std::marker::PhantomData<T>);

impl<'de, T: Deserialize<'de>> Visitor<'de> for ScalarOrVisitor<T> {
    type Value = ScalarOr<T>;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a value or a mapping")
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
        Ok(ScalarOr::Scalar(Scalar::Number(v)))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
        Ok(ScalarOr::Scalar(Scalar::Number(v as f64)))
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
        Ok(ScalarOr::Scalar(Scalar::Number(v as f64)))
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
        Ok(ScalarOr::Scalar(Scalar::Text(v.to_string())))
    }
    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
        T::deserialize(de::value::MapAccessDeserializer::new(map)).map(ScalarOr::Map)
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for ScalarOr<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ScalarOrVisitor(std::marker::PhantomData))
    }
}

/// A scalar or a list (`trains: hslm-a` or `trains: [hslm-a1, {cars: 5, ...}]`).
#[derive(Debug, Clone, PartialEq)]
pub enum ScalarOrList<T> {
    Scalar(Scalar),
    List(Vec<T>),
}

struct ScalarOrListVisitor<T>(std::marker::PhantomData<T>);

impl<'de, T: Deserialize<'de>> Visitor<'de> for ScalarOrListVisitor<T> {
    type Value = ScalarOrList<T>;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a name or a list")
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Self::Value, E> {
        Ok(ScalarOrList::Scalar(Scalar::Text(v.to_string())))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Self::Value, A::Error> {
        Vec::<T>::deserialize(de::value::SeqAccessDeserializer::new(seq)).map(ScalarOrList::List)
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for ScalarOrList<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ScalarOrListVisitor(std::marker::PhantomData))
    }
}

/// The whole design file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDesign {
    pub project: Option<RawProject>,
    pub bridge: S<RawBridge>,
    pub train: Option<S<ScalarOr<RawTrain>>>,
    pub trains: Option<S<ScalarOrList<S<ScalarOr<RawTrain>>>>>,
    pub speeds: S<RawSpeeds>,
    pub rules: Option<S<String>>,
    pub analysis: Option<S<RawAnalysis>>,
    pub measurements: Option<S<RawMeasurements>>,
    /// Alternatives for `guideway compare` (see [`RawVariants`]); the design itself, as
    /// `check` sees it, ignores them.
    pub variants: Option<S<RawVariants>>,
    /// Document control for the report (see [`RawDocument`]); no effect on the analysis.
    pub document: Option<S<RawDocument>>,
}

/// The optional `document:` section: document control printed in the report's title block.
/// Every field is optional; a missing signature prints as a blank to sign by hand.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawDocument {
    pub number: Option<S<Scalar>>,
    pub revision: Option<S<Scalar>>,
    pub client: Option<S<String>>,
    pub structure: Option<S<String>>,
    pub stage: Option<S<String>>,
    pub prepared: Option<S<RawSignature>>,
    pub checked: Option<S<RawSignature>>,
    pub approved: Option<S<RawSignature>>,
    pub history: Option<S<Vec<S<RawRevision>>>>,
}

/// A name and a date (`{name: A. Engineer, date: 2026-12-01}`); the date is kept as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSignature {
    pub name: Option<S<String>>,
    pub date: Option<S<Scalar>>,
}

/// One row of the revision history.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRevision {
    pub revision: S<Scalar>,
    pub date: Option<S<Scalar>>,
    pub description: Option<S<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawProject {
    pub name: Option<S<String>>,
    pub id: Option<S<String>>,
    pub description: Option<S<String>>,
    pub engineer: Option<S<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawBridge {
    pub name: Option<S<String>>,
    /// One girder's spans; or `girders` for a row of them.
    pub spans: Option<S<Vec<S<ScalarOr<RawSpan>>>>>,
    /// A row of separate girders in the direction of travel.
    pub girders: Option<S<Vec<S<RawGirder>>>>,
    pub mass: Option<S<Scalar>>,
    pub f1: Option<S<Scalar>>,
    pub ei: Option<S<Scalar>>,
    pub damping: Option<S<Scalar>>,
    pub modes: Option<S<ScalarOr<RawModes>>>,
    pub evaluation_points: Option<S<Vec<S<Scalar>>>>,
    /// Bridge type for code damping (`prestressed_concrete`, `reinforced_concrete`,
    /// `steel_composite`, `filler_beam`).
    #[serde(rename = "type")]
    pub kind: Option<S<String>>,
    /// Track form for acceleration limits (`ballasted` or `direct_fastening`).
    pub track: Option<S<String>>,
}

/// One girder of `bridge.girders`: its spans (one: simply supported; several: continuous) and
/// whatever of mass, EI or f1 and damping differs from the bridge's; the clear gap to the next
/// girder; `count` equal girders in a row.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawGirder {
    pub spans: S<Vec<S<ScalarOr<RawSpan>>>>,
    pub mass: Option<S<Scalar>>,
    pub f1: Option<S<Scalar>>,
    pub ei: Option<S<Scalar>>,
    pub damping: Option<S<Scalar>>,
    pub gap: Option<S<Scalar>>,
    pub count: Option<S<Scalar>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSpan {
    pub length: S<Scalar>,
    pub ei: Option<S<Scalar>>,
    pub mass: Option<S<Scalar>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawModes {
    pub max_frequency: Option<S<Scalar>>,
    pub count: Option<S<Scalar>>,
    pub min_count: Option<S<Scalar>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawTrain {
    pub name: Option<S<String>>,
    /// A library train to start from (`hslm-a4`, `maglev-hsm`).
    pub library: Option<S<String>>,
    pub cars: Option<S<Scalar>>,
    pub car_length: Option<S<Scalar>>,
    pub car_load: Option<S<Scalar>>,
    pub car_mass: Option<S<Scalar>>,
    pub forces_per_car: Option<S<Scalar>>,
    pub forces: Option<S<Vec<S<RawForce>>>>,
    /// HSLM-B of EN 1991-2:2003 6.4.6.1.1 with its N and d, read from Figure 6.14 by the
    /// designer (`{hslm-b: {n: 10, d: 3.5 m}}`); alone, no other train field beside it.
    #[serde(rename = "hslm-b")]
    pub hslm_b: Option<S<RawHslmB>>,
}

/// `hslm-b: {n, d}`: the number of point forces N and their spacing d of HSLM-B, as the
/// designer reads them from EN 1991-2:2003 Figure 6.14 for the span.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHslmB {
    pub n: Option<S<Scalar>>,
    pub d: Option<S<Scalar>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawForce {
    pub offset: S<Scalar>,
    pub load: S<Scalar>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSpeeds {
    pub design: S<Scalar>,
    pub sweep: Option<S<RawSweep>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSweep {
    pub from: S<Scalar>,
    pub to: S<Scalar>,
    pub step: S<Scalar>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAnalysis {
    pub time_step: Option<S<Scalar>>,
    pub samples_per_period: Option<S<Scalar>>,
    pub free_vibration_periods: Option<S<Scalar>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMeasurements {
    pub f1: Option<S<ScalarOr<RawMeasuredValue>>>,
    pub damping: Option<S<ScalarOr<RawMeasuredValue>>>,
    pub peaks: Option<S<Vec<S<RawMeasuredPeak>>>>,
    /// The band of measured / computed ratios taken as agreement: `{low: 0.8, high: 1.25}`.
    pub ratio_band: Option<S<RawRatioBand>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRatioBand {
    pub low: S<Scalar>,
    pub high: S<Scalar>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMeasuredValue {
    pub value: S<Scalar>,
    pub source: Option<S<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawMeasuredPeak {
    pub speed: S<Scalar>,
    pub point: Option<S<Scalar>>,
    pub deflection: Option<S<Scalar>>,
    pub acceleration: Option<S<Scalar>>,
    pub source: Option<S<String>>,
    pub history: Option<S<String>>,
}

/// A mapping whose keys keep their order and their place in the file.
#[derive(Debug, Clone, PartialEq)]
pub struct OrderedMap<V>(pub Vec<(Spanned<String>, V)>);

struct OrderedMapVisitor<V>(std::marker::PhantomData<V>);

impl<'de, V: Deserialize<'de>> Visitor<'de> for OrderedMapVisitor<V> {
    type Value = OrderedMap<V>;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a mapping from field paths (such as `bridge.spans`) to values")
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        let mut out = vec![];
        while let Some(k) = map.next_key::<Spanned<String>>()? {
            out.push((k, map.next_value::<V>()?));
        }
        Ok(OrderedMap(out))
    }
}

impl<'de, V: Deserialize<'de>> Deserialize<'de> for OrderedMap<V> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_map(OrderedMapVisitor(std::marker::PhantomData))
    }
}

/// The `variants:` section of a design file, as written. `guideway check` ignores it;
/// `guideway compare` checks the variants instead of the file as written.
///
/// ```yaml
/// variants:                       # every combination, like --vary
///   bridge.spans: [[20 m], [25 m], [31 m]]
///   bridge.damping: [1 %, 2 %]
/// ```
/// or a list, one variant per item, each changing any fields together:
/// ```yaml
/// variants:
///   - {name: two single spans, set: {bridge.spans: [25 m]}}
///   - {name: double span, set: {bridge.spans: [25 m, 25 m], bridge.f1: 6.77 Hz}}
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum RawVariants {
    Product(OrderedMap<Spanned<Vec<Value>>>),
    List(Vec<Spanned<RawVariant>>),
}

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawVariant {
    pub name: Option<Spanned<String>>,
    pub set: Spanned<OrderedMap<Value>>,
}

struct RawVariantsVisitor;

impl<'de> Visitor<'de> for RawVariantsVisitor {
    type Value = RawVariants;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a mapping from field paths to lists of values, or a list of {name, set}")
    }
    fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
        OrderedMap::deserialize(de::value::MapAccessDeserializer::new(map))
            .map(RawVariants::Product)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Self::Value, A::Error> {
        Vec::deserialize(de::value::SeqAccessDeserializer::new(seq)).map(RawVariants::List)
    }
}

impl<'de> Deserialize<'de> for RawVariants {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(RawVariantsVisitor)
    }
}
