"""The ship's radiation model assembled from a database."""
import analytic as an
import numpy as np
import pytest
from test_database import make_db

from hybrid.hydro.radiation import build_radiation_model, roll_natural_frequency


def test_roll_natural_frequency_closed_form():
    db = make_db(n=40)
    db.omega = np.linspace(0.1, 2.0, 40)
    m, i44, a44, a22, a24, c44 = 1e4, 2e6, 1e6, 5e3, 4e4, 1.5e6
    db.inertia_matrix = np.diag([m, m, m, i44, i44, i44])
    db.added_mass[:] = 0.0
    db.added_mass[:, 3, 3], db.added_mass[:, 1, 1] = a44, a22
    db.added_mass[:, 1, 3] = db.added_mass[:, 3, 1] = a24
    db.hydrostatic_stiffness = np.diag([0, 0, 1e5, c44, 1e7, 0])
    assert roll_natural_frequency(db, False) == pytest.approx(np.sqrt(c44 / (i44 + a44)), rel=1e-3)
    assert roll_natural_frequency(db, True) == pytest.approx(np.sqrt(c44 / (i44 + a44 - a24**2 / (m + a22))), rel=1e-3)


def test_model_from_an_analytic_database_reproduces_the_pair():
    a, b, c = an.make_pair()
    w = an.bem_like_grid(a, b, c, n=40)
    db = make_db(n=w.size)
    db.omega = w
    db.added_mass[:] = 0.0
    db.radiation_damping[:] = 0.0
    db.added_mass[:, 3, 3] = an.added_mass_minus_inf(w, a, b, c) + 3e5
    db.radiation_damping[:, 3, 3] = an.damping(w, a, b, c)
    db.added_mass_inf = None                             # A(inf) must then come from Ogilvie
    model = build_radiation_model(db, correction="kim", t_max=60.0, dt=0.05)
    assert "Ogilvie" in model.added_mass_inf_source
    assert model.added_mass_inf[3, 3] == pytest.approx(3e5, abs=0.005 * np.ptp(db.added_mass[:, 3, 3]))
    exact = an.kernel(model.t, a, b, c)
    assert np.max(np.abs(model.kernel[:, 3, 3] - exact)) < 0.02 * np.max(np.abs(exact))
    assert model.state_space_error < 0.02
    for kind in ("convolution", "state_space"):
        mem = model.memory(0.1, kind)
        assert mem.implicit_matrix.shape == (6, 6)
    with pytest.raises(ValueError, match="memory must be"):
        model.memory(0.1, "fft")
