//! The four matrix forms of a sequence, chosen at compile time by a marker
//! type or at run time by the [`Form`] enum; both implement [`FormSpec`].
//!
//! | form | matrix |
//! |---|---|
//! | frame, intrinsic (default) | T = R3(a3) R2(a2) R1(a1) (eq. 1.9 for XYZ; what motion capture measures, eq. 1.15) |
//! | frame, extrinsic | T = R1(a1) R2(a2) R3(a3) |
//! | vector, intrinsic | A = V1(a1) V2(a2) V3(a3) (SciPy `from_euler("XYZ", ...)`) |
//! | vector, extrinsic | A = V3(a3) V2(a2) V1(a1) (SciPy `from_euler("xyz", ...)`) |
//!
//! R are frame (passive) rotations, eqs. 1.6-1.8; V = R^T are vector
//! (active) rotations.

use crate::{
    AngleRates, Angles, AngularAcceleration, AngularVelocity, Decomposition, RatesError, Real,
    Sequence,
};
use core::fmt;
use core::str::FromStr;

/// A matrix form, chosen at run time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Form {
    /// T = R3(a3) R2(a2) R1(a1).
    #[default]
    FrameIntrinsic,
    /// T = R1(a1) R2(a2) R3(a3).
    FrameExtrinsic,
    /// A = V1(a1) V2(a2) V3(a3).
    VectorIntrinsic,
    /// A = V3(a3) V2(a2) V1(a1).
    VectorExtrinsic,
}

impl Form {
    /// All four, in the order of every listing.
    pub const ALL: [Form; 4] = [
        Form::FrameIntrinsic,
        Form::FrameExtrinsic,
        Form::VectorIntrinsic,
        Form::VectorExtrinsic,
    ];

    /// From the two flags of the command line: `--vector`, `--extrinsic`.
    pub const fn from_flags(vector: bool, extrinsic: bool) -> Form {
        match (vector, extrinsic) {
            (false, false) => Form::FrameIntrinsic,
            (false, true) => Form::FrameExtrinsic,
            (true, false) => Form::VectorIntrinsic,
            (true, true) => Form::VectorExtrinsic,
        }
    }

    /// The form whose matrix, for the same sequence and angles, is the
    /// transpose of this one's: frame intrinsic T = R3 R2 R1 is the
    /// transpose of vector intrinsic A = V1 V2 V3 (V = R^T), and frame
    /// extrinsic that of vector extrinsic. So decomposing M^T in
    /// `form.transposed()` gives the angles of M in `form`: how a
    /// column-major matrix is decomposed without a copy.
    pub const fn transposed(self) -> Form {
        match self {
            Form::FrameIntrinsic => Form::VectorIntrinsic,
            Form::FrameExtrinsic => Form::VectorExtrinsic,
            Form::VectorIntrinsic => Form::FrameIntrinsic,
            Form::VectorExtrinsic => Form::FrameExtrinsic,
        }
    }

    /// Whether the matrix rotates vectors (active) rather than frames.
    pub const fn is_vector(self) -> bool {
        matches!(self, Form::VectorIntrinsic | Form::VectorExtrinsic)
    }

    /// Whether the angles are about the fixed axes (extrinsic).
    pub const fn is_extrinsic(self) -> bool {
        matches!(self, Form::FrameExtrinsic | Form::VectorExtrinsic)
    }

    /// Position in [`Form::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// `frame-intrinsic` and so on.
    pub const fn name(self) -> &'static str {
        match self {
            Form::FrameIntrinsic => "frame-intrinsic",
            Form::FrameExtrinsic => "frame-extrinsic",
            Form::VectorIntrinsic => "vector-intrinsic",
            Form::VectorExtrinsic => "vector-extrinsic",
        }
    }
}

impl fmt::Display for Form {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A string that names no form.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParseFormError(String);

impl fmt::Display for ParseFormError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let t = self.0.trim();
        let hint = if t.is_empty() {
            "it is empty"
        } else {
            let n = normalise(t);
            match (
                n.contains("frame") || n.contains("vector"),
                n.contains("intrinsic") || n.contains("extrinsic"),
            ) {
                (true, false) => "it does not say intrinsic or extrinsic",
                (false, true) => "it does not say frame or vector",
                _ => "no form has that name",
            }
        };
        write!(
            f,
            "unknown form `{}`: {hint}; expected frame-intrinsic, frame-extrinsic, vector-intrinsic or vector-extrinsic (or FrameIntrinsic ...)",
            self.0
        )
    }
}

impl std::error::Error for ParseFormError {}

