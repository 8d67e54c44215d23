//! The measurements and the Markdown of `ACCURACY.md`.

use crate::inputs::{self, twin, wrap};
use crate::libs::{self, Lib};
use crate::matrices::max_diff;
use crate::reference::Reference;
use crate::rng::{Rng, seed};
use crate::stats::{Sample, Summary};
use crate::{Case, M3, Prec};
use core::fmt::Write as _;

/// Sample sizes, per form (each of the 48) and precision.
#[derive(Clone, Copy, Debug)]
pub struct Config {
    /// Uniform random rotations.
    pub uniform: usize,
    /// Rotations 1e-13..1e-7 rad from lock, with rounding noise.
    pub near_lock: usize,
    /// Rotations exactly at lock.
    pub exact_lock: usize,
    /// Perturbed rotations, per perturbation size.
    pub non_orthonormal: usize,
    /// Forward error against the 128-bit reference.
    pub forward: usize,
    /// Lock-threshold experiment, per distance.
    pub threshold: usize,
    /// Compose (scalar and batch) against the 128-bit reference.
    pub compose: usize,
}

impl Config {
    /// The published report (a few minutes in release).
    pub const FULL: Config = Config {
        uniform: 20_000,
        near_lock: 20_000,
        exact_lock: 2_000,
        non_orthonormal: 2_000,
        forward: 1_000,
        threshold: 500,
        compose: 2_000,
    };
}

/// Distances from lock of the near-lock class, rad.
pub const NEAR_LOCK_RANGE: (f64, f64) = (1e-13, 1e-7);

/// Perturbation sizes of the non-orthonormal class, per precision.
pub fn perturbations<T: Prec>() -> &'static [f64] {
    if T::EPSILON.to_f64() < 1e-10 {
        &[1e-12, 1e-9, 1e-6]
    } else {
        &[1e-6, 1e-5, 1e-4]
    }
}

/// Distances of the lock-threshold experiment, rad.
pub const THRESHOLD_DISTANCES: [f64; 16] = [
    1e-17, 1e-16, 2.22e-16, 4.44e-16, 8.88e-16, 2e-15, 1e-14, 1e-13, 1e-12, 1e-11, 1e-10, 1e-9,
    1e-8, 1.19e-7, 2.38e-7, 1e-6,
];

/// Errors per form (in [`Case::all`] order) and per library (in
/// [`Lib::ALL`] order); empty where a library does not support the form.
pub type Cells = Vec<[Sample; 3]>;

/// Runs `n` inputs of one class through every library. `one` builds an
/// input and returns the error of each library's answer (None where
/// unsupported).
fn cells(
    class: u64,
    bits: u32,
    n: usize,
    mut one: impl FnMut(Case, &mut Rng) -> [Option<f64>; 3],
) -> Cells {
    Case::all()
        .into_iter()
        .enumerate()
        .map(|(i, case)| {
            let mut rng = Rng::new(seed(class, i, bits));
            let mut s: [Sample; 3] = Default::default();
            for _ in 0..n {
                for (k, e) in one(case, &mut rng).into_iter().enumerate() {
                    if let Some(e) = e {
                        s[k].push(e);
                    }
                }
            }
            s
        })
        .collect()
}

fn bits<T: Prec>() -> u32 {
    if T::EPSILON.to_f64() < 1e-10 { 64 } else { 32 }
}

fn eps<T: Prec>() -> f64 {
    T::EPSILON.to_f64()
}

/// Recomposition error of every library on the rotation `m`, in eps;
/// records the input's own deviation and rotseq's error beyond it in
/// `floor`, and counts refusals of rotseq's checked path.
fn recomposition<T: Prec>(case: Case, m: &M3<T>, floor: &mut Floor) -> [Option<f64>; 3] {
    floor.refused += usize::from(case.kind.decompose(case.form, m).is_err());
    let e = Lib::ALL.map(|lib| {
        libs::decompose(lib, case, m).map(|a| max_diff(&libs::compose(case, a), m) / eps::<T>())
    });
    let dev = rotseq::check::orthonormality_deviation(m).to_f64() / eps::<T>();
    floor.deviation.push(dev);
    floor
        .excess
        .push(e[0].expect("rotseq supports every form") - dev);
    e
}

