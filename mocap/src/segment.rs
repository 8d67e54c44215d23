//! Segment frames from marker positions: R_prox and R_dist of eqs. 1.10-1.15.
//!
//! The frames are built from what a motion-capture system records.
//! A segment frame is a rotation matrix whose columns are the segment's
//! unit axes i, j, k in lab (global) coordinates (eqs. 1.10, 1.11). Two
//! constructions are offered ([`Construction`]):
//!
//! - **Four markers** ([`Construction::AxisPoints`]): an origin O and one
//!   point on each of the segment's positive x, y and z axes (the virtual
//!   "bone" markers that Vicon's Plug-in Gait writes, `PELO`, `PELA`,
//!   `PELL`, `PELP` and so on). The three directions X - O, Y - O, Z - O are
//!   normalised and the frame is the rotation nearest to the matrix they
//!   form, in the Frobenius norm: the orthogonal factor of its polar
//!   decomposition ([`nearest_rotation`], nalgebra's
//!   SVD). Measured directions are orthogonal only to the precision they were
//!   stored with; the projection spreads that error evenly over the three
//!   axes instead of favouring one.
//! - **Three markers** ([`Construction::ThreePoints`]): an origin O, a point
//!   A on one chosen axis and a point P in the plane of that axis and a
//!   second chosen one, on that second axis's positive side. The chosen axis
//!   is e_a = (A - O) / |A - O|; the third axis is the normalised cross
//!   product of e_a and P - O (in the order that makes the frame
//!   right-handed); the second axis completes the frame by a further cross
//!   product. This is the construction of the usual biomechanics toolkits
//!   (an axis through two landmarks, a plane through a third).
//!
//! Nothing here panics on input: non-finite coordinates and coincident or
//! collinear markers are [`SegmentError`]s.

// `!(x > limit)` also refuses a NaN from overflowing coordinates.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use core::fmt;
use nalgebra::{Matrix3, Rotation3, Vector3};
use rotseq::{Axis, RotationError, nearest_rotation};

/// How a segment's frame is built from its markers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Construction {
    /// Four markers `[O, X, Y, Z]`: the origin and one point on each
    /// positive axis; the frame is the nearest rotation (polar
    /// decomposition) to the three normalised directions.
    AxisPoints,
    /// Three markers `[O, A, P]`: the origin, a point on the positive
    /// `axis`, and a point in the plane of `axis` and `plane`, on the
    /// positive side of `plane`; completed by cross products.
    ThreePoints {
        /// The axis that points from O towards A.
        axis: Axis,
        /// The second axis of the plane that contains P (different from
        /// `axis`).
        plane: Axis,
    },
}

impl Construction {
    /// How many markers the construction reads: 4 or 3.
    pub const fn marker_count(self) -> usize {
        match self {
            Construction::AxisPoints => 4,
            Construction::ThreePoints { .. } => 3,
        }
    }
}

/// Why a segment frame could not be built from its markers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SegmentError {
    /// The construction needs a different number of markers.
    MarkerCount {
        /// Markers the construction reads.
        expected: usize,
        /// Markers given.
        found: usize,
    },
    /// A coordinate is NaN or infinite (zero-based marker index).
    NonFinite {
        /// Index of the first such marker in the list given.
        marker: usize,
    },
    /// A marker coincides with the origin, so it gives no direction
    /// (zero-based marker index; the origin is 0).
    Coincident {
        /// Index of the marker that sits on the origin.
        marker: usize,
    },
    /// The markers are collinear (or the directions otherwise span less
    /// than a plane), so they fix no frame.
    Collinear,
    /// [`Construction::AxisPoints`] with directions far from perpendicular:
    /// some |cos| between two of them exceeds [`MAX_AXIS_COSINE`] (usually
    /// a mislabelled or swapped marker).
    NotPerpendicular {
        /// The largest |cos| between two of the three directions.
        cosine: f64,
    },
    /// [`Construction::AxisPoints`] whose directions form a left-handed
    /// triple (negative determinant): the x, y, z markers are swapped or
    /// mirrored, and no rotation is near them.
    LeftHanded,
    /// [`Construction::ThreePoints`] with the same axis twice.
    SameAxes {
        /// The axis given as both `axis` and `plane`.
        axis: Axis,
    },
    /// The projection onto the nearest rotation failed.
    Rotation(RotationError),
}

