"""angular_velocity, angle_rates and angular_acceleration against the
module `rotseq emit numpy` writes (functions of the same meaning, generated
as source from the same derivation but evaluated by NumPy), for all 48
forms; the acceleration against central differences of the velocity."""

from __future__ import annotations

import importlib.util
import subprocess
from pathlib import Path
from types import ModuleType
from typing import Any, Tuple

import numpy as np
import pytest
from conftest import ALL_FORMS, cli, is_euler
from numpy.typing import NDArray

import rotseq
from rotseq import FormName, SequenceName

EPS = float(np.finfo(np.float64).eps)
Floats = NDArray[np.float64]


@pytest.fixture(scope="module")
def emitted(tmp_path_factory: pytest.TempPathFactory) -> ModuleType:
    out = subprocess.run([cli(), "emit", "numpy"], capture_output=True, text=True, check=True).stdout
    path = Path(tmp_path_factory.mktemp("emit")) / "rotseq_emitted.py"
    path.write_text(out)
    spec = importlib.util.spec_from_file_location("rotseq_emitted", path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def stem(seq: str, form: str) -> str:
    return f"{seq.lower()}_{form.replace('-', '_')}"


def rate_inputs(seq: str, rng: np.random.Generator, n: int = 400) -> Tuple[Floats, Floats]:
    """Random angles and rates, a quarter of them 1e-1 ... 1e-8 from lock."""
    a = rng.uniform(-np.pi, np.pi, (n, 3))
    lock = [0.0, np.pi] if is_euler(seq) else [np.pi / 2, -np.pi / 2]
    near = rng.choice(lock, n // 4) + 10.0 ** rng.uniform(-8, -1, n // 4) * rng.choice([-1.0, 1.0], n // 4)
    a[: n // 4, 1] = near
    return a, rng.uniform(-3, 3, (n, 3))


def singular_inputs(seq: str, rng: np.random.Generator) -> Tuple[Floats, Floats]:
    """Euler at sin(0) = 0 exactly, a huge w next to lock (the division
    overflows), NaN and inf components, one ordinary."""
    euler = is_euler(seq)
    a = rng.uniform(-np.pi, np.pi, (4, 3))
    a[:, 1] = [0.0 if euler else np.pi / 2, 1e-300 if euler else np.pi / 2, 0.5, 0.5]
    w = rng.uniform(-3, 3, (4, 3))
    w[1] *= 1e300
    w[2, 0] = np.nan
    w[3, 1] = np.inf
    return a, w


def close(ours: NDArray[Any], theirs: NDArray[Any], scale: NDArray[Any], eps: float) -> bool:
    """Within `eps` per unit of `scale` (per row), NaN in the same places."""
    if not np.array_equal(np.isnan(ours), np.isnan(theirs)):
        return False
    d = np.nan_to_num(np.abs(ours - theirs)) / np.maximum(scale, 1.0)[..., None]
    return bool(d.max(initial=0.0) <= eps)


@pytest.mark.parametrize("seq,form", ALL_FORMS)
def test_angular_velocity_equals_the_emitted_module(
    seq: SequenceName, form: FormName, emitted: ModuleType, rng: np.random.Generator
) -> None:
    a, r = rate_inputs(seq, rng)
    wm, wf = rotseq.angular_velocity(a, r, seq, form)
    em, ef = getattr(emitted, f"{stem(seq, form)}_angular_velocity")(a, r)
    scale = np.abs(r).max(axis=-1)
    assert close(wm, em, scale, 8 * EPS) and close(wf, ef, scale, 8 * EPS)
    assert wm.shape == a.shape and wm.dtype == np.float64


@pytest.mark.parametrize("seq,form", ALL_FORMS)
def test_angle_rates_equal_the_emitted_module(
    seq: SequenceName, form: FormName, emitted: ModuleType, rng: np.random.Generator
) -> None:
    a, r = rate_inputs(seq, rng)
    wm, wf = rotseq.angular_velocity(a, r, seq, form)
    emitted_rates = getattr(emitted, f"{stem(seq, form)}_angle_rates")
    ours, singular = rotseq.angle_rates(a, wm, seq, form)
    theirs, their_singular = emitted_rates(a, wm)
    assert not np.any(singular) and np.array_equal(singular, their_singular)
    # The division by the lock factor magnifies rounding: relative to it.
    lock = np.abs(np.sin(a[:, 1]) if is_euler(seq) else np.cos(a[:, 1]))
    assert close(ours * lock[:, None], theirs * lock[:, None], np.abs(wm).max(axis=-1), 16 * EPS)
    # Round trip: the rates come back, from moving and from fixed coordinates.
    tol = 64 * EPS * np.abs(r).max(axis=-1) / lock
    assert np.all(np.abs(ours - r).max(axis=-1) <= tol)
    from_fixed, _ = rotseq.angle_rates(a, wf, seq, form, fixed=True)
    assert np.all(np.abs(from_fixed - r).max(axis=-1) <= tol)
    # Singular exactly where the emitted functions are; NaN there and for NaN input.
    sa, sw = singular_inputs(seq, rng)
    ours, singular = rotseq.angle_rates(sa, sw, seq, form)
    theirs, their_singular = emitted_rates(sa, sw)
    assert np.array_equal(singular, their_singular)
    assert np.array_equal(np.isnan(ours), np.isnan(theirs))
    assert list(singular) == [is_euler(seq), True, False, False]


def test_degrees_broadcasting_and_float32(emitted: ModuleType, rng: np.random.Generator) -> None:
    a, r = rate_inputs("ZXY", rng, 40)
    wm, wf = rotseq.angular_velocity(a, r, "ZXY")
    dm, df = rotseq.angular_velocity(np.rad2deg(a), np.rad2deg(r), "ZXY", degrees=True)
    assert np.abs(dm - np.rad2deg(wm)).max() < 1e-12 and np.abs(df - np.rad2deg(wf)).max() < 1e-12
    back, _ = rotseq.angle_rates(np.rad2deg(a), dm, "ZXY", degrees=True)
    assert np.abs(back - np.rad2deg(r)).max() < 1e-6
    # One rate triple broadcast over the frames, as the emitted module does.
    one = np.array([0.5, -1.0, 2.0])
    bm, _ = rotseq.angular_velocity(a, one, "ZXY")
    em, _ = emitted.zxy_frame_intrinsic_angular_velocity(a, one)
    assert bm.shape == (40, 3) and np.abs(bm - em).max() < 8 * EPS * 2
    # A (2, 20, 3) batch: the same answers element for element.
    b2, _ = rotseq.angular_velocity(a.reshape(2, 20, 3), r.reshape(2, 20, 3), "ZXY")
    assert np.array_equal(b2.reshape(-1, 3), wm)
    w32, _ = rotseq.angular_velocity(a.astype(np.float32), r.astype(np.float32), "ZXY")
    r32, s32 = rotseq.angle_rates(a.astype(np.float32), w32, "ZXY")
    assert w32.dtype == np.float32 and r32.dtype == np.float32
    assert np.abs(w32 - wm).max() < 1e-5 * np.abs(r).max()
    # float32 with float64: float64.
    assert rotseq.angular_velocity(a.astype(np.float32), r, "ZXY")[0].dtype == np.float64
    # A single triple: a NumPy scalar flag.
    rates, singular = rotseq.angle_rates(a[0], wm[0], "ZXY")
    assert rates.shape == (3,) and isinstance(singular, np.bool_)


@pytest.mark.parametrize("seq,form", ALL_FORMS)
def test_angular_acceleration_is_the_derivative_of_the_velocity(
    seq: SequenceName, form: FormName, rng: np.random.Generator
) -> None:
    # a(t) = a + t r + t^2 / 2 dd, so da/dt = r + t dd: alpha(0) is the
    # central difference of w(a(t), da/dt(t)).
    a, r = rate_inputs(seq, rng, 200)
    dd = rng.uniform(-3, 3, a.shape)
    h = 1e-5

    def w(t: float) -> Tuple[NDArray[Any], NDArray[Any]]:
        return rotseq.angular_velocity(a + t * r + t * t / 2 * dd, r + t * dd, seq, form)

    (pm, pf), (mm, mf) = w(h), w(-h)
    am, af = rotseq.angular_acceleration(a, r, dd, seq, form)
    scale = (np.abs(r).max(axis=-1) + 1) ** 2 + np.abs(dd).max(axis=-1)
    assert np.all(np.abs(am - (pm - mm) / (2 * h)).max(axis=-1) < 1e-8 * scale)
    assert np.all(np.abs(af - (pf - mf) / (2 * h)).max(axis=-1) < 1e-8 * scale)
    ad, _ = rotseq.angular_acceleration(np.rad2deg(a), np.rad2deg(r), np.rad2deg(dd), seq, form, degrees=True)
    assert np.abs(ad - np.rad2deg(am)).max() < 1e-9 * scale.max()


def test_rate_errors() -> None:
    with pytest.raises(ValueError, match="do not broadcast"):
        rotseq.angular_velocity(np.zeros((4, 3)), np.zeros((5, 3)), "XYZ")
    with pytest.raises(ValueError, match=r"expected shape \(\.\.\., 3\)"):
        rotseq.angle_rates(np.zeros((4, 2)), np.zeros((4, 2)), "XYZ")
    with pytest.raises(ValueError, match="4 axes"):
        rotseq.angular_acceleration(np.zeros(3), np.zeros(3), np.zeros(3), "XYZx")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="unknown form"):
        rotseq.angular_velocity(np.zeros(3), np.zeros(3), "XYZ", "frame")  # type: ignore[arg-type]
