//! What a front end asks of a trial: the joint's two sides, the convention the angles are reported in, and the trial options, parsed from the strings a user types.
//!
//! A [`JointRequest`] is built once from a front end's arguments and run
//! once by [`crate::pipeline::run`]. The parsers take the strings as the
//! command line and the Python package receive them (`PELO,PELA,PELL,PELP`,
//! `z,x`, `lab`, `pig-right-hip`, `ZXY`), so both accept and refuse the
//! same input; their errors are typed and say which argument was wrong in
//! the caller's own spelling ([`ArgNames`]).

use crate::frames::Reference;
use crate::presets::{Measure, Preset};
use crate::segment::{Construction, DefinitionError, check_definition};
use crate::trial::{Segment, Side};
use rotseq::{Axis, ParseSequenceError, SequenceKind};
use std::fmt;

/// How a front end spells the arguments a message names: `--proximal` on
/// the command line, `proximal=` in Python. [`ArgNames::RUST`] (the
/// fields' own names) is what `Display` uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArgNames {
    /// The proximal markers (or reference frame).
    pub proximal: &'static str,
    /// The proximal segment's three-marker axes.
    pub proximal_axes: &'static str,
    /// The distal markers.
    pub distal: &'static str,
    /// The distal segment's three-marker axes.
    pub distal_axes: &'static str,
    /// Strict segment frames.
    pub strict: &'static str,
    /// The joint angular velocity.
    pub velocity: &'static str,
    /// The frame rate a trial without times needs (with its value).
    pub rate: &'static str,
}

impl ArgNames {
    /// The names of [`JointRequest`]'s fields.
    pub const RUST: ArgNames = ArgNames {
        proximal: "proximal",
        proximal_axes: "proximal_axes",
        distal: "distal",
        distal_axes: "distal_axes",
        strict: "strict",
        velocity: "velocity",
        rate: "a rate",
    };

    /// The markers argument of `side`.
    pub fn markers(&self, side: Side) -> &'static str {
        match side {
            Side::Proximal => self.proximal,
            Side::Distal => self.distal,
        }
    }

    /// The axes argument of `side`.
    pub fn axes(&self, side: Side) -> &'static str {
        match side {
            Side::Proximal => self.proximal_axes,
            Side::Distal => self.distal_axes,
        }
    }
}

/// What the proximal side of a joint is: a segment of markers, or a
/// reference frame.
#[derive(Clone, Debug, PartialEq)]
pub enum Proximal {
    /// Markers O,X,Y,Z or O,A,P.
    Segment(Segment),
    /// The lab axes or the walking direction.
    Reference(Reference),
}

impl Proximal {
    /// The reference frame `name` names (`lab`, `progression`; spaces
    /// around it ignored), if it names one.
    pub fn reference(name: &str) -> Option<Reference> {
        match name.trim() {
            "lab" => Some(Reference::Lab),
            "progression" => Some(Reference::Progression),
            _ => None,
        }
    }

    /// `lab`, `progression`, or a segment's markers with its axes (as
    /// [`parse_segment`]).
    ///
    /// # Errors
    /// [`SpecError`]: axes given with a reference frame, or the segment's.
    pub fn parse(markers: &str, axes: Option<&str>) -> Result<Proximal, SpecError> {
        match Proximal::reference(markers) {
            Some(_) if axes.is_some() => Err(SpecError::AxesForReference {
                name: markers.trim().to_string(),
            }),
            Some(r) => Ok(Proximal::Reference(r)),
            None => parse_segment(Side::Proximal, markers, axes).map(Proximal::Segment),
        }
    }

    /// The markers the proximal side needs read.
    pub fn markers(&self) -> &[String] {
        match self {
            Proximal::Segment(s) => &s.markers,
            Proximal::Reference(_) => &[],
        }
    }
}

/// Why a segment's strings name no segment.
#[derive(Clone, Debug, PartialEq)]
pub enum SpecError {
    /// A marker name in the list is empty.
    EmptyName {
        /// The segment.
        side: Side,
        /// The list as given.
        markers: String,
    },
    /// Neither three nor four markers.
    Count {
        /// The segment.
        side: Side,
        /// How many.
        count: usize,
    },
    /// Axes given with four markers.
    AxesWithFour {
        /// The segment.
        side: Side,
    },
    /// Three markers without axes.
    NoAxes {
        /// The segment.
        side: Side,
    },
    /// The axes are not two of x, y, z.
    BadAxes {
        /// The segment.
        side: Side,
        /// The axes as given.
        axes: String,
    },
    /// The two axes are the same.
    SameAxes {
        /// The segment.
        side: Side,
        /// The axes as given.
        axes: String,
    },
    /// A label named twice ([`check_definition`]).
    Definition {
        /// The segment.
        side: Side,
        /// Its labels.
        markers: Vec<String>,
        /// What was wrong.
        error: DefinitionError,
    },
    /// Axes given with `lab` or `progression`.
    AxesForReference {
        /// The reference frame's name.
        name: String,
    },
}