/// Lower case without separators: `frame-intrinsic`, `FrameIntrinsic` and
/// `frame_intrinsic` all become `frameintrinsic`.
fn normalise(s: &str) -> String {
    s.trim()
        .chars()
        .filter(|c| !matches!(c, '-' | '_' | ' '))
        .map(|c| c.to_ascii_lowercase())
        .collect()
}

impl FromStr for Form {
    type Err = ParseFormError;

    /// The Display spelling (`frame-intrinsic`), the Debug spelling
    /// (`FrameIntrinsic`) or `frame_intrinsic`, any case, surrounding white
    /// space ignored.
    fn from_str(s: &str) -> Result<Form, ParseFormError> {
        let norm = normalise(s);
        Form::ALL
            .into_iter()
            .find(|f| normalise(f.name()) == norm)
            .ok_or_else(|| ParseFormError(s.to_string()))
    }
}

/// Selects a form: the marker types at compile time (no dispatch left after
/// inlining), [`Form`] at run time (one `match` per call).
pub trait FormSpec: Copy {
    /// The form as a value.
    fn form(self) -> Form;
    /// Composes with `S`'s generated function for this form.
    fn compose<S: Sequence, T: Real>(self, angles: Angles<T>) -> [[T; 3]; 3];
    /// Decomposes with `S`'s generated function for this form (unchecked).
    fn decompose<S: Sequence, T: Real>(self, m: &[[T; 3]; 3]) -> Decomposition<T>;
    /// `S`'s generated angular velocity for this form.
    fn angular_velocity<S: Sequence, T: Real>(
        self,
        angles: Angles<T>,
        rates: Angles<T>,
    ) -> AngularVelocity<T>;
    /// `S`'s generated angle rates from w_m for this form.
    fn angle_rates_from_moving<S: Sequence, T: Real>(
        self,
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError>;
    /// `S`'s generated angle rates from w_f for this form.
    fn angle_rates_from_fixed<S: Sequence, T: Real>(
        self,
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError>;
    /// `S`'s generated angular acceleration for this form.
    fn angular_acceleration<S: Sequence, T: Real>(
        self,
        angles: Angles<T>,
        rates: Angles<T>,
        accels: Angles<T>,
    ) -> AngularAcceleration<T>;
}

macro_rules! marker {
    ($(#[$doc:meta])* $name:ident, $compose:ident, $decompose:ident,
     $vel:ident, $from_moving:ident, $from_fixed:ident, $accel:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
        pub struct $name;

        impl FormSpec for $name {
            #[inline(always)]
            fn form(self) -> Form {
                Form::$name
            }
            #[inline(always)]
            fn compose<S: Sequence, T: Real>(self, angles: Angles<T>) -> [[T; 3]; 3] {
                S::$compose(angles)
            }
            #[inline(always)]
            fn decompose<S: Sequence, T: Real>(self, m: &[[T; 3]; 3]) -> Decomposition<T> {
                S::$decompose(m)
            }
            #[inline(always)]
            fn angular_velocity<S: Sequence, T: Real>(
                self,
                angles: Angles<T>,
                rates: Angles<T>,
            ) -> AngularVelocity<T> {
                S::$vel(angles, rates)
            }
            #[inline(always)]
            fn angle_rates_from_moving<S: Sequence, T: Real>(
                self,
                angles: Angles<T>,
                omega: [T; 3],
            ) -> Result<AngleRates<T>, RatesError> {
                S::$from_moving(angles, omega)
            }
            #[inline(always)]
            fn angle_rates_from_fixed<S: Sequence, T: Real>(
                self,
                angles: Angles<T>,
                omega: [T; 3],
            ) -> Result<AngleRates<T>, RatesError> {
                S::$from_fixed(angles, omega)
            }
            #[inline(always)]
            fn angular_acceleration<S: Sequence, T: Real>(
                self,
                angles: Angles<T>,
                rates: Angles<T>,
                accels: Angles<T>,
            ) -> AngularAcceleration<T> {
                S::$accel(angles, rates, accels)
            }
        }
    };
}

marker!(
    /// Frame, intrinsic: T = R3(a3) R2(a2) R1(a1), the default.
    FrameIntrinsic, compose_frame_intrinsic, decompose_frame_intrinsic,
    angular_velocity_frame_intrinsic, angle_rates_from_moving_frame_intrinsic,
    angle_rates_from_fixed_frame_intrinsic, angular_acceleration_frame_intrinsic
);
marker!(
    /// Frame, extrinsic: T = R1(a1) R2(a2) R3(a3).
    FrameExtrinsic, compose_frame_extrinsic, decompose_frame_extrinsic,
    angular_velocity_frame_extrinsic, angle_rates_from_moving_frame_extrinsic,
    angle_rates_from_fixed_frame_extrinsic, angular_acceleration_frame_extrinsic
);
marker!(
    /// Vector, intrinsic: A = V1(a1) V2(a2) V3(a3).
    VectorIntrinsic, compose_vector_intrinsic, decompose_vector_intrinsic,
    angular_velocity_vector_intrinsic, angle_rates_from_moving_vector_intrinsic,
    angle_rates_from_fixed_vector_intrinsic, angular_acceleration_vector_intrinsic
);
marker!(
    /// Vector, extrinsic: A = V3(a3) V2(a2) V1(a1).
    VectorExtrinsic, compose_vector_extrinsic, decompose_vector_extrinsic,
    angular_velocity_vector_extrinsic, angle_rates_from_moving_vector_extrinsic,
    angle_rates_from_fixed_vector_extrinsic, angular_acceleration_vector_extrinsic
);

impl FormSpec for Form {
    #[inline]
    fn form(self) -> Form {
        self
    }
    #[inline]
    fn compose<S: Sequence, T: Real>(self, angles: Angles<T>) -> [[T; 3]; 3] {
        match self {
            Form::FrameIntrinsic => S::compose_frame_intrinsic(angles),
            Form::FrameExtrinsic => S::compose_frame_extrinsic(angles),
            Form::VectorIntrinsic => S::compose_vector_intrinsic(angles),
            Form::VectorExtrinsic => S::compose_vector_extrinsic(angles),
        }
    }
    #[inline]
    fn decompose<S: Sequence, T: Real>(self, m: &[[T; 3]; 3]) -> Decomposition<T> {
        match self {
            Form::FrameIntrinsic => S::decompose_frame_intrinsic(m),
            Form::FrameExtrinsic => S::decompose_frame_extrinsic(m),
            Form::VectorIntrinsic => S::decompose_vector_intrinsic(m),
            Form::VectorExtrinsic => S::decompose_vector_extrinsic(m),
        }
    }
    #[inline]
    fn angular_velocity<S: Sequence, T: Real>(
        self,
        angles: Angles<T>,
        rates: Angles<T>,
    ) -> AngularVelocity<T> {
        match self {
            Form::FrameIntrinsic => S::angular_velocity_frame_intrinsic(angles, rates),
            Form::FrameExtrinsic => S::angular_velocity_frame_extrinsic(angles, rates),
            Form::VectorIntrinsic => S::angular_velocity_vector_intrinsic(angles, rates),
            Form::VectorExtrinsic => S::angular_velocity_vector_extrinsic(angles, rates),
        }
    }
    #[inline]
    fn angle_rates_from_moving<S: Sequence, T: Real>(
        self,
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError> {
        match self {
            Form::FrameIntrinsic => S::angle_rates_from_moving_frame_intrinsic(angles, omega),
            Form::FrameExtrinsic => S::angle_rates_from_moving_frame_extrinsic(angles, omega),
            Form::VectorIntrinsic => S::angle_rates_from_moving_vector_intrinsic(angles, omega),
            Form::VectorExtrinsic => S::angle_rates_from_moving_vector_extrinsic(angles, omega),
        }
    }
    #[inline]
    fn angle_rates_from_fixed<S: Sequence, T: Real>(
        self,
        angles: Angles<T>,
        omega: [T; 3],
    ) -> Result<AngleRates<T>, RatesError> {
        match self {
            Form::FrameIntrinsic => S::angle_rates_from_fixed_frame_intrinsic(angles, omega),
            Form::FrameExtrinsic => S::angle_rates_from_fixed_frame_extrinsic(angles, omega),
            Form::VectorIntrinsic => S::angle_rates_from_fixed_vector_intrinsic(angles, omega),
            Form::VectorExtrinsic => S::angle_rates_from_fixed_vector_extrinsic(angles, omega),
        }
    }
    #[inline]
    fn angular_acceleration<S: Sequence, T: Real>(
        self,
        angles: Angles<T>,
        rates: Angles<T>,
        accels: Angles<T>,
    ) -> AngularAcceleration<T> {
        match self {
            Form::FrameIntrinsic => S::angular_acceleration_frame_intrinsic(angles, rates, accels),
            Form::FrameExtrinsic => S::angular_acceleration_frame_extrinsic(angles, rates, accels),
            Form::VectorIntrinsic => {
                S::angular_acceleration_vector_intrinsic(angles, rates, accels)
            }
            Form::VectorExtrinsic => {
                S::angular_acceleration_vector_extrinsic(angles, rates, accels)
            }
        }
    }
}
