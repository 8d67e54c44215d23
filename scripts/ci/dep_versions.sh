#!/usr/bin/env bash
# rotseq against the oldest and the newest glam and nalgebra its Cargo.toml
# accepts ([workspace.dependencies]: glam = ">=0.30, <0.35",
# nalgebra = ">=0.34, <0.36"). Cargo.lock pins one version of each, which the
# main `cargo test` and scripts/check_msrv.py use; this script checks the
# ends of the ranges, one combination (glam, nalgebra) at a time:
#
#  1. a scratch copy of the tracked files, target/ci/deps/ws, whose
#     Cargo.lock is moved to GLAM and NALGEBRA (and what they need; nothing
#     else) with the ranges unchanged; there scripts/check_msrv.py (what
#     these versions declare against rotseq's rust-version),
#     `cargo test -p rotseq-tests --test interop` (the convention map's glam,
#     nalgebra and mint rows, scalar and batch) and
#     `cargo test -p rotseq --doc --features glam,mint`;
#  2. a new downstream crate, target/ci/deps/downstream, as a user writes
#     it: rotseq by path (the scratch copy's core/, its ranges as published)
#     with the feature glam, plus glam = "=GLAM" and nalgebra = "=NALGEBRA";
#     its main builds DMat3, DQuat, Mat3, Quat, Matrix3, Rotation3 and
#     UnitQuaternion with those crates' own constructors from known angles,
#     decomposes them with rotseq (scalar, by type and by SequenceKind, and
#     batch, `decompose_batch_of`) and compares with the known angles. It
#     compiles only if rotseq got the same glam and nalgebra as the user's;
#     it is resolved two ways (all three dependencies at once; glam and
#     nalgebra locked first, rotseq added later), and where Cargo gives
#     rotseq other versions the README's `cargo update` fix is applied,
#     printed, and must work.
#
# All builds are debug and share one target dir, target/ci/deps/target (not
# target/: the main build's artifacts stay as they are), so the second
# combination rebuilds only glam, nalgebra and what depends on them. Each
# combination prints what it ran and how long it took; any failure exits
# non-zero. Widening a range: the line in Cargo.toml and COMBOS below (the
# script fails if COMBOS does not reach both ends of each range).
#
# Usage (from anywhere; needs git, cargo and crates.io):
#   bash scripts/ci/dep_versions.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$PWD

# glam nalgebra: the oldest and the newest release of each range.
COMBOS=("0.30.0 0.34.0" "0.34.3 0.35.0")

base=$root/target/ci/deps
ws=$base/ws
down=$base/downstream
export CARGO_TARGET_DIR=$base/target
mkdir -p "$base"
t_all=$SECONDS

