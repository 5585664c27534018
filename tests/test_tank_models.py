"""Every tank model of the FPSO satisfies the interface its callers use (hybrid.model.tanks.TankModel,
and FrequencyDomainTank for the models with a frequency-domain counterpart): each member is
there, each method takes the protocol's arguments (more only with defaults), and the members
answer in their shapes."""
import inspect
from pathlib import Path

import numpy as np
import pytest

from hybrid.input.case import load_case
from hybrid.model.ship import ShipState
from hybrid.model.tanks import FrequencyDomainTank, TankModel, build_tanks

CASE = Path(__file__).parents[1] / "cases" / "fpso.toml"


def _protocol_methods(protocol):
    return {n: m for n, m in vars(protocol).items() if inspect.isfunction(m) and not n.startswith("_")}


@pytest.mark.parametrize("model", ["rigid", "linear", "vof"])
def test_each_model_satisfies_the_tank_interface(model):
    case = load_case(CASE)
    tanks = build_tanks(case, 0.37, model, vof_cells=(24, 17))
    assert len(tanks) == len(case.tanks)
    for tk in tanks:
        assert isinstance(tk, TankModel), f"{model}: misses a member of TankModel"
        assert isinstance(tk, FrequencyDomainTank) == (model in ("rigid", "linear"))
        for protocol in (TankModel, FrequencyDomainTank) if model != "vof" else (TankModel,):
            for name, method in _protocol_methods(protocol).items():
                want = list(inspect.signature(method).parameters)[1:]
                sig = inspect.signature(getattr(tk, name)).parameters
                have = list(sig)
                # the protocol's arguments first, in its order; anything more has a default
                assert have[:len(want)] == want, f"{model}.{name}{tuple(have)} is not the protocol's {tuple(want)}"
                assert all(sig[p].default is not inspect.Parameter.empty for p in have[len(want):]), (model, name)
        assert tk.kind == model and tk.name in {s.name for s in case.tanks}
        still = ShipState(0.0, np.zeros(6), np.zeros(6), np.zeros(6))
        assert tk.advance(0.1, still, ShipState(0.1, np.zeros(6), np.zeros(6), np.zeros(6))).shape == (6,)
        assert tk.substeps >= 0 and isinstance(tk.probes(), dict)
        value, peak, wet = tk.pressures()
        assert len(value) == len(peak) == len(wet) == len(tk.pressure_names)


def test_a_variant_is_passed_whole_from_a_spec_to_its_setup(coarse_fpso):
    """The sweep's specs and a Setup carry the same frozen record (hybrid.model.variant): the spec's
    variant builds the Setup whose variant it is, and its tanks are of that model, grid and damping."""
    from hybrid.model.setup import Setup
    from hybrid.model.variant import Variant
    from hybrid.studies.sweep import MultisineSpec, RunSpec

    case, db = coarse_fpso
    spec = RunSpec(0.6, model="vof", fill=0.37, tank_damping_ratio=0.02, vof_cells=[24, 17])
    v = spec.variant
    assert v == Variant("vof", 0.37, 0.02, None, (24, 17), None) and hash(v) == hash(Variant.of(spec))
    assert MultisineSpec(1.0, 100.0, (0.3, 1.0), 300.0, **v.fields()).variant == v
    setup = Setup.for_variant(case, v, db=db)
    assert setup.variant == v and setup.fill == 0.37 and setup.vof_cells == (24, 17)
    tanks = setup.tanks()
    assert [tk.kind for tk in tanks] == ["vof", "vof"] and tanks[0].tank.n0 == 24
    lin = Setup.for_variant(case, Variant("linear", 0.37, tank_damping_ratio=0.02), db=db).tanks()
    assert all(float(p.zeta[0]) == 0.02 for tk in lin for p, _ in tk.planes)