impl SpecError {
    /// The message, one line, naming the arguments as `names` spells them.
    pub fn message(&self, names: &ArgNames) -> String {
        match self {
            SpecError::EmptyName { side, markers } => format!(
                "{} `{markers}`: an empty marker name; give O,X,Y,Z or O,A,P",
                names.markers(*side)
            ),
            SpecError::Count { side, count } => format!(
                "{} names {count} marker(s); give four (O,X,Y,Z) or three (O,A,P with {})",
                names.markers(*side),
                names.axes(*side)
            ),
            SpecError::AxesWithFour { side } => format!(
                "{} is for three-marker segments; {} names four markers (O,X,Y,Z)",
                names.axes(*side),
                names.markers(*side)
            ),
            SpecError::NoAxes { side } => format!(
                "{} names three markers (O,A,P): say which axis A lies on and which plane P lies in with {} AXIS,PLANE, e.g. `z,x`",
                names.markers(*side),
                names.axes(*side)
            ),
            SpecError::BadAxes { side, axes } => format!(
                "{} `{axes}`: expected two of x, y, z, like `z,x`",
                names.axes(*side)
            ),
            SpecError::SameAxes { side, axes } => {
                format!("{} `{axes}`: the two axes must differ", names.axes(*side))
            }
            SpecError::Definition {
                side,
                markers,
                error,
            } => format!(
                "{side} segment ({} {}): {error}",
                names.markers(*side),
                markers.join(",")
            ),
            SpecError::AxesForReference { name } => format!(
                "{} is for a three-marker segment; {} {name} is a reference frame",
                names.proximal_axes, names.proximal
            ),
        }
    }
}

impl fmt::Display for SpecError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message(&ArgNames::RUST))
    }
}

impl std::error::Error for SpecError {}

fn axis(s: &str) -> Option<Axis> {
    match s.trim() {
        "x" | "X" => Some(Axis::X),
        "y" | "Y" => Some(Axis::Y),
        "z" | "Z" => Some(Axis::Z),
        _ => None,
    }
}

/// A segment from its comma-separated markers (`O,X,Y,Z`, or `O,A,P` with
/// `axes` `AXIS,PLANE` such as `z,x`; spaces around names ignored).
///
/// # Errors
/// [`SpecError`]: an empty name, a count other than three or four, axes
/// missing for three markers or given for four, axes that are not two
/// different ones of x, y, z, a label named twice.
///
/// ```
/// use rotseq_mocap::request::parse_segment;
/// use rotseq_mocap::trial::Side;
/// use rotseq_mocap::Construction;
/// use rotseq::Axis;
///
/// let s = parse_segment(Side::Distal, "RFEO, RFEA,RFEL", Some("z,x"))?;
/// assert_eq!(s.markers, ["RFEO", "RFEA", "RFEL"]);
/// assert_eq!(s.construction, Construction::ThreePoints { axis: Axis::Z, plane: Axis::X });
/// assert!(parse_segment(Side::Distal, "A,B,C", None).is_err());
/// # Ok::<(), rotseq_mocap::request::SpecError>(())
/// ```
pub fn parse_segment(side: Side, markers: &str, axes: Option<&str>) -> Result<Segment, SpecError> {
    let list: Vec<String> = markers.split(',').map(|m| m.trim().to_string()).collect();
    if list.iter().any(String::is_empty) {
        return Err(SpecError::EmptyName {
            side,
            markers: markers.to_string(),
        });
    }
    let construction = match (list.len(), axes) {
        (4, None) => Construction::AxisPoints,
        (4, Some(_)) => return Err(SpecError::AxesWithFour { side }),
        (3, None) => return Err(SpecError::NoAxes { side }),
        (3, Some(a)) => {
            let bad = || SpecError::BadAxes {
                side,
                axes: a.to_string(),
            };
            match a.split(',').collect::<Vec<_>>().as_slice() {
                [p, q] => match (axis(p), axis(q)) {
                    (Some(axis), Some(plane)) if axis != plane => {
                        Construction::ThreePoints { axis, plane }
                    }
                    (Some(_), Some(_)) => {
                        return Err(SpecError::SameAxes {
                            side,
                            axes: a.to_string(),
                        });
                    }
                    _ => return Err(bad()),
                },
                _ => return Err(bad()),
            }
        }
        (count, _) => return Err(SpecError::Count { side, count }),
    };
    // A label twice fixes no frame in any row: refused before anything is read.
    check_definition(construction, &list).map_err(|error| SpecError::Definition {
        side,
        markers: list.clone(),
        error,
    })?;
    Ok(Segment {
        markers: list,
        construction,
    })
}

