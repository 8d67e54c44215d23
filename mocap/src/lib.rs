//! Joint angles from motion capture, on top of `rotseq`'s rotation sequences.
//!
//! The path from a motion-capture file to joint angles (eqs. 1.10-1.15 of
//! the reference notes (docs/CONVENTIONS.md) that `rotseq` follows):
//!
//! 1. [`markers`]: marker trajectories from C3D, TRC (OpenSim) or CSV
//!    files, with missing markers as `None`.
//! 2. [`segment`]: a segment frame R (the segment's unit axes i, j, k as
//!    columns, lab coordinates; eqs. 1.10, 1.11) from three or four of its
//!    markers.
//! 3. [`joint`]: the joint's frame rotation T_c = R_dist^T R_prox
//!    (eq. 1.15), decomposed frame/intrinsic in the chosen sequence, for one
//!    pair of frames or a whole trial.
//! 4. [`presets`]: the sequence, the angle names and the reported signs of
//!    the ISB recommendations (Wu et al. 2002, 2005) and of Vicon's Plug-in
//!    Gait.
//! 5. [`trial`]: steps 2 and 3 for every row of a trial read in step 1.
//! 6. [`opensim`]: the angles out as OpenSim motion (`.mot`) and storage
//!    (`.sto`) files.
//! 7. [`model`]: Vicon's Plug-in Gait, its 26 angle outputs at once, each
//!    one preset of step 4 run through the pipeline below.
//!
//! The front ends call one pipeline over those steps: a
//! [`request::JointRequest`] (parsed from the strings a user types: preset
//! or sequence, segment markers or `lab`/`progression`, degrees,
//! continuity, velocity, strict) run once by [`pipeline::run`], which
//! returns a [`pipeline::JointResult`] (raw decompositions, T_c, velocity,
//! refused frames; reported angles with the preset's signs, the summary
//! lines) with its CSV, JSON and MOT/STO writers.
//!
//! Conventions are `rotseq`'s (stated in the repository's
//! `docs/CONVENTIONS.md`): frame (passive) rotations, angles in radians and
//! in order of application (a1 about the first axis), Cardan a2 in
//! [-pi/2, pi/2] and Euler a2 in [0, pi], and at gimbal lock a3 = 0 with the
//! lock reported in [`rotseq::Decomposition::lock`]. Every function here
//! returns a typed error ([`SegmentError`], [`MarkerError`],
//! [`joint::TrialError`], [`trial::TrialAnglesError`],
//! [`opensim::OpenSimError`], [`rotseq::RotationError`]) rather than
//! panicking on bad input.
//!
//! # Example
//!
//! A hip angle from marker positions: pelvis and thigh frames from four
//! markers each (an origin and a point on each positive axis), then the ISB
//! hip sequence Z-X-Y.
//!
//! ```
//! use nalgebra::{Rotation3, Vector3};
//! use rotseq_mocap::joint::joint_angles;
//! use rotseq_mocap::presets::{IsbHip, IsbHipAngles};
//! use rotseq_mocap::{Construction, segment_frame};
//!
//! // Pelvis aligned with the lab; thigh flexed 30 degrees about the
//! // pelvis z axis. Markers in millimetres, lab coordinates.
//! let pelvis_o = Vector3::new(0.0, 0.0, 900.0);
//! let pelvis = [
//!     pelvis_o,
//!     pelvis_o + 100.0 * Vector3::x(),
//!     pelvis_o + 100.0 * Vector3::y(),
//!     pelvis_o + 100.0 * Vector3::z(),
//! ];
//! let flexed = Rotation3::from_axis_angle(&Vector3::z_axis(), 30f64.to_radians());
//! let thigh_o = Vector3::new(0.0, -80.0, 850.0);
//! let thigh = [
//!     thigh_o,
//!     thigh_o + 100.0 * (flexed * Vector3::x()),
//!     thigh_o + 100.0 * (flexed * Vector3::y()),
//!     thigh_o + 100.0 * (flexed * Vector3::z()),
//! ];
//!
//! let r_prox = segment_frame(Construction::AxisPoints, &pelvis)?;
//! let r_dist = segment_frame(Construction::AxisPoints, &thigh)?;
//! let hip = joint_angles::<IsbHip, f64>(r_prox.matrix(), r_dist.matrix())?;
//! let hip = IsbHipAngles::from(hip.angles);
//! assert!((hip.flexion_extension.to_degrees() - 30.0).abs() < 1e-9);
//! assert!(hip.adduction_abduction.abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! [`trial::trial_angles`] does the same for every frame of a C3D or CSV
//! file, and [`Preset::find`] picks a convention by name at run time.

pub mod compare;
pub mod frames;
pub mod joint;
pub mod markers;
pub mod model;
pub mod opensim;
pub mod pipeline;
pub mod presets;
pub mod request;
pub mod segment;
pub mod trial;
pub mod velocity;

pub use markers::{MarkerError, Trial};
pub use pipeline::{JointError, JointResult, run};
pub use presets::Preset;
pub use request::{Convention, JointRequest, Proximal};
pub use segment::{Construction, DefinitionError, SegmentError, check_definition, segment_frame};
