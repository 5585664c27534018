"""The package's shape holds: hybrid's stages import only the stages below them (import-linter's
contracts in pyproject.toml, which also keep irf and vof2d free of hybrid and of each other),
ruff finds nothing, and hybrid's top level is its stages and the command line."""
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parents[1]
BIN = Path(sys.executable).parent


def run(tool, *args, cwd=ROOT, env=None):
    return subprocess.run([str(BIN / tool), *args], cwd=cwd, capture_output=True, text=True, env=env)


def test_ruff_finds_nothing():
    out = run("ruff", "check", ".")
    assert out.returncode == 0, out.stdout + out.stderr


def test_every_import_contract_is_kept():
    out = run("lint-imports")
    assert out.returncode == 0 and "0 broken" in out.stdout, out.stdout + out.stderr


def test_an_import_from_a_stage_above_breaks_the_layers(tmp_path):
    """The layers contract can fail: the model importing the studies is found and named."""
    import os

    shutil.copytree(ROOT / "hybrid", tmp_path / "hybrid", ignore=shutil.ignore_patterns("__pycache__"))
    for pkg in ("irf", "vof2d"):
        shutil.copytree(ROOT / pkg, tmp_path / pkg, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(ROOT / "pyproject.toml", tmp_path / "pyproject.toml")
    with open(tmp_path / "hybrid" / "model" / "frequency.py", "a") as f:
        f.write("\nfrom hybrid.studies import sweep  # noqa: E402, F401\n")
    out = run("lint-imports", cwd=tmp_path, env={**os.environ, "PYTHONPATH": str(tmp_path)})
    assert out.returncode != 0, out.stdout
    assert "hybrid.model.frequency -> hybrid.studies.sweep" in out.stdout


def test_hybrids_top_level_is_its_stages_and_the_command_line():
    top = ROOT / "hybrid"
    modules = sorted(p.name for p in top.glob("*.py") if p.name not in ("__init__.py", "__main__.py"))
    packages = sorted(p.name for p in top.iterdir() if (p / "__init__.py").exists())
    assert len(modules) <= 2, modules
    assert {"input", "analysis", "figures", "hydro", "model", "timedomain", "studies", "collision"} <= set(packages)
    doc = (top / "__init__.py").read_text()
    assert all(f"hybrid.{p}" in doc for p in packages), "every stage named in hybrid/__init__.py"