/// What the angles are called and how they are reported: the sequence
/// T_c is decomposed in (frame/intrinsic), the names of a1, a2, a3 and
/// how each reported component comes from them
/// ([`crate::presets::map_angles`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Convention {
    /// The sequence.
    pub kind: SequenceKind,
    /// Names of a1, a2, a3 (the column names, in reported order by
    /// [`Convention::order`]).
    pub names: [String; 3],
    /// Multiplies the angle a reported component comes from.
    pub signs: [f64; 3],
    /// Which of a1, a2, a3 each reported component comes from.
    pub order: [usize; 3],
    /// Added to each reported component, degrees.
    pub offsets: [f64; 3],
    /// What a1, a2, a3 are.
    pub measure: Measure,
    /// The preset the convention comes from, if any.
    pub preset: Option<Preset>,
}

/// Why [`Convention::parse`] found no convention.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ConventionError {
    /// No preset of that name.
    UnknownPreset {
        /// The name as given.
        name: String,
    },
    /// The sequence string names no sequence.
    Sequence(ParseSequenceError),
    /// Neither a preset nor a sequence.
    Neither,
}

impl fmt::Display for ConventionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConventionError::UnknownPreset { name } => {
                let names: Vec<&str> = Preset::ALL.iter().map(|p| p.name).collect();
                write!(f, "unknown preset `{name}`; presets: {}", names.join(", "))
            }
            ConventionError::Sequence(e) => e.fmt(f),
            ConventionError::Neither => f.write_str("give a preset or a sequence"),
        }
    }
}

impl std::error::Error for ConventionError {}

impl Convention {
    /// A preset's sequence, angle names and signs.
    pub fn of_preset(p: Preset) -> Convention {
        Convention {
            kind: p.kind,
            names: p.angle_names.map(str::to_string),
            signs: p.signs,
            order: p.order,
            offsets: p.offsets,
            measure: p.measure,
            preset: Some(p),
        }
    }

    /// A bare sequence: angles `a1`, `a2`, `a3`, signs +1.
    pub fn of_sequence(kind: SequenceKind) -> Convention {
        Convention {
            kind,
            names: ["a1", "a2", "a3"].map(str::to_string),
            signs: [1.0; 3],
            order: [0, 1, 2],
            offsets: [0.0; 3],
            measure: Measure::Decomposition,
            preset: None,
        }
    }

    /// The preset called `preset` (any case) if given, else the sequence
    /// `sequence` (`ZXY`, `yxy`, `Z-X-Y`).
    ///
    /// # Errors
    /// An unknown preset (the message lists them), a string that names no
    /// sequence, or neither given.
    ///
    /// ```
    /// use rotseq_mocap::request::Convention;
    /// let c = Convention::parse(Some("pig-left-hip"), None)?;
    /// assert_eq!(c.signs, [-1.0, -1.0, -1.0]);
    /// assert_eq!(Convention::parse(None, Some("zxy"))?.names, ["a1", "a2", "a3"]);
    /// # Ok::<(), rotseq_mocap::request::ConventionError>(())
    /// ```
    pub fn parse(
        preset: Option<&str>,
        sequence: Option<&str>,
    ) -> Result<Convention, ConventionError> {
        match (preset, sequence) {
            (Some(name), _) => Preset::find(name)
                .map(Convention::of_preset)
                .ok_or_else(|| ConventionError::UnknownPreset {
                    name: name.to_string(),
                }),
            (None, Some(seq)) => seq
                .parse::<SequenceKind>()
                .map(Convention::of_sequence)
                .map_err(ConventionError::Sequence),
            (None, None) => Err(ConventionError::Neither),
        }
    }

    /// The names of the reported components, in reported order.
    pub fn reported_names(&self) -> [String; 3] {
        self.order.map(|k| self.names[k].clone())
    }

    /// Whether the reported components are a1, a2, a3 with signs alone.
    pub fn is_plain(&self) -> bool {
        self.order == [0, 1, 2]
            && self.offsets == [0.0; 3]
            && self.measure == Measure::Decomposition
    }

    /// The reported angles of raw `[a1, a2, a3]` (radians) and T_c
    /// (row-major; [`Measure::ZAxes`] reads its (3, 3) entry): in degrees
    /// when `degrees`, then mapped ([`crate::presets::map_angles`]),
    /// wrapped into (-180, 180] when `wrapped`.
    pub fn report(
        &self,
        angles: &rotseq::Angles<f64>,
        t_c: &[[f64; 3]; 3],
        degrees: bool,
        wrapped: bool,
    ) -> [f64; 3] {
        let raw = match self.measure {
            Measure::Decomposition => angles.to_array(),
            Measure::ZAxes => [t_c[2][2].clamp(-1.0, 1.0).acos(), 0.0, 0.0],
        };
        let raw = if degrees {
            raw.map(f64::to_degrees)
        } else {
            raw
        };
        crate::presets::map_angles(
            &self.signs,
            &self.order,
            &self.offsets,
            raw,
            degrees,
            wrapped,
        )
    }
}