/// What the inputs of a rotation class bring with them: a matrix that is
/// itself orthonormal only to `d` cannot be rebuilt closer than about
/// `d / 2` by any rotation.
#[derive(Clone, Debug, Default)]
pub struct Floor {
    /// max |M M^T - I| of each input, eps.
    pub deviation: Sample,
    /// rotseq's recomposition error minus that deviation, eps.
    pub excess: Sample,
    /// Inputs rotseq's checked path refused (should be none: they are
    /// rotations to a few eps).
    pub refused: usize,
}

/// Uniform random rotations.
pub fn uniform<T: Prec>(n: usize, floor: &mut Floor) -> Cells {
    cells(1, bits::<T>(), n, |case, rng| {
        let m = inputs::uniform::<T>(rng);
        recomposition(case, &m, floor)
    })
}

/// Rotations within [`NEAR_LOCK_RANGE`] of lock, with rounding noise.
pub fn near_lock<T: Prec>(n: usize, floor: &mut Floor) -> Cells {
    cells(2, bits::<T>(), n, |case, rng| {
        let d = rng.log_range(NEAR_LOCK_RANGE.0, NEAR_LOCK_RANGE.1);
        let m = inputs::near_lock::<T>(case, rng, d);
        recomposition(case, &m, floor)
    })
}

/// Rotations exactly at lock.
pub fn exact_lock<T: Prec>(n: usize, floor: &mut Floor) -> Cells {
    cells(3, bits::<T>(), n, |case, rng| {
        let m = inputs::exact_lock::<T>(case, rng);
        recomposition(case, &m, floor)
    })
}

/// Perturbed rotations: the distance of the rebuilt matrix from the
/// nearest rotation, in units of the perturbation `p`.
pub fn non_orthonormal<T: Prec>(n: usize, p: f64) -> Cells {
    cells(
        4 + (p.log10().abs() as u64) * 16,
        bits::<T>(),
        n,
        |case, rng| {
            let (m, q) = inputs::non_orthonormal::<T>(rng, p);
            Lib::ALL.map(|lib| {
                libs::decompose(lib, case, &m)
                    .map(|a| max_diff(&inputs::widen(&libs::compose(case, a)), &q) / p)
            })
        },
    )
}

/// Forward error of the angles, in eps, against angles whose exact
/// matrix was computed at 128 bits and rounded once.
pub fn forward<T: Prec>(n: usize, reference: &mut Reference) -> Cells {
    cells(5, bits::<T>(), n, |case, rng| {
        let a = inputs::forward_angles::<T>(case, rng);
        let m = reference.compose(case, a);
        let want = a.map(|x| x.to_f64());
        let other = twin(case.kind.is_euler(), want);
        Lib::ALL.map(|lib| {
            libs::decompose(lib, case, &m).map(|got| {
                let got = got.map(|x| x.to_f64());
                let err = |w: [f64; 3]| {
                    (0..3)
                        .map(|i| wrap(got[i] - w[i]).abs())
                        .fold(0.0, |m: f64, x| if x.is_nan() { x } else { m.max(x) })
                };
                err(want).min(err(other)) / eps::<T>()
            })
        })
    })
}