impl fmt::Display for SegmentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SegmentError::MarkerCount { expected, found } => write!(
                f,
                "a segment frame of this construction needs {expected} markers, {found} given"
            ),
            SegmentError::NonFinite { marker } => write!(
                f,
                "marker {} of the segment has a NaN or infinite coordinate",
                marker + 1
            ),
            SegmentError::Coincident { marker } => write!(
                f,
                "marker {} of the segment coincides with its origin (marker 1), so it gives no axis direction",
                marker + 1
            ),
            SegmentError::Collinear => f.write_str(
                "the segment's markers are collinear, so they fix no frame",
            ),
            SegmentError::NotPerpendicular { cosine } => write!(
                f,
                "the segment's axis markers are not perpendicular: two directions make an angle of {:.1} degrees (|cos| {cosine:.3} > {MAX_AXIS_COSINE}); is a marker mislabelled?",
                cosine.acos().to_degrees()
            ),
            SegmentError::LeftHanded => f.write_str(
                "the segment's x, y, z markers make a left-handed frame (are two of them swapped, or the side mirrored?)",
            ),
            SegmentError::SameAxes { axis } => write!(
                f,
                "the three-marker construction needs two different axes, got {axis:?} twice"
            ),
            SegmentError::Rotation(e) => write!(f, "segment frame: {e}"),
        }
    }
}

impl std::error::Error for SegmentError {}

impl From<RotationError> for SegmentError {
    fn from(e: RotationError) -> Self {
        SegmentError::Rotation(e)
    }
}

/// Why a segment's definition (the labels of its markers) is refused
/// before any frame is read: a frame built from it could never be right.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DefinitionError {
    /// The construction reads a different number of markers.
    MarkerCount {
        /// Markers the construction reads.
        expected: usize,
        /// Labels given.
        found: usize,
    },
    /// One label is given twice: the two markers coincide in every frame,
    /// so every frame would be refused (or, as an axis pair, collinear).
    RepeatedMarker {
        /// The label.
        label: String,
        /// Zero-based position of its first occurrence.
        first: usize,
        /// Zero-based position of its second occurrence.
        second: usize,
    },
}

impl fmt::Display for DefinitionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DefinitionError::MarkerCount { expected, found } => write!(
                f,
                "a segment frame of this construction needs {expected} markers, {found} given"
            ),
            DefinitionError::RepeatedMarker {
                label,
                first,
                second,
            } => write!(
                f,
                "marker `{label}` is named twice (markers {} and {}); the segment's frame needs different markers",
                first + 1,
                second + 1
            ),
        }
    }
}

impl std::error::Error for DefinitionError {}

/// Checks a segment's marker labels against its construction before any
/// frame is read: the right number of labels, no label twice (compared
/// exactly, after trimming surrounding whitespace). A repeated label would
/// make every frame coincident, so the whole trial would be refused frame
/// by frame; this names the mistake once instead.
///
/// ```
/// use rotseq_mocap::segment::{Construction, DefinitionError, check_definition};
///
/// assert!(check_definition(Construction::AxisPoints, &["PELO", "PELA", "PELL", "PELP"]).is_ok());
/// let e = check_definition(Construction::AxisPoints, &["PELO", "PELO", "PELL", "PELP"]);
/// assert_eq!(
///     e,
///     Err(DefinitionError::RepeatedMarker { label: "PELO".into(), first: 0, second: 1 })
/// );
/// ```
pub fn check_definition<S: AsRef<str>>(
    construction: Construction,
    labels: &[S],
) -> Result<(), DefinitionError> {
    let expected = construction.marker_count();
    if labels.len() != expected {
        return Err(DefinitionError::MarkerCount {
            expected,
            found: labels.len(),
        });
    }
    for (second, b) in labels.iter().enumerate() {
        let b = b.as_ref().trim();
        if let Some(first) = labels[..second].iter().position(|a| a.as_ref().trim() == b) {
            return Err(DefinitionError::RepeatedMarker {
                label: b.to_string(),
                first,
                second,
            });
        }
    }
    Ok(())
}

/// Relative size below which a direction or cross product counts as zero:
/// markers are at least millimetres apart on segments tens of centimetres
/// long, so this only catches genuinely coincident or collinear markers.
const DEGENERATE: f64 = 1e-9;

/// The largest |cos| accepted between two directions of
/// [`Construction::AxisPoints`]: 0.1, axes within about 5.7 degrees of
/// perpendicular. Bone markers written by a model are perpendicular to their
/// storage precision (1e-6 in the Plug-in Gait sample); a larger deviation
/// means the markers are not axis points.
pub const MAX_AXIS_COSINE: f64 = 0.1;

