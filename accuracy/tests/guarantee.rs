//! The documented accuracy guarantee on a small sample, in CI: rotseq
//! rebuilds every rotation to within 4 eps plus the input's own
//! deviation from orthonormality, in all 48 forms, f64 and f32, uniform,
//! near lock with noise and at exact lock; the measurement machinery of
//! ACCURACY.md is itself checked (library mappings, the reference, the
//! threshold variants).

use nalgebra::{Rotation3, Vector3};
use rotseq_accuracy::libs::{self, Lib};
use rotseq_accuracy::matrices::{compose_sc, max_diff};
use rotseq_accuracy::reference::Reference;
use rotseq_accuracy::report::{self, DOCUMENTED_BOUND, Floor, pooled};
use rotseq_accuracy::rng::Rng;
use rotseq_accuracy::{Case, Prec};

fn guarantee<T: Prec>() {
    let mut floors: [Floor; 3] = Default::default();
    let classes = [
        ("uniform", report::uniform::<T>(150, &mut floors[0])),
        ("near lock", report::near_lock::<T>(150, &mut floors[1])),
        ("exact lock", report::exact_lock::<T>(40, &mut floors[2])),
    ];
    for ((name, cells), floor) in classes.iter().zip(&floors) {
        let excess = floor.excess.summary();
        assert!(
            excess.nan == 0 && excess.max <= DOCUMENTED_BOUND,
            "{} {name}: rotseq is {} eps beyond the input's own deviation",
            T::NAME,
            excess.max
        );
        assert_eq!(floor.refused, 0, "{} {name}", T::NAME);
        assert_eq!(pooled(cells, Lib::Rotseq).n, 48 * cells[0][0].len());
    }
    // At exact lock the input is as orthonormal as T allows: the bound
    // holds as written.
    let exact = pooled(&classes[2].1, Lib::Rotseq);
    assert!(exact.max <= DOCUMENTED_BOUND, "{}: {}", T::NAME, exact.max);
}

#[test]
fn guarantee_f64() {
    guarantee::<f64>();
}

#[test]
fn guarantee_f32() {
    guarantee::<f32>();
}

#[test]
fn perturbed_rotations_rebuild_near_the_nearest_rotation() {
    for &p in report::perturbations::<f64>() {
        let s = pooled(&report::non_orthonormal::<f64>(40, p), Lib::Rotseq);
        assert!(s.max <= 3.0, "f64 +{p:e}: {} p", s.max);
    }
    for &p in report::perturbations::<f32>() {
        let s = pooled(&report::non_orthonormal::<f32>(40, p), Lib::Rotseq);
        assert!(s.max <= 3.0, "f32 +{p:e}: {} p", s.max);
    }
}

#[test]
fn forward_error_away_from_lock() {
    let mut r = Reference::new();
    let s = pooled(&report::forward::<f64>(4, &mut r), Lib::Rotseq);
    assert!(s.nan == 0 && s.max <= 8.0, "f64 forward {} eps", s.max);
    let s = pooled(&report::forward::<f32>(4, &mut r), Lib::Rotseq);
    assert!(s.nan == 0 && s.max <= 8.0, "f32 forward {} eps", s.max);
}

#[test]
fn threshold_variants_reproduce_rotseq() {
    // Fails if the forced/kept constructions stop matching rotseq's own
    // answer on the side of the threshold it chose.
    let rows = report::threshold::<f64>(3).unwrap();
    assert_eq!(rows.len(), report::THRESHOLD_DISTANCES.len());
    report::threshold::<f32>(3).unwrap();
    // Far from lock nothing is locked; at 1e-17 nearly everything is.
    assert_eq!(rows.last().unwrap().locked, 0.0);
    assert!(rows[0].locked > 0.5);
}

#[test]
fn library_mappings_are_right() {
    libs::check_mapping().unwrap();
}

#[test]
fn nalgebra_panics_on_proper_euler() {
    let r = Rotation3::from_euler_angles(0.1, 0.2, 0.3);
    let x = Vector3::x_axis();
    let y = Vector3::y_axis();
    let res = std::panic::catch_unwind(|| r.euler_angles_ordered([x, y, x], false));
    assert!(
        res.is_err(),
        "nalgebra now supports proper Euler: measure it"
    );
    assert!(!libs::nalgebra_supports(rotseq::SequenceKind::Xyx));
    assert!(libs::nalgebra_supports(rotseq::SequenceKind::Xyz));
}

#[test]
fn independent_builder_matches_rotseq_compose() {
    let mut rng = Rng::new(9);
    for case in Case::all() {
        let a = [
            rng.range(-3.0, 3.0),
            rng.range(-1.5, 1.5),
            rng.range(-3.0, 3.0),
        ];
        let built = compose_sc(case.kind, case.form, a.map(f64::sin_cos));
        let got = libs::compose(case, a);
        assert!(
            max_diff(&built, &got) <= 4.0 * f64::EPSILON,
            "{}",
            case.label()
        );
    }
}

#[test]
fn reference_is_stable_in_precision() {
    let mut r = Reference::new();
    let mut rng = Rng::new(3);
    for case in Case::all().into_iter().step_by(5) {
        let a = rotseq_accuracy::inputs::forward_angles::<f64>(case, &mut rng);
        let lo = r.compose_at(case, a, 128);
        let hi = r.compose_at(case, a, 256);
        assert_eq!(lo, hi, "{}", case.label());
        // And it is the same rotation as f64 arithmetic gives, to rounding.
        assert!(max_diff(&lo, &libs::compose(case, a)) <= 4.0 * f64::EPSILON);
    }
}