/// Compose's own error: for `n` angle triples per form, uniform in
/// [-pi, pi] and taken as exact, the largest entry of |compose - exact| in
/// eps, the exact matrix computed at 128 bits and rounded once. The
/// scalar compose (`compose_rows`) and `compose_batch` (on the widest SIMD
/// lanes of this machine) on the same angles; per form.
pub fn compose<T: Prec>(n: usize, reference: &mut Reference) -> Vec<[Sample; 2]> {
    Case::all()
        .into_iter()
        .enumerate()
        .map(|(i, case)| {
            let mut rng = Rng::new(seed(6, i, bits::<T>()));
            let pi = core::f64::consts::PI;
            let angles: Vec<[T; 3]> = (0..n)
                .map(|_| [(); 3].map(|_| <T as rotseq::Real>::from_f64(rng.range(-pi, pi))))
                .collect();
            let mut batch = vec![[[<T as rotseq::Real>::ZERO; 3]; 3]; n];
            case.kind
                .compose_batch(case.form, &angles, &mut batch)
                .expect("equal lengths");
            let mut s: [Sample; 2] = Default::default();
            for (a, b) in angles.iter().zip(&batch) {
                let exact = reference.compose(case, *a);
                s[0].push(max_diff(&libs::compose(case, *a), &exact) / eps::<T>());
                s[1].push(max_diff(b, &exact) / eps::<T>());
            }
            s
        })
        .collect()
}

/// One distance of the lock-threshold experiment.
#[derive(Clone, Debug)]
pub struct ThresholdRow {
    /// The distance the inputs were built at, rad.
    pub built: f64,
    /// The median distance rotseq read from the noisy matrices.
    pub read_median: f64,
    /// Fraction that rotseq reported locked.
    pub locked: f64,
    /// Recomposition error with a3 forced to 0, eps.
    pub forced: Summary,
    /// Recomposition error with a3 kept from its pair, eps.
    pub kept: Summary,
}

/// For near-lock inputs at each of [`THRESHOLD_DISTANCES`]: the
/// recomposition error when a3 is forced to 0 and when it is kept.
///
/// Both answers come from rotseq's own code on a modified matrix, so no
/// formula is re-implemented here: the row and column of the middle entry
/// (the entry nearest +-1) hold the two pairs the lock depends on. Zeroing
/// them, the middle entry excepted, makes rotseq take its locked path and
/// compute a1 from the rest (a3 = 0); scaling them by a power of two
/// (exact) lifts the distance above the threshold without changing a3 or
/// the sine and cosine used to undo it. a2 is rotseq's own in both. The
/// function checks that the variant rotseq actually chose equals its
/// answer bit for bit, which also proves that only those entries matter.
pub fn threshold<T: Prec>(n: usize) -> Result<Vec<ThresholdRow>, String> {
    let mut rows = Vec::new();
    for (di, &d) in THRESHOLD_DISTANCES.iter().enumerate() {
        let (mut forced, mut kept) = (Sample::new(), Sample::new());
        let (mut reads, mut locked, mut total) = (Vec::new(), 0usize, 0usize);
        for (ci, case) in Case::all().into_iter().enumerate() {
            let mut rng = Rng::new(seed(100 + di as u64, ci, bits::<T>()));
            for _ in 0..n {
                let m = inputs::near_lock::<T>(case, &mut rng, d);
                let own = case.kind.decompose_rows_unchecked(case.form, &m);
                let (r, c) = middle_entry(case);
                let h = own.singularity_distance.to_f64();
                reads.push(h);
                total += 1;
                let zeroed = cross(&m, (r, c), |_| T::ZERO);
                let z = case.kind.decompose_rows_unchecked(case.form, &zeroed);
                let f = [z.angles.a1, own.angles.a2, T::ZERO];
                forced.push(max_diff(&libs::compose(case, f), &m) / eps::<T>());
                let kept_angles = if h > 0.0 {
                    let k = (2f64.powi(-10) / h).log2().ceil().max(0.0) as i32;
                    let lambda = <T as rotseq::Real>::from_f64(2f64.powi(k));
                    let scaled = cross(&m, (r, c), |x| x * lambda);
                    let s = case.kind.decompose_rows_unchecked(case.form, &scaled);
                    let a = [s.angles.a1, own.angles.a2, s.angles.a3];
                    kept.push(max_diff(&libs::compose(case, a), &m) / eps::<T>());
                    Some(a)
                } else {
                    None
                };
                let chosen = if own.lock.is_locked() {
                    locked += 1;
                    Some(f)
                } else {
                    kept_angles
                };
                if chosen != Some(own.angles.to_array()) {
                    return Err(format!(
                        "threshold experiment: the variants do not reproduce rotseq on {} at {d:e}: {:?} vs {:?} / {:?}",
                        case.label(),
                        own,
                        f,
                        kept_angles
                    ));
                }
            }
        }
        reads.sort_by(f64::total_cmp);
        rows.push(ThresholdRow {
            built: d,
            read_median: reads[reads.len() / 2],
            locked: locked as f64 / total as f64,
            forced: forced.summary(),
            kept: kept.summary(),
        });
    }
    Ok(rows)
}