fn unit(v: Vector3<f64>, scale: f64, marker: usize) -> Result<Vector3<f64>, SegmentError> {
    let n = v.norm();
    if !(n > DEGENERATE * scale) {
        return Err(SegmentError::Coincident { marker });
    }
    Ok(v / n)
}

/// The segment frame (unit axes as columns, lab coordinates) of `markers`,
/// built by `construction`: see the [module documentation](self).
///
/// ```
/// use nalgebra::Vector3;
/// use rotseq::Axis;
/// use rotseq_mocap::segment::{Construction, segment_frame};
///
/// // A segment at (1, 2, 3) whose x axis points along the lab's y.
/// let o = Vector3::new(1.0, 2.0, 3.0);
/// let four = [o, o + Vector3::y(), o - Vector3::x(), o + Vector3::z()];
/// let r = segment_frame(Construction::AxisPoints, &four).unwrap();
/// assert!((r * Vector3::x() - Vector3::y()).norm() < 1e-15);
///
/// // The same frame from three markers: a point on x, a point in the x-y plane.
/// let three = [o, o + 2.0 * Vector3::y(), o + Vector3::new(-1.0, 5.0, 0.0)];
/// let c = Construction::ThreePoints { axis: Axis::X, plane: Axis::Y };
/// let r3 = segment_frame(c, &three).unwrap();
/// assert!((r3.matrix() - r.matrix()).abs().max() < 1e-15);
/// ```
pub fn segment_frame(
    construction: Construction,
    markers: &[Vector3<f64>],
) -> Result<Rotation3<f64>, SegmentError> {
    let expected = construction.marker_count();
    if markers.len() != expected {
        return Err(SegmentError::MarkerCount {
            expected,
            found: markers.len(),
        });
    }
    if let Some(marker) = markers
        .iter()
        .position(|m| m.iter().any(|x| !x.is_finite()))
    {
        return Err(SegmentError::NonFinite { marker });
    }
    let o = markers[0];
    // The segment's size, for a scale-free degeneracy test.
    let scale = markers
        .iter()
        .map(|m| (m - o).norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    match construction {
        Construction::AxisPoints => {
            let x = unit(markers[1] - o, scale, 1)?;
            let y = unit(markers[2] - o, scale, 2)?;
            let z = unit(markers[3] - o, scale, 3)?;
            let cosine = x.dot(&y).abs().max(y.dot(&z).abs()).max(z.dot(&x).abs());
            if !(cosine <= MAX_AXIS_COSINE) {
                return Err(SegmentError::NotPerpendicular { cosine });
            }
            let m = Matrix3::from_columns(&[x, y, z]);
            if !(m.determinant() > 0.0) {
                return Err(SegmentError::LeftHanded);
            }
            nearest_rotation(&m).map_err(|e| match e {
                RotationError::NotOrthonormal { .. } => SegmentError::Collinear,
                e => SegmentError::Rotation(e),
            })
        }
        Construction::ThreePoints { axis, plane } => {
            if axis == plane {
                return Err(SegmentError::SameAxes { axis });
            }
            let a = unit(markers[1] - o, scale, 1)?;
            let w = unit(markers[2] - o, scale, 2)?;
            let (ia, ib) = (axis as usize, plane as usize);
            let ic = 3 - ia - ib;
            // e_c = e_a x e_b when (a, b, c) is cyclic (x y z, y z x, z x y),
            // e_b x e_a otherwise; w stands in for e_b.
            let cyclic = (ia + 1) % 3 == ib;
            let c = if cyclic { a.cross(&w) } else { w.cross(&a) };
            let n = c.norm();
            if !(n > DEGENERATE) {
                return Err(SegmentError::Collinear);
            }
            let c = c / n;
            let b = if cyclic { c.cross(&a) } else { a.cross(&c) };
            let mut cols = [Vector3::zeros(); 3];
            cols[ia] = a;
            cols[ib] = b;
            cols[ic] = c;
            Ok(Rotation3::from_matrix_unchecked(Matrix3::from_columns(
                &cols,
            )))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotseq::{Angles, FrameIntrinsic, Sequence, Zxy};

    fn rotation() -> Matrix3<f64> {
        // Columns: the segment's axes in lab coordinates.
        Zxy::compose(FrameIntrinsic, Angles::new(0.3, -0.7, 2.1)).transpose()
    }

    #[test]
    fn three_markers_rebuild_the_frame_for_every_axis_pair() {
        let r = rotation();
        let o = Vector3::new(10.0, -20.0, 300.0);
        let axes = [Axis::X, Axis::Y, Axis::Z];
        for axis in axes {
            for plane in axes {
                if axis == plane {
                    continue;
                }
                let ea = r.column(axis as usize).into_owned();
                let eb = r.column(plane as usize).into_owned();
                let m = [o, o + 120.0 * ea, o + 40.0 * ea + 75.0 * eb];
                let got = segment_frame(Construction::ThreePoints { axis, plane }, &m).unwrap();
                assert!(
                    (got.matrix() - r).abs().max() < 1e-14,
                    "{axis:?} {plane:?}: {got}"
                );
                let e = segment_frame(Construction::ThreePoints { axis, plane: axis }, &m);
                assert_eq!(e, Err(SegmentError::SameAxes { axis }));
            }
        }
    }

    #[test]
    fn four_markers_are_projected_onto_the_nearest_rotation() {
        let r = rotation();
        let o = Vector3::new(1.0, 2.0, 3.0);
        let mut m = [
            o,
            o + 100.0 * r.column(0),
            o + 80.0 * r.column(1),
            o + 50.0 * r.column(2),
        ];
        m[1].x += 0.5; // a measured, slightly skewed marker
        let got = segment_frame(Construction::AxisPoints, &m).unwrap();
        let q = got.matrix();
        assert!((q.transpose() * q - Matrix3::identity()).abs().max() < 1e-14);
        assert!((q.determinant() - 1.0).abs() < 1e-14);
        assert!((q - r).abs().max() < 1e-2);
    }

    #[test]
    fn a_repeated_marker_is_refused_by_the_definition() {
        let four = Construction::AxisPoints;
        let three = Construction::ThreePoints {
            axis: Axis::Z,
            plane: Axis::X,
        };
        assert_eq!(check_definition(four, &["O", "X", "Y", "Z"]), Ok(()));
        assert_eq!(check_definition(three, &["O", "A", "P"]), Ok(()));
        for (labels, label, first, second) in [
            (vec!["PELO", "PELO", "PELL", "PELP"], "PELO", 0, 1),
            (vec!["O", "X", "Y", " X"], "X", 1, 3),
            (vec!["O", "O", "O", "O"], "O", 0, 1),
        ] {
            let e = check_definition(four, &labels).unwrap_err();
            assert_eq!(
                e,
                DefinitionError::RepeatedMarker {
                    label: label.into(),
                    first,
                    second
                }
            );
            assert!(
                e.to_string()
                    .contains(&format!("marker `{label}` is named twice"))
            );
        }
        assert_eq!(
            check_definition(three, &["O", "A", "A"]),
            Err(DefinitionError::RepeatedMarker {
                label: "A".into(),
                first: 1,
                second: 2
            })
        );
        assert_eq!(
            check_definition(three, &["O", "A", "P", "Q"]),
            Err(DefinitionError::MarkerCount {
                expected: 3,
                found: 4
            })
        );
        // Labels that differ only in case are different labels here (the
        // reader resolves case-folded matches itself).
        assert_eq!(check_definition(four, &["O", "X", "Y", "x"]), Ok(()));
    }

    #[test]
    fn degenerate_markers_are_errors() {
        let o = Vector3::zeros();
        let (x, y, z) = (Vector3::x(), Vector3::y(), Vector3::z());
        let four = Construction::AxisPoints;
        let three = Construction::ThreePoints {
            axis: Axis::X,
            plane: Axis::Y,
        };
        assert_eq!(
            segment_frame(four, &[o, x, y]),
            Err(SegmentError::MarkerCount {
                expected: 4,
                found: 3
            })
        );
        assert_eq!(
            segment_frame(four, &[o, x, o, z]),
            Err(SegmentError::Coincident { marker: 2 })
        );
        assert_eq!(
            segment_frame(four, &[o, x, y, Vector3::new(f64::NAN, 0.0, 0.0)]),
            Err(SegmentError::NonFinite { marker: 3 })
        );
        assert_eq!(
            segment_frame(four, &[o, x, z, y]),
            Err(SegmentError::LeftHanded)
        );
        assert!(matches!(
            segment_frame(four, &[o, x, x + y * 0.2, z]),
            Err(SegmentError::NotPerpendicular { .. })
        ));
        assert_eq!(
            segment_frame(three, &[o, x, 3.0 * x]),
            Err(SegmentError::Collinear)
        );
        for e in [
            SegmentError::Collinear,
            SegmentError::LeftHanded,
            SegmentError::Coincident { marker: 1 },
            SegmentError::NotPerpendicular { cosine: 0.2 },
        ] {
            assert!(!e.to_string().is_empty());
        }
    }
}
