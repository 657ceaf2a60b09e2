//! `guideway schema`: a JSON Schema (draft 2020-12) of the design file, for editors.

use super::{CliError, EXIT_PASS, emit};
use guideway::units::Dimension;
use serde_json::{Value, json};

/// A quantity: a bare number in SI base units, or a string with one of the accepted units.
fn quantity(d: Dimension, description: &str) -> Value {
    json!({
        "description": format!("{description} ({}; a bare number is {})", d.unit_list(), d.base_unit()),
        "oneOf": [
            {"type": "number"},
            {"type": "string", "pattern": r"^\s*[-+]?[0-9.]+([eE][-+]?[0-9]+)?\s*\S*\s*$"}
        ]
    })
}

fn object(props: Value, required: &[&str]) -> Value {
    json!({"type": "object", "additionalProperties": false, "properties": props, "required": required})
}

/// The schema as a JSON value.
pub fn design_schema() -> Value {
    use Dimension::*;
    let span = json!({"oneOf": [
        quantity(Length, "span length"),
        object(json!({
            "length": quantity(Length, "span length"),
            "ei": quantity(BendingStiffness, "bending stiffness of this span"),
            "mass": quantity(MassPerLength, "mass per length of this span"),
        }), &["length"])
    ]});
    let train = json!({"oneOf": [
        {"type": "string", "description": "a train of the library, such as hslm-a4 or maglev-hsm"},
        object(json!({
            "name": {"type": "string"},
            "cars": {"type": "integer", "minimum": 1},
            "car_length": quantity(Length, "length of one car"),
            "car_load": quantity(Force, "total load of one car"),
            "car_mass": quantity(Mass, "mass of one car (weight = mass × 9.80665 m/s^2)"),
            "forces_per_car": {"oneOf": [{"type": "integer", "minimum": 1}, {"const": "distributed"}],
                "description": "equal concentrated forces per car (default 4), or `distributed`"},
            "forces": {"type": "array", "items": object(json!({
                "offset": quantity(Length, "distance behind the first force"),
                "load": quantity(Force, "force"),
            }), &["offset", "load"])},
            "hslm-b": object(json!({
                "n": {"type": "integer", "minimum": 10, "maximum": 20,
                    "description": "HSLM-B's number of point forces N, read from EN 1991-2:2003 Figure 6.14 for the span"},
                "d": quantity(Length, "HSLM-B's spacing d, 2.5 m to 3.5 m, read from EN 1991-2:2003 Figure 6.14 for the span"),
            }), &["n", "d"]),
        }), &[])
    ]});
    let measured = json!({"oneOf": [
        {"type": ["number", "string"]},
        object(json!({"value": {"type": ["number", "string"]}, "source": {"type": "string"}}), &["value"])
    ]});
    json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "guideway design file",
        "type": "object",
        "additionalProperties": false,
        "required": ["bridge", "speeds"],
        "properties": {
            "project": object(json!({
                "name": {"type": "string"}, "id": {"type": "string"},
                "description": {"type": "string"}, "engineer": {"type": "string"}
            }), &[]),
            "document": object(json!({
                "number": {"type": ["string", "number"]}, "revision": {"type": ["string", "number"]},
                "client": {"type": "string"}, "structure": {"type": "string"},
                "stage": {"type": "string"},
                "prepared": object(json!({"name": {"type": "string"}, "date": {"type": ["string", "number"]}}), &[]),
                "checked": object(json!({"name": {"type": "string"}, "date": {"type": ["string", "number"]}}), &[]),
                "approved": object(json!({"name": {"type": "string"}, "date": {"type": ["string", "number"]}}), &[]),
                "history": {"type": "array", "items": object(json!({
                    "revision": {"type": ["string", "number"]}, "date": {"type": ["string", "number"]},
                    "description": {"type": "string"}
                }), &["revision"])}
            }), &[]),
            "bridge": object(json!({
                "name": {"type": "string"},
                "spans": {"type": "array", "minItems": 1, "items": span,
                    "description": "one span: simply supported; several: continuous on pinned supports"},
                "girders": {"type": "array", "minItems": 1, "description":
                    "in place of `spans`: a row of separate girders in the direction of travel (at most 200)",
                    "items": object(json!({
                        "spans": {"type": "array", "minItems": 1, "items": span.clone(),
                            "description": "the girder's spans: one, simply supported; several, continuous"},
                        "mass": quantity(MassPerLength, "mass per unit length (default: the bridge's)"),
                        "f1": quantity(Frequency, "first natural frequency (default: the bridge's)"),
                        "ei": quantity(BendingStiffness, "bending stiffness EI (default: the bridge's)"),
                        "damping": quantity(Ratio, "modal damping ratio (default: the bridge's)"),
                        "gap": quantity(Length, "clear gap to the next girder, 0 m to 10 m, default 0 m"),
                        "count": {"type": "integer", "minimum": 1, "description": "this girder so many times in a row"},
                    }), &["spans"])},
                "mass": quantity(MassPerLength, "mass per unit length"),
                "f1": quantity(Frequency, "first natural frequency; EI is derived from it"),
                "ei": quantity(BendingStiffness, "bending stiffness EI"),
                "damping": quantity(Ratio, "modal damping ratio, default 2 %"),
                "modes": {"oneOf": [
                    {"type": "integer", "minimum": 1},
                    object(json!({
                        "max_frequency": quantity(Frequency, "cut-off frequency, default 30 Hz"),
                        "count": {"type": "integer", "minimum": 1},
                        "min_count": {"type": "integer", "minimum": 1}
                    }), &[])
                ]},
                "evaluation_points": {"type": "array", "items": quantity(Length, "distance from the left abutment")},
                "type": {"enum": ["steel_composite", "prestressed_concrete", "reinforced_concrete", "filler_beam"]},
                "track": {"enum": ["ballasted", "direct_fastening"]},
            }), &[]),
            "train": train.clone(),
            "trains": {"oneOf": [{"type": "string"}, {"type": "array", "items": train}]},
            "speeds": object(json!({
                "design": quantity(Speed, "design (line) speed"),
                "sweep": object(json!({
                    "from": quantity(Speed, "first speed"),
                    "to": quantity(Speed, "last speed"),
                    "step": quantity(Speed, "speed step"),
                }), &["from", "to", "step"]),
            }), &["design"]),
            "rules": {"type": "string", "description": "a shipped rule set id or a path to a rules file"},
            "analysis": object(json!({
                "time_step": quantity(Time, "fixed time step instead of the automatic one"),
                "samples_per_period": {"type": "integer", "minimum": 4},
                "free_vibration_periods": {"type": "number", "minimum": 0},
            }), &[]),
            "measurements": object(json!({
                "f1": measured.clone(),
                "damping": measured,
                "peaks": {"type": "array", "items": object(json!({
                    "speed": quantity(Speed, "train speed of the measurement"),
                    "point": {"type": "integer", "minimum": 1},
                    "deflection": quantity(Length, "measured peak deflection"),
                    "acceleration": quantity(Acceleration, "measured peak acceleration"),
                    "source": {"type": "string"},
                    "history": {"type": "string", "description": "CSV time history"},
                }), &["speed"])},
                "ratio_band": object(json!({
                    "low": {"description": "lowest measured / computed ratio taken as agreement (default 0.8)", "oneOf": [{"type": "number", "exclusiveMinimum": 0}, {"type": "string"}]},
                    "high": {"description": "highest measured / computed ratio taken as agreement (default 1.25)", "oneOf": [{"type": "number", "exclusiveMinimum": 0}, {"type": "string"}]},
                }), &["low", "high"]),
            }), &[]),
            "variants": {
                "description": "alternatives for `guideway compare`: field path -> list of values (every combination), or a list of {name, set: {path: value}}; `check` ignores them",
                "oneOf": [
                    {"type": "object", "additionalProperties": {"type": "array", "minItems": 1}},
                    {"type": "array", "minItems": 1, "items": object(json!({
                        "name": {"type": "string"},
                        "set": {"type": "object", "minProperties": 1},
                    }), &["set"])}
                ]
            },
        }
    })
}

pub fn run() -> Result<i32, CliError> {
    let mut s = serde_json::to_string_pretty(&design_schema()).unwrap_or_default();
    s.push('\n');
    emit(None, &s)?;
    Ok(EXIT_PASS)
}