/// `m` with `f` applied to the other entries of row `r` and column `c`.
fn cross<T: Prec>(m: &M3<T>, (r, c): (usize, usize), f: impl Fn(T) -> T) -> M3<T> {
    core::array::from_fn(|i| {
        core::array::from_fn(|j| {
            if (i == r) != (j == c) {
                f(m[i][j])
            } else {
                m[i][j]
            }
        })
    })
}

/// The position of the middle entry (sin a2 for Cardan, cos a2 for
/// Euler, up to sign): the one entry that depends on a2 alone, found by
/// composing two rotations with the same a2. Not read from the values of
/// a noisy matrix, where a block entry can round to 1 as well.
fn middle_entry(case: Case) -> (usize, usize) {
    let a2 = 0.3f64;
    let target = if case.kind.is_euler() {
        a2.cos()
    } else {
        a2.sin()
    };
    let m = |a1: f64, a3: f64| {
        crate::matrices::compose_sc(
            case.kind,
            case.form,
            [a1.sin_cos(), a2.sin_cos(), a3.sin_cos()],
        )
    };
    let (p, q) = (m(0.1, 0.7), m(1.1, -0.9));
    for i in 0..3 {
        for j in 0..3 {
            if (p[i][j] - q[i][j]).abs() < 1e-15 && (p[i][j].abs() - target).abs() < 1e-12 {
                return (i, j);
            }
        }
    }
    unreachable!("every form has an entry that depends on a2 alone")
}

/// Every figure of one precision.
pub struct Figures {
    /// `f32` or `f64`.
    pub name: &'static str,
    /// Machine epsilon.
    pub eps: f64,
    /// Uniform random rotations.
    pub uniform: Cells,
    /// Near lock with noise.
    pub near_lock: Cells,
    /// Exactly at lock.
    pub exact_lock: Cells,
    /// Per perturbation size: the size and the cells.
    pub non_orthonormal: Vec<(f64, Cells)>,
    /// Forward error.
    pub forward: Cells,
    /// The inputs' own deviation, per rotation class (uniform, near
    /// lock, exact lock).
    pub floors: [Floor; 3],
    /// Lock-threshold experiment.
    pub threshold: Vec<ThresholdRow>,
    /// Compose against the reference: per form, scalar and batch.
    pub compose: Vec<[Sample; 2]>,
}

/// Measures everything for `T`.
pub fn measure<T: Prec>(cfg: &Config) -> Result<Figures, String> {
    let mut floors: [Floor; 3] = Default::default();
    let mut reference = Reference::new();
    Ok(Figures {
        name: T::NAME,
        eps: eps::<T>(),
        uniform: uniform::<T>(cfg.uniform, &mut floors[0]),
        near_lock: near_lock::<T>(cfg.near_lock, &mut floors[1]),
        exact_lock: exact_lock::<T>(cfg.exact_lock, &mut floors[2]),
        non_orthonormal: perturbations::<T>()
            .iter()
            .map(|&p| (p, non_orthonormal::<T>(cfg.non_orthonormal, p)))
            .collect(),
        forward: forward::<T>(cfg.forward, &mut reference),
        floors,
        threshold: threshold::<T>(cfg.threshold)?,
        compose: compose::<T>(cfg.compose, &mut reference),
    })
}

