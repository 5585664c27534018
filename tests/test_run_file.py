"""A coupled run's HDF5 file opens as one labelled dataset: `xarray.open_dataset(path)` gives its
rows on named dimensions (time, dof, tank, probe, pressure_probe) with their units, the same
numbers the run returned, and the run's inputs in the attributes."""
import numpy as np
import pytest

from hybrid.model.setup import Setup
from hybrid.timedomain.recorded import recorded_time
from hybrid.timedomain.runs import run_regular


@pytest.fixture(scope="module")
def vof_run(tmp_path_factory, coarse_fpso):
    case, db = coarse_fpso
    setup = Setup.build(case, fill=0.18, model="vof", db=db, vof_cells=(24, 17))
    path = tmp_path_factory.mktemp("run") / "run.h5"
    return path, run_regular(setup, 0.6, start="periodic", max_duration=3.0, path=path)


def test_xarray_reads_a_stored_coupled_run_on_named_dimensions(vof_run):
    import xarray as xr

    path, res = vof_run
    h = res.history
    with xr.open_dataset(path) as ds:
        assert ds.x.dims == ("time", "dof") and ds.tank_load.dims == ("time", "tank", "dof")
        assert ds.probes.dims == ("time", "probe") and ds.pressure.dims == ("time", "pressure_probe")
        assert list(ds.dof.values) == ["surge", "sway", "heave", "roll", "pitch", "yaw"]
        assert list(ds.tank.values) == ["aft", "fore"]
        assert ds.time.attrs["units"] == "s" and ds.pressure.attrs["units"] == "Pa" and ds.eta.attrs["units"] == "m"
        assert np.array_equal(ds.time.values, h["time"]) and ds.time.size > 20
        assert np.array_equal(ds.x.sel(dof="roll").values, h["x"][:, 3])
        assert np.array_equal(ds.tank_load.sel(tank="fore").values, h["tank_load"][:, 1])
        assert ds.attrs["input_omega_rad_s"] == 0.6 and ds.attrs["input_tank_model"] == "vof"
        # the record in memory is the same dataset, on the same dimensions and with the same units
        mem = res.dataset
        for name in ("x", "eta", "tank_load", "probes", "pressure", "pressure_max", "pressure_wet"):
            assert mem[name].dims == ds[name].dims and mem[name].attrs["units"] == ds[name].attrs["units"], name
            assert np.array_equal(mem[name].values, ds[name].values), name
        assert list(mem.probe.values) == list(ds.probe.values) and mem.attrs["cpu_time_s"] > 0


def test_a_run_file_from_before_the_named_dimensions_is_still_read(tmp_path):
    import h5py

    with h5py.File(tmp_path / "old.h5", "w") as h:
        h.create_dataset("t", data=np.arange(3.0))
    with h5py.File(tmp_path / "old.h5", "r") as h:
        assert list(recorded_time(h)[()]) == [0.0, 1.0, 2.0]


def test_the_tanks_kinetic_energy_is_recorded_for_vof_sections_only(vof_run, coarse_fpso):
    """The row added by one entry in hybrid.timedomain.recorded: each VOF section's kinetic energy
    relative to the tank (J, its per-metre value times the section's length), sloshing from its
    periodic start; none for linear tanks."""
    import xarray as xr

    path, res = vof_run
    with xr.open_dataset(path) as ds:
        ke = ds.tank_kinetic_energy
        assert ke.dims == ("time", "tank") and ke.attrs["units"] == "J"
        assert np.all(ke.values > 0) and np.array_equal(ke.values, res.history["tank_kinetic_energy"])
    # a fresh run's last row is the sections' own energy at the end
    case, db = coarse_fpso
    setup = Setup.build(case, fill=0.18, model="vof", db=db, vof_cells=(24, 17))
    from hybrid.model.waves import RegularWave
    from hybrid.timedomain.coupled import CoupledRun
    from hybrid.timedomain.simulation import run_for

    tanks = setup.tanks()
    run = CoupledRun(setup.ship, tanks, RegularWave(1.0, 0.6, 90.0, 10.0).bind(db), setup.time_step(0.6))
    h, _ = run_for(run, 2.0)
    own = [tk.tank.kinetic_energy() * tk.width for tk in tanks]
    np.testing.assert_array_equal(h["tank_kinetic_energy"][-1], own)
    assert h["tank_kinetic_energy"][0].max() < 1e-9 * max(own)       # from rest: no flow at t = 0
    lin = Setup.build(case, fill=0.18, model="linear", db=db)
    h, _ = run_for(CoupledRun(lin.ship, lin.tanks(), None, 0.1), 0.5)
    assert np.all(h["tank_kinetic_energy"] == 0.0)
