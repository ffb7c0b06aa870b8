"""The one rule between layers (DESIGN.md), checked by import-linter's contracts in pyproject.toml."""
import pathlib
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _lint_imports():
    exe = shutil.which("lint-imports") or str(pathlib.Path(sys.executable).with_name("lint-imports"))
    return subprocess.run([exe, "--config", str(ROOT / "pyproject.toml")], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)


def test_contracts_are_kept():
    run = _lint_imports()
    assert run.returncode == 0, run.stdout + run.stderr
    assert "3 kept, 0 broken" in run.stdout


def _lint_copy_with(tmp_path, module, line):
    """lint-imports on a copy of the tree where `module` (a path) gains the import `line`."""
    for pkg in ("core", "glemu", "d3demu"):
        shutil.copytree(ROOT / pkg, tmp_path / pkg, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    with open(tmp_path / module, "a") as f:
        f.write(f"\n{line}  # noqa\n")
    exe = shutil.which("lint-imports") or str(pathlib.Path(sys.executable).with_name("lint-imports"))
    return subprocess.run([exe, "--config", str(tmp_path / "pyproject.toml")], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300,
                          env={"PYTHONPATH": str(tmp_path), "PATH": "/usr/bin:/bin"})


def test_a_forbidden_import_breaks_the_contract(tmp_path):
    """The contract can fail: a copy of the tree where core imports glemu breaks it."""
    run = _lint_copy_with(tmp_path, "core/codes.py", "import glemu.enums")
    assert run.returncode != 0
    assert "BROKEN" in run.stdout


def test_an_upward_import_in_glemu_breaks_its_layers(tmp_path):
    """glemu's layers import downward only: the state record importing a feature (as it
    once did, lazily, inside a method) breaks the layers contract, and only that one."""
    run = _lint_copy_with(tmp_path, "glemu/state.py",
                          "def _f():\n    from .lighting import LightingState")
    assert run.returncode != 0
    assert "glemu imports downward only BROKEN" in run.stdout
    assert "2 kept, 1 broken" in run.stdout