# The declared ranges, read from Cargo.toml: COMBOS must test both ends.
range() { # range NAME -> "LO HI" (minor versions: 0.30 0.35)
  sed -nE "s/^$1 = \">=([0-9]+\.[0-9]+), <([0-9]+\.[0-9]+)\"$/\1 \2/p" Cargo.toml
}
minor() { echo "${1%.*}"; }
minor_before() { # 0.35 -> 0.34
  local ma=${1%.*} mi=${1#*.}
  echo "$ma.$((mi - 1))"
}
for dep in glam nalgebra; do
  read -r lo hi <<< "$(range $dep)" || true
  if [ -z "${lo:-}" ]; then
    echo "error: no line '$dep = \">=A.B, <C.D\"' in Cargo.toml [workspace.dependencies]"
    exit 1
  fi
  col=1; [ $dep = nalgebra ] && col=2
  tested=$(for c in "${COMBOS[@]}"; do minor "$(echo "$c" | cut -d' ' -f$col)"; done | sort -uV)
  oldest=$(echo "$tested" | head -n1); newest=$(echo "$tested" | tail -n1)
  if [ "$oldest" != "$lo" ] || [ "$newest" != "$(minor_before "$hi")" ]; then
    echo "error: Cargo.toml accepts $dep >=$lo, <$hi but COMBOS tests $oldest to $newest:"
    echo "       add the new end to COMBOS in scripts/ci/dep_versions.sh"
    exit 1
  fi
  unset lo hi
done

# The downstream crate's source: the user's types, built by the user's crates.
# manifest GLAM NALGEBRA [ROTSEQ-LINE]: the downstream crate's Cargo.toml.
manifest() {
  cat > "$down/Cargo.toml" << EOF
[package]
name = "rotseq-downstream"
version = "0.0.0"
edition = "2024"
publish = false

# Its own workspace, not the repository's (it lives under target/).
[workspace]

[dependencies]
glam = "=$1"
nalgebra = "=$2"
${3:-}
EOF
}

write_main() {
  mkdir -p "$down/src"
  cat > "$down/src/main.rs" << 'EOF'
//! A user's crate: glam and nalgebra rotations built with their own
//! constructors from known angles, decomposed by rotseq.
use glam::{DMat3, DQuat, EulerRot, Mat3, Quat};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use rotseq::batch::{self, BatchSequence};
use rotseq::{Decomposition, Form, Sequence, SequenceKind, VectorIntrinsic, Zxy, interop};

/// Known angles, away from gimbal lock: element i of a batch.
fn known(i: usize) -> [f64; 3] {
    let t = i as f64;
    [0.3 + 0.001 * t, -0.2 + 0.0005 * t, 1.1 - 0.002 * t]
}

struct Checks {
    run: usize,
    failed: usize,
}

impl Checks {
    fn angles(&mut self, what: &str, got: [f64; 3], want: [f64; 3], tol: f64) {
        self.run += 1;
        let err = (0..3).map(|k| (got[k] - want[k]).abs()).fold(0.0, f64::max);
        if !(err < tol) {
            self.failed += 1;
            eprintln!("FAILED {what}: {got:?}, want {want:?} (error {err:e}, tolerance {tol:e})");
        }
    }
    fn batch<T: rotseq::Real + Into<f64>>(&mut self, what: &str, out: &[Decomposition<T>], tol: f64) {
        for (i, d) in out.iter().enumerate() {
            let a = d.angles.to_array().map(Into::into);
            self.angles(&format!("{what} [{i}]"), a, known(i), tol);
        }
    }
}

fn main() {
    // 300 elements: the copied (quaternion) inputs cross a block boundary.
    let n = 300;
    let a = known(0);
    let (a32, f32tol, f64tol) = (a.map(|x| x as f32), 1e-5, 1e-12);
    let mut c = Checks { run: 0, failed: 0 };
    let zxy = SequenceKind::Zxy;
    let vi = Form::VectorIntrinsic;

    // glam: V1 V2 V3 = Rz(a1) Rx(a2) Ry(a3), the vector intrinsic ZXY.
    let dm = |a: [f64; 3]| DMat3::from_rotation_z(a[0]) * DMat3::from_rotation_x(a[1]) * DMat3::from_rotation_y(a[2]);
    let dq = |a: [f64; 3]| DQuat::from_rotation_z(a[0]) * DQuat::from_rotation_x(a[1]) * DQuat::from_rotation_y(a[2]);
    let m32 = |a: [f32; 3]| Mat3::from_rotation_z(a[0]) * Mat3::from_rotation_x(a[1]) * Mat3::from_rotation_y(a[2]);
    let q32 = |a: [f32; 3]| Quat::from_rotation_z(a[0]) * Quat::from_rotation_x(a[1]) * Quat::from_rotation_y(a[2]);
    let f = |d: Decomposition<f32>| d.angles.to_array().map(f64::from);
    c.angles("DMat3", Zxy::decompose(VectorIntrinsic, &dm(a)).unwrap().angles.to_array(), a, f64tol);
    c.angles("DQuat", Zxy::decompose(VectorIntrinsic, &dq(a)).unwrap().angles.to_array(), a, f64tol);
    c.angles("DMat3 kind", zxy.decompose(vi, &dm(a)).unwrap().angles.to_array(), a, f64tol);
    c.angles("DQuat kind", zxy.decompose(vi, &dq(a)).unwrap().angles.to_array(), a, f64tol);
    c.angles("Mat3", f(Zxy::decompose(VectorIntrinsic, &m32(a32)).unwrap()), a, f32tol);
    c.angles("Quat", f(Zxy::decompose(VectorIntrinsic, &q32(a32)).unwrap()), a, f32tol);
    // glam's own Euler angles, through the map: EulerRot -> (sequence, form).
    for rot in [EulerRot::ZXY, EulerRot::XYZEx, EulerRot::ZYZ] {
        let (seq, form) = interop::glam(rot);
        let b = [0.3, 0.7, 1.1];
        let m = DMat3::from_euler(rot, b[0], b[1], b[2]);
        let d = seq.decompose(form, &m).unwrap();
        c.angles(&format!("DMat3::from_euler({rot:?})"), d.angles.to_array(), b, f64tol);
        let (x, y, z) = m.to_euler(rot);
        c.angles(&format!("to_euler({rot:?})"), [x, y, z], b, f64tol);
    }
    let dms: Vec<DMat3> = (0..n).map(|i| dm(known(i))).collect();
    let dqs: Vec<DQuat> = (0..n).map(|i| dq(known(i))).collect();
    let ms: Vec<Mat3> = (0..n).map(|i| m32(known(i).map(|x| x as f32))).collect();
    let qs: Vec<Quat> = (0..n).map(|i| q32(known(i).map(|x| x as f32))).collect();
    let mut out = batch::buffer::<f64>(n);
    let mut out32 = batch::buffer::<f32>(n);
    Zxy::decompose_batch_of(VectorIntrinsic, &dms, &mut out).unwrap();
    c.batch("batch DMat3", &out, f64tol);
    zxy.decompose_batch_of(vi, &dqs, &mut out).unwrap();
    c.batch("batch DQuat", &out, f64tol);
    Zxy::decompose_batch_of(VectorIntrinsic, &ms, &mut out32).unwrap();
    c.batch("batch Mat3", &out32, f32tol);
    zxy.decompose_batch_of(vi, &qs, &mut out32).unwrap();
    c.batch("batch Quat", &out32, f32tol);

    // nalgebra: the same product of axis rotations.
    let axis = |k: usize, t: f64| match k {
        0 => Rotation3::from_axis_angle(&Vector3::x_axis(), t),
        1 => Rotation3::from_axis_angle(&Vector3::y_axis(), t),
        _ => Rotation3::from_axis_angle(&Vector3::z_axis(), t),
    };
    let uq = |k: usize, t: f64| UnitQuaternion::from_rotation_matrix(&axis(k, t));
    let r = |a: [f64; 3]| axis(2, a[0]) * axis(0, a[1]) * axis(1, a[2]);
    let q = |a: [f64; 3]| uq(2, a[0]) * uq(0, a[1]) * uq(1, a[2]);
    let m: Matrix3<f64> = r(a).into_inner();
    c.angles("Matrix3", Zxy::decompose(VectorIntrinsic, &m).unwrap().angles.to_array(), a, f64tol);
    c.angles("Rotation3", zxy.decompose(vi, &r(a)).unwrap().angles.to_array(), a, f64tol);
    c.angles("UnitQuaternion", Zxy::decompose(VectorIntrinsic, &q(a)).unwrap().angles.to_array(), a, f64tol);
    // nalgebra's own Euler angles: from_euler_angles(roll, pitch, yaw) is XYZ extrinsic.
    let b = [0.3, -0.2, 1.1];
    let e = Rotation3::from_euler_angles(b[0], b[1], b[2]);
    let d = rotseq::Xyz::decompose(rotseq::VectorExtrinsic, &e).unwrap();
    c.angles("Rotation3::from_euler_angles", d.angles.to_array(), b, f64tol);
    let nm: Vec<Matrix3<f64>> = (0..n).map(|i| r(known(i)).into_inner()).collect();
    let nr: Vec<Rotation3<f64>> = (0..n).map(|i| r(known(i))).collect();
    let nq: Vec<UnitQuaternion<f64>> = (0..n).map(|i| q(known(i))).collect();
    Zxy::decompose_batch_of(VectorIntrinsic, &nm, &mut out).unwrap();
    c.batch("batch Matrix3", &out, f64tol);
    zxy.decompose_batch_of(vi, &nr, &mut out).unwrap();
    c.batch("batch Rotation3", &out, f64tol);
    Zxy::decompose_batch_of(VectorIntrinsic, &nq, &mut out).unwrap();
    c.batch("batch UnitQuaternion", &out, f64tol);

    println!("downstream: {} of {} angle checks passed", c.run - c.failed, c.run);
    if c.failed > 0 {
        std::process::exit(1);
    }
}
EOF
}

# step LOG CMD...: runs CMD, its output into LOG; prints the command, its
# time and its test counts, or the end of LOG and exits 1.
step() {
  local log=$1 t=$SECONDS passed
  shift
  if "$@" > "$log" 2>&1; then
    passed=$({ grep -oE '^test result: ok\. [0-9]+ passed' "$log" || true; } | awk '{s += $4} END {print s + 0}')
    if [ "$passed" -gt 0 ]; then
      echo "   ok   $* ($((SECONDS - t)) s; $passed tests passed)"
    else
      echo "   ok   $* ($((SECONDS - t)) s)"
    fi
  else
    tail -n 40 "$log"
    echo "error: '$*' failed with glam $g, nalgebra $n (in $PWD; log $log)"
    exit 1
  fi
}
tree() { # tree [ARGS]: the glam and nalgebra versions rotseq is built with, in $PWD
  cargo tree -q --locked -p rotseq -e normal "$@" --depth 1 --prefix none |
    grep -E '^(glam|nalgebra) v' | sed 's/ (.*//' | sort -u | tr '\n' ' '
}

# align DEP WANT NEWEST, in the downstream crate: rotseq's DEP made the
# user's version WANT, by the README's fix, if it is not already.
align() {
  local have
  have=$(tree | grep -oE "$1 v[0-9.]+" | sed 's/.* v//')
  [ "$have" = "$2" ] && return 0
  if [ "$2" = "$3" ]; then
    echo "   downstream ($flow): rotseq got $1 $have; cargo update -p rotseq"
    cargo update -q -p rotseq
  else
    echo "   downstream ($flow): rotseq got $1 $have; cargo update -p $1@$have --precise $2"
    cargo update -q -p "$1@$have" --precise "$2"
  fi
}
newest_glam=$(for c in "${COMBOS[@]}"; do echo "${c% *}"; done | sort -V | tail -n1)
newest_nalgebra=$(for c in "${COMBOS[@]}"; do echo "${c#* }"; done | sort -V | tail -n1)

for combo in "${COMBOS[@]}"; do
  read -r g n <<< "$combo"
  t0=$SECONDS
  echo "== glam $g, nalgebra $n"
  # A fresh copy of the tracked files as they are in the work tree (tar
  # keeps their mtimes: a second run rebuilds nothing that did not change).
  rm -rf "$ws"
  mkdir -p "$ws"
  git ls-files -z | tar --null -T - -cf - | tar -xf - -C "$ws"
  # Cargo.lock moved to GLAM and NALGEBRA, and only what they need: the two
  # workspace lines pinned to "=GLAM" and "=NALGEBRA" for `cargo update -p`
  # (of the glam rotseq's entry names: "glam 0.30.10" where the lock holds
  # several), then put back, so that the tests build with the ranges users
  # get and the lock at the ends (a plain `--precise` cannot move rotseq's
  # glam alone: nalgebra's optional glam dependencies share the entry).
  cd "$ws"
  cp -p Cargo.toml Cargo.toml.ranges
  sed -i -E -e "s/^glam = \">=[0-9.]+, <[0-9.]+\"$/glam = \"=$g\"/" \
    -e "s/^nalgebra = \">=[0-9.]+, <[0-9.]+\"$/nalgebra = \"=$n\"/" Cargo.toml
  grep -q "^glam = \"=$g\"$" Cargo.toml
  grep -q "^nalgebra = \"=$n\"$" Cargo.toml
  spec=$(awk '/^name = "rotseq"$/ {f = 1} f && /^ "glam/ {gsub(/[", ]/, ""); sub(/glam/, "glam@"); print; exit}' Cargo.lock)
  cargo update -q -p "${spec%@}" -p nalgebra
  mv Cargo.toml.ranges Cargo.toml
  got=$(tree --features glam)
  echo "   rotseq builds with: $got"
  [ "$got" = "glam v$g nalgebra v$n " ] || { echo "error: expected glam v$g and nalgebra v$n"; exit 1; }
  # What these versions declare, checked as for the lockfile's.
  step "$base/msrv.log" python3 "$root/scripts/check_msrv.py"
  sed -n 's/^\(rotseq [0-9.]*: .*dependencies, highest\)/   \1/p' "$base/msrv.log" | sed 's/; declaring none.*//'
  step "$base/interop.log" cargo test -q --locked -p rotseq-tests --test interop
  step "$base/doc.log" cargo test -q --locked -p rotseq --doc --features glam,mint
  # The downstream crate, written two ways: "at-once", a new crate with all
  # three dependencies (Cargo resolves rotseq's ranges to their newest
  # releases, whatever the user's are); "added", glam and nalgebra locked
  # first and rotseq added later (Cargo gives rotseq the lowest locked glam
  # in its range, and nalgebra locks several glams of its own). Where rotseq
  # ends up with another glam or nalgebra than the user's, the fix the
  # README gives is applied and printed, and must work.
  for flow in at-once added; do
    rm -rf "$down"
    mkdir -p "$down"
    cd "$down"
    write_main
    if [ $flow = added ]; then
      manifest "$g" "$n"
      cargo generate-lockfile -q
    fi
    manifest "$g" "$n" "rotseq = { path = \"$ws/core\", features = [\"glam\"] }"
    cargo metadata -q --format-version 1 > /dev/null  # locks what is new, keeps the rest
    # nalgebra first: moving it re-resolves rotseq's glam.
    align nalgebra "$n" "$newest_nalgebra"
    align glam "$g" "$newest_glam"
    got=$(tree)
    [ "$got" = "glam v$g nalgebra v$n " ] || { echo "error: downstream ($flow): rotseq builds with $got"; exit 1; }
    step "$base/downstream.log" cargo run -q --locked
    echo "   downstream ($flow): $(sed -n 's/^downstream: //p' "$base/downstream.log")"
  done
  echo "   glam $g, nalgebra $n: passed in $((SECONDS - t0)) s"
  cd "$root"
done
echo "== dependency versions: ${#COMBOS[@]} combinations passed in $((SECONDS - t_all)) s"
