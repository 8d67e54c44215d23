"""The many-trials examples (python/examples): a folder of trials through
ProcessPoolExecutor and through Dask's LocalCluster gives, for every trial,
the JointAngles a serial read_trial(...).joint_angles(...) gives."""

import importlib.util
import pickle
import shutil
import subprocess
import sys
from pathlib import Path
from types import ModuleType
from typing import Any, Dict

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "python" / "examples"
GAIT = ROOT / "tests" / "data" / "c3d-org-sample03" / "gait-pig-nz.c3d"
COPIES = 4


def example(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    assert spec is not None and spec.loader is not None, name
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    trials = tmp_path / "trials"
    trials.mkdir()
    for k in range(COPIES):
        shutil.copy(GAIT, trials / f"walk{k:02}.c3d")
    # Not a trial: the examples take *.c3d only.
    (trials / "notes.txt").write_text("not a trial\n")
    return trials


def run_example(script: str, folder: Path, tmp_path: Path, workers: int) -> Dict[str, Dict[str, Any]]:
    saved = tmp_path / f"{script}.pkl"
    out = subprocess.run(
        [sys.executable, str(EXAMPLES / f"{script}.py"), str(folder), "--workers", str(workers), "--save", str(saved)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert out.returncode == 0, out.stderr
    assert f"{COPIES} trials, 6 joints each, {workers} worker(s):" in out.stdout, out.stdout
    with open(saved, "rb") as f:
        results: Dict[str, Dict[str, Any]] = pickle.load(f)
    return results


def check(results: Dict[str, Dict[str, Any]], module: ModuleType, folder: Path) -> None:
    assert sorted(results) == [f"walk{k:02}.c3d" for k in range(COPIES)]
    presets = [j[0] for j in module.JOINTS]
    for name, joints in results.items():
        assert list(joints) == presets
        _, serial = module.gait_angles(str(folder / name))
        for preset in presets:
            # Pickled across processes, equal to the serial result exactly.
            assert joints[preset] == serial[preset], (name, preset)
            assert joints[preset].missing.sum() < len(joints[preset])


def test_process_pool_example(folder: Path, tmp_path: Path) -> None:
    results = run_example("trials_process_pool", folder, tmp_path, 2)
    check(results, example("trials_process_pool"), folder)


def test_dask_example(folder: Path, tmp_path: Path) -> None:
    try:
        import dask.distributed  # noqa: F401
    except ImportError:
        pytest.fail(
            'dask.distributed is not installed: the Dask example needs pip install "dask[distributed]" in the test venv'
        )
    results = run_example("trials_dask", folder, tmp_path, 2)
    check(results, example("trials_dask"), folder)
