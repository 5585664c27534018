"""The package's numba cache does not outlive the sources it was compiled from (vof2d._cache)."""
from vof2d._cache import STAMP, guard


def test_the_cache_is_emptied_when_any_source_changes_and_kept_otherwise(tmp_path):
    (tmp_path / "a.py").write_text("x = 1\n")
    (tmp_path / "b.py").write_text("y = 2\n")
    cache = tmp_path / "__pycache__"
    cache.mkdir()
    (cache / "a.f-1.py311.nbi").write_text("old")
    (cache / "a.f-1.py311.0.nbc").write_text("old")
    (cache / "a.cpython-311.pyc").write_text("python's own")
    assert guard(tmp_path)                        # no stamp yet: emptied, stamped
    assert not list(cache.glob("*.nb?")) and (cache / "a.cpython-311.pyc").exists() and (cache / STAMP).exists()
    (cache / "a.f-1.py311.nbi").write_text("new")
    assert not guard(tmp_path)                    # same sources: kept
    assert (cache / "a.f-1.py311.nbi").exists()
    (tmp_path / "b.py").write_text("y = 3\n")     # a change in another file than the kernel's own
    assert guard(tmp_path)
    assert not (cache / "a.f-1.py311.nbi").exists()