/// All forms of one library pooled.
pub fn pooled(cells: &Cells, lib: Lib) -> Summary {
    let k = Lib::ALL.iter().position(|&l| l == lib).expect("a library");
    let mut all = Sample::new();
    for c in cells {
        all.extend(&c[k]);
    }
    all.summary()
}

/// The documented bound on rotseq's recomposition error, in eps, beyond
/// the input's own deviation from orthonormality: README "Conventions" and
/// `Real::LOCK_THRESHOLD` ("within 4 eps plus the input's own deviation").
pub const DOCUMENTED_BOUND: f64 = 4.0;

fn num(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        "inf".into()
    } else if x == 0.0 {
        "0".into()
    } else if (0.01..1e4).contains(&x.abs()) {
        format!("{x:.3}")
    } else {
        format!("{x:.2e}")
    }
}

fn cell(s: &Summary) -> String {
    if s.n == 0 {
        return "n/a".into();
    }
    let med = if s.median.is_infinite() {
        "NaN".to_string()
    } else {
        num(s.median)
    };
    if s.nan > 0 {
        format!("{} / {} (NaN in {} of {})", num(s.max), med, s.nan, s.n)
    } else {
        format!("{} / {}", num(s.max), med)
    }
}

/// The whole report.
pub fn markdown(cfg: &Config, f64s: &Figures, f32s: &Figures) -> String {
    let mut o = String::new();
    let w = &mut o;
    let _ = writeln!(w, "# Accuracy of rotseq, glam and nalgebra\n");
    let _ = writeln!(
        w,
        "Generated by `cargo run --release -p rotseq-accuracy > ACCURACY.md` \
         (the binary `accuracy-report` of `accuracy/`; fixed seeds, so the same \
         on every run; a few minutes). Do not edit by hand.\n"
    );
    let _ = writeln!(w, "## The guarantee, and whether it holds\n");
    let _ = writeln!(
        w,
        "The docs promise that the angles rotseq returns rebuild the input \
         \"to within 4 machine epsilons plus the input's own deviation from \
         orthonormality (largest entry of |M M^T - I|), at and near lock \
         included\" (README \"Conventions\", `Real::LOCK_THRESHOLD`). Checked \
         here as: the largest entry of |compose(decompose(M)) - M|, both \
         steps in the measured precision, minus that deviation, is at most \
         {DOCUMENTED_BOUND} eps for every input of \
         the three rotation classes, in all 48 forms.\n"
    );
    let _ = writeln!(
        w,
        "| precision | input | rotseq max error | input's own max \\|M M^T - I\\| | max of (error - that deviation) | within {DOCUMENTED_BOUND} eps alone | within {DOCUMENTED_BOUND} eps + deviation (documented) |"
    );
    let _ = writeln!(w, "|---|---|---|---|---|---|---|");
    let mut refused = Vec::new();
    for f in [f64s, f32s] {
        let classes = [
            ("uniform", &f.uniform),
            ("near lock, noisy", &f.near_lock),
            ("exact lock", &f.exact_lock),
        ];
        for ((name, c), floor) in classes.iter().zip(&f.floors) {
            let s = pooled(c, Lib::Rotseq);
            let dev = floor.deviation.summary();
            let ex = floor.excess.summary();
            let yes = |b: bool| if b { "yes" } else { "**no**" };
            let _ = writeln!(
                w,
                "| {} | {name} | {} eps | {} eps | {} eps | {} | {} |",
                f.name,
                num(s.max),
                num(dev.max),
                num(ex.max),
                yes(s.nan == 0 && s.max <= DOCUMENTED_BOUND),
                yes(s.nan == 0 && ex.max <= DOCUMENTED_BOUND)
            );
            refused.push(floor.refused);
        }
    }
    let _ = writeln!(
        w,
        "\nRead: the deviation term is there because the input matrix is itself \
         orthonormal only to that many eps (the column before: rounding in \
         the quaternion-to-matrix conversion and in M = A (A^T T) leaves it \
         there), and no set of angles rebuilds a non-rotation closer than its \
         distance from the rotations; a bound of {DOCUMENTED_BOUND} eps alone (the \
         \"alone\" column) can fail for such inputs. The last \
         column is the documented bound. rotseq's checked path accepted every \
         input of these classes (refused: {} in all).\n",
        refused.iter().sum::<usize>()
    );

    let _ = writeln!(w, "## Headline figures\n");
    let _ = writeln!(
        w,
        "Max / median over all forms a library supports (rotseq and glam 48, \
         nalgebra the 24 Cardan forms). Recomposition errors are the largest \
         entry of |compose(angles) - M| in units of the precision's epsilon, \
         every library's angles recomposed by rotseq's compose in that precision \
         (after checking that each library's convention is mapped right, see \
         Method). \"NaN in k of n\": the library returned NaN angles for k \
         inputs; max and median are then over the rest, median counting NaN as \
         largest.\n"
    );
    for f in [f64s, f32s] {
        let _ = writeln!(w, "### {}\n", f.name);
        let _ = writeln!(w, "| input | unit | rotseq | glam | nalgebra |");
        let _ = writeln!(w, "|---|---|---|---|---|");
        let mut row = |name: String, unit: &str, c: &Cells| {
            let s = Lib::ALL.map(|l| cell(&pooled(c, l)));
            let _ = writeln!(w, "| {name} | {unit} | {} | {} | {} |", s[0], s[1], s[2]);
        };
        row("uniform random rotations".into(), "eps", &f.uniform);
        row(
            "1e-13..1e-7 rad from lock, noise in every entry".into(),
            "eps",
            &f.near_lock,
        );
        row("exactly at lock".into(), "eps", &f.exact_lock);
        for (p, c) in &f.non_orthonormal {
            row(
                format!("rotation + {p:.0e} perturbation, vs nearest rotation"),
                "p",
                c,
            );
        }
        row(
            format!(
                "forward error of the angles, >= {} rad from lock",
                inputs::FORWARD_MARGIN
            ),
            "eps",
            &f.forward,
        );
        let _ = writeln!(w);
    }

    let _ = writeln!(w, "## Compose\n");
    let _ = writeln!(
        w,
        "rotseq's compose itself, which every recomposition error above goes through: \
         for {} angle triples per form, uniform in [-pi, pi] and taken as exact, the \
         largest entry of |compose(angles) - T| in eps, T computed with astro-float \
         at 128 bits and rounded once (so 0.5 eps is the best possible). Scalar: \
         `compose_rows`, with rotseq's polynomial sine and cosine (`rotseq::sin_cos`, \
         within 1 ulp of libm; libm beyond |angle| 65536). Batch: `compose_batch` on \
         SIMD lanes with the lane kernel (AVX2 and AVX-512 give the same bits; a CPU \
         with neither runs the scalar compose). Max / median over all 48 forms; \
         worst form in parentheses.\n",
        cfg.compose
    );
    let _ = writeln!(w, "| precision | scalar | batch |");
    let _ = writeln!(w, "|---|---|---|");
    for f in [f64s, f32s] {
        let col = |k: usize| {
            let mut all = Sample::new();
            let mut worst = (f64::NEG_INFINITY, String::new());
            for (case, c) in Case::all().into_iter().zip(&f.compose) {
                all.extend(&c[k]);
                let m = c[k].summary().max;
                if m > worst.0 {
                    worst = (m, case.label());
                }
            }
            format!("{} ({})", cell(&all.summary()), worst.1)
        };
        let _ = writeln!(w, "| {} | {} | {} |", f.name, col(0), col(1));
    }
    let _ = writeln!(w);

    let _ = writeln!(w, "## The lock threshold\n");
    let _ = writeln!(
        w,
        "`LOCK_THRESHOLD` = 2 eps: at or below that distance to the singularity \
         (cos a2 for Cardan, sin a2 for Euler, as read from the matrix) rotseq \
         sets a3 = 0. For inputs built at each distance (with the same rounding \
         noise as above, {} per form), the recomposition error with a3 forced to 0 \
         against a3 kept from its pair; both variants are rotseq's own code on a \
         modified matrix and reproduce its answer bit for bit on the side of the \
         threshold it chose (see `report::threshold`). \"read\" is the median \
         distance rotseq read from the noisy matrices, which the noise floor \
         keeps from going much below eps.\n",
        cfg.threshold
    );
    for f in [f64s, f32s] {
        let _ = writeln!(w, "### {} (2 eps = {})\n", f.name, num(2.0 * f.eps));
        let _ = writeln!(
            w,
            "| built distance | read (median) | locked by rotseq | a3 forced to 0: max / median eps | a3 kept: max / median eps |"
        );
        let _ = writeln!(w, "|---|---|---|---|---|");
        for r in &f.threshold {
            let _ = writeln!(
                w,
                "| {} | {} | {:.0}% | {} | {} |",
                num(r.built),
                num(r.read_median),
                100.0 * r.locked,
                cell(&r.forced),
                cell(&r.kept)
            );
        }
        let _ = writeln!(w);
    }
    let _ = writeln!(w, "{}", threshold_verdict(f64s, f32s));

    for f in [f64s, f32s] {
        for lib in Lib::ALL {
            let _ = writeln!(w, "## Per form: {} in {}\n", lib.name(), f.name);
            let last = f.non_orthonormal.last().expect("perturbation sizes");
            let _ = writeln!(
                w,
                "| form | uniform | near lock | exact lock | +{:.0e} (unit p) | forward |",
                last.0
            );
            let _ = writeln!(w, "|---|---|---|---|---|---|");
            let k = Lib::ALL.iter().position(|&l| l == lib).expect("a library");
            for (i, case) in Case::all().into_iter().enumerate() {
                if !lib.supports(case) {
                    continue;
                }
                let s = |c: &Cells| cell(&c[i][k].summary());
                let _ = writeln!(
                    w,
                    "| {} | {} | {} | {} | {} | {} |",
                    case.label(),
                    s(&f.uniform),
                    s(&f.near_lock),
                    s(&f.exact_lock),
                    s(&last.1),
                    s(&f.forward)
                );
            }
            if lib == Lib::Nalgebra {
                let _ = writeln!(
                    w,
                    "\nThe 24 proper Euler forms are not listed: nalgebra's \
                     `euler_angles_ordered` asserts that the first and last \
                     axes are orthogonal and panics for them (checked by the \
                     test `nalgebra_panics_on_proper_euler`)."
                );
            }
            let _ = writeln!(w);
        }
    }

    let _ = writeln!(w, "## Method\n");
    let _ = writeln!(
        w,
        "- Sample sizes per form and precision: {} uniform, {} near lock, {} \
           exact lock, {} per perturbation size, {} forward.\n\
         - Uniform rotations: normalised Gaussian quaternions, matrix in f64, \
           rounded to the precision.\n\
         - Near lock: the middle angle at distance d (log-uniform in 1e-13..1e-7, \
           either singular value) given by its sine and cosine, outer angles \
           uniform; T composed in f64 as the product of the elementary rotations \
           of docs/CONVENTIONS.md (not rotseq's code), rounded; then M = A (A^T T) \
           computed in the precision with A a random rotation, so every entry \
           carries rounding noise.\n\
         - Exact lock: the middle rotation's sine and cosine exactly (+-1, 0) or \
           (0, +-1), the product taken in the precision: the vanishing entries \
           are exact zeros.\n\
         - Non-orthonormal: a uniform rotation plus p times entries uniform in \
           [-1, 1]; the error is the largest entry of |compose(angles) - Q|, Q the \
           nearest rotation (rotseq::nearest_rotation, f64), in units of p. \
           rotseq is run unchecked here: the checked path refuses deviations \
           above its tolerance (1e-6 for f64, 1e-4 for f32), which the largest p \
           reaches.\n\
         - Forward error: angles in rotseq's ranges and at least {} rad from lock, \
           taken as exact; their matrix computed with astro-float at 128 bits and \
           rounded once; error = the largest |angle difference| (wrapped, against \
           the nearer of the two angle triples of the rotation) in eps. It includes \
           the unavoidable effect of rounding the input, amplified by up to \
           1/sin(0.1) = 10 by the conditioning.\n\
         - Mapping: glam `EulerRot::ABC` is the vector intrinsic form, `ABCEx` the \
           vector extrinsic form; nalgebra `euler_angles_ordered(axes, false/true)` \
           likewise; frame forms are the transposes. `libs::check_mapping` checks \
           every supported (library, form) on a generic rotation before the run.\n",
        cfg.uniform,
        cfg.near_lock,
        cfg.exact_lock,
        cfg.non_orthonormal,
        cfg.forward,
        inputs::FORWARD_MARGIN
    );
    o
}

