import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

import pytest


@pytest.fixture(scope="session")
def coarse_fpso(tmp_path_factory):
    """(case, database) of the coarse FPSO, its BEM run once per test session."""
    from bodies import coarse_fpso_case

    from hybrid.hydro.bem import bem_database

    case = coarse_fpso_case(tmp_path_factory.mktemp("fpso"))
    db, _, _ = bem_database(case, progress=False)
    return case, db