/// One joint-angle computation over a trial: what [`crate::pipeline::run`]
/// is asked. Built once from a front end's arguments.
#[derive(Clone, Debug, PartialEq)]
pub struct JointRequest {
    /// The proximal side (R_prox of T_c = R_dist^T R_prox).
    pub proximal: Proximal,
    /// The distal segment.
    pub distal: Segment,
    /// Sequence, names and signs.
    pub convention: Convention,
    /// Report angles (and velocities) in degrees (per second) instead of
    /// radians.
    pub degrees: bool,
    /// Each frame's solution nearest the previous present frame's
    /// (`rotseq::continuity::make_continuous_trial`).
    pub continuous: bool,
    /// Add the joint angular velocity ([`crate::velocity`]).
    pub velocity: bool,
    /// A frame whose markers fix no segment frame is an error, not a
    /// missing row.
    pub strict: bool,
}

impl JointRequest {
    /// A request with every option off (radians, canonical angles, no
    /// velocity, lenient segment frames).
    pub fn new(convention: Convention, proximal: Proximal, distal: Segment) -> JointRequest {
        JointRequest {
            proximal,
            distal,
            convention,
            degrees: false,
            continuous: false,
            velocity: false,
            strict: false,
        }
    }

    /// The labels the trial must be read with ([`crate::markers::load`]):
    /// the proximal markers, then the distal ones.
    pub fn markers(&self) -> Vec<String> {
        self.proximal
            .markers()
            .iter()
            .chain(&self.distal.markers)
            .cloned()
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_strings() {
        let s = parse_segment(Side::Proximal, "A, B,C,D", None).unwrap();
        assert_eq!(s.markers, ["A", "B", "C", "D"]);
        assert_eq!(s.construction, Construction::AxisPoints);
        for (m, a) in [
            ("A,B,C", None),
            ("A,B,C,D", Some("x,y")),
            ("A,B", None),
            ("A,,C,D", None),
            ("A,B,C", Some("x,x")),
            ("A,B,C", Some("x")),
            ("A,B,C", Some("w,x")),
            ("A,B,A,D", None),
            ("A,B,B", Some("z,x")),
        ] {
            assert!(parse_segment(Side::Distal, m, a).is_err(), "{m} {a:?}");
        }
        assert_eq!(
            Proximal::parse(" lab", None).unwrap(),
            Proximal::Reference(Reference::Lab)
        );
        let e = Proximal::parse("progression", Some("z,x")).unwrap_err();
        assert_eq!(
            e.to_string(),
            "proximal_axes is for a three-marker segment; proximal progression is a reference frame"
        );
        let e = parse_segment(Side::Distal, "A,B,C", None).unwrap_err();
        let cli = ArgNames {
            distal: "--distal",
            distal_axes: "--distal-axes",
            ..ArgNames::RUST
        };
        assert_eq!(
            e.message(&cli),
            "--distal names three markers (O,A,P): say which axis A lies on and which plane P lies in with --distal-axes AXIS,PLANE, e.g. `z,x`"
        );
    }

    #[test]
    fn conventions() {
        let c = Convention::parse(Some("PIG-right-hip"), Some("XYZ")).unwrap();
        assert_eq!(c.preset.unwrap().name, "pig-right-hip");
        let a = rotseq::Angles::new(0.5, -0.25, 1.0);
        let i = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert_eq!(c.report(&a, &i, false, true), [-0.5, -0.25, 1.0]);
        // The ankle: x = -a1 - 90, y = a3, z = a2, wrapped into (-180, 180].
        let c = Convention::parse(Some("pig-right-ankle"), None).unwrap();
        let a = rotseq::Angles::new(100f64.to_radians(), 0.25, -0.5);
        let r = c.report(&a, &i, true, true);
        assert!((r[0] - 170.0).abs() < 1e-12, "{r:?}");
        assert_eq!([r[1], r[2]], [-0.5f64.to_degrees(), 0.25f64.to_degrees()]);
        assert!((c.report(&a, &i, true, false)[0] + 190.0).abs() < 1e-12);
        assert_eq!(
            c.reported_names(),
            ["dorsiflexion", "inversion", "rotation"]
        );
        assert!(
            Convention::parse(Some("nosuch"), None)
                .unwrap_err()
                .to_string()
                .starts_with("unknown preset `nosuch`; presets: hip, knee,")
        );
        assert!(matches!(
            Convention::parse(None, Some("XXY")),
            Err(ConventionError::Sequence(_))
        ));
    }
}