/// What the threshold table says about 2 eps, in words derived from the
/// figures.
fn threshold_verdict(f64s: &Figures, f32s: &Figures) -> String {
    let mut o = String::from("Reading the tables:\n\n");
    for f in [f64s, f32s] {
        let two = 2.0 * f.eps;
        let at_or_below = f.threshold.iter().filter(|r| r.read_median <= two);
        let cost = at_or_below
            .map(|r| r.forced.median - r.kept.median)
            .fold(f64::NEG_INFINITY, f64::max);
        let kept_worst = f.threshold.iter().map(|r| r.kept.max).fold(0.0, f64::max);
        let forced_at = |h: f64| {
            f.threshold
                .iter()
                .find(|r| r.built >= h && r.read_median > two)
                .map(|r| (r.built, r.forced.median))
        };
        let _ = write!(
            o,
            "- {}: where the read distance is at most 2 eps, forcing a3 = 0 costs at most {} eps of median error over keeping it; keeping it never costs more than {} eps at any distance measured",
            f.name,
            num(cost.max(0.0)),
            num(kept_worst)
        );
        if let Some((h, e)) = forced_at(4.0 * f.eps) {
            let _ = write!(
                o,
                "; forcing at {} rad would cost a median of {} eps",
                num(h),
                num(e)
            );
        }
        if let Some((h, e)) = forced_at(1e-13) {
            let _ = write!(o, ", at {} rad {} eps", num(h), num(e));
        }
        o.push_str(".\n");
    }
    o.push_str(
        "\nSo 2 eps is justified as an upper limit: forcing a3 = 0 moves the \
         rebuilt matrix by about the distance itself, which at 2 eps is within \
         the noise floor, while the cost grows linearly above it (a threshold of \
         1e-13 rad would cost hundreds of eps). It is not needed for accuracy \
         below it: the kept variant (a3 from its pair, a1 from the residual) is \
         as accurate at every distance measured, down to 1e-17, so a smaller \
         threshold would lose nothing in recomposition; what the threshold \
         decides is where a3, which is then noise, stops being reported as data, \
         as the `Real::LOCK_THRESHOLD` doc says (\"forcing it adds at most \
         about 2 eps\").\n",
    );
    o
}

/// Checks the mapping, measures both precisions and renders the report.
pub fn run(cfg: &Config) -> Result<String, String> {
    libs::check_mapping()?;
    let a = measure::<f64>(cfg)?;
    let b = measure::<f32>(cfg)?;
    Ok(markdown(cfg, &a, &b))
}
