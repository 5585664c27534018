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
