"""Model.equilibrium, modes and frequency_response: the analyses of the
commands of the same names (the same report text), and their invariants."""
import os

import numpy as np
import pytest

import railcar
from conftest import CAR, SOURCE, railcar_cli


def test_equilibrium_is_the_commands_and_carries_the_weight():
    car = railcar.load(CAR)
    eq = car.equilibrium()
    assert eq["found"]
    assert eq["report"] in railcar_cli("equilibrium", CAR).stdout
    # The wheel/rail contacts carry the whole weight: Newton stops at max |Q_i| <= 1e-11 W
    # (static_equilibrium.hpp), so the sum is the weight to that and round-off.
    wheels = sum(c["force"] for c in eq["connectors"] if c["type"] == "wheel_rail_contact")
    assert wheels == pytest.approx(eq["total_weight"], rel=1e-9)
    assert eq["total_weight"] == pytest.approx(car.total_weight, rel=1e-12)
    assert set(eq["q"]) == set(car.dofs)


def test_modes_as_the_command_with_friction_choices():
    car = railcar.load(CAR)
    for friction in ("sliding", "locked"):
        m = car.modes(friction=friction)
        cli = railcar_cli("modes", CAR, "--friction", friction).stdout
        assert m["report"] and m["report"] in cli
        assert m["linearisation"] in cli
        f = [x["frequency"] for x in m["modes"] if x["oscillatory"]]
        assert f == sorted(f) and all(x > 0 for x in f)
        n = len(m["dofs"])
        assert m["M"].shape == (n, n) and np.allclose(m["M"], m["M"].T)  # a mass matrix is symmetric
    undamped = car.modes(damping=False)
    assert all(abs(x["damping_ratio"]) < 1e-6 for x in undamped["modes"] if x["oscillatory"])
    with pytest.raises(railcar.BadInput, match="friction"):
        car.modes(friction="glued")


def test_frequency_response_as_the_command():
    car = railcar.load(CAR)
    fr = car.frequency_response(from_hz=0.5, to_hz=5, points=12, speed=10)
    cli = railcar_cli("frequency-response", CAR, "--from", "0.5", "--to", "5", "--points", "12", "--speed", "10").stdout
    assert fr["report"] and fr["report"] in cli
    f = fr["frequency"]
    assert len(f) == 12 and f[0] == 0.5 and f[-1] == pytest.approx(5, rel=1e-15)
    assert fr["roll_per_crosslevel"].dtype == np.complex128 and len(fr["bounce_per_vertical"]) == 12
    own = car.frequency_response(frequencies=[1.0, 2.0], speed=10)
    assert list(own["frequency"]) == [1.0, 2.0]
    # The same frequency gives the same response whichever grid it is on.
    grid = car.frequency_response(frequencies=[f[3]], speed=10)
    assert grid["bounce_per_vertical"][0] == fr["bounce_per_vertical"][3]


def test_amplitude_linearises_by_describing_functions_as_the_command():
    car = railcar.load(CAR)
    m = car.modes(amplitude=0.002)
    cli = railcar_cli("modes", CAR, "--amplitude", "0.002").stdout
    assert m["report"] and m["report"] in cli
    assert m["linearisation"] in cli
    # Not the about-rest result: the sliding wedges get an equivalent damping.
    assert m["report"] != car.modes()["report"]
    fr = car.frequency_response(frequencies=[1.0], speed=10, amplitude=0.002)
    cli = railcar_cli("frequency-response", CAR, "--amplitude", "0.002", "--from", "1", "--to", "2", "--points", "2",
                      "--speed", "10").stdout
    assert fr["linearisation"] in cli
    assert fr["roll_per_crosslevel"][0] != car.frequency_response(frequencies=[1.0], speed=10)["roll_per_crosslevel"][0]
    for bad in (0, 1e-7, 0.2, float("nan")):
        with pytest.raises(railcar.BadInput, match="amplitude: expected a number in"):
            car.modes(amplitude=bad)
    with pytest.raises(railcar.BadInput, match="exclude each other"):
        car.frequency_response(frequencies=[1.0], friction="locked", amplitude=0.002)


def test_curving_is_the_commands_and_balances_the_curve():
    # The free wheelset on a 500 m curve without cant (docs/curving.md "Checks"):
    # the rails' net lateral force is m V^2 k to the solver's tolerance.
    car_path = os.path.join(SOURCE, "assemblies", "wheelset_free.toml")
    car = railcar.load(car_path)
    c = car.curving(radius=500, speeds=[10, 20])
    cli = railcar_cli("curving", car_path, "--radius", "500", "--speeds", "10,20").stdout
    assert c["report"] and c["report"] in cli
    assert [p["speed"] for p in c["points"]] == [10, 20]
    for p in c["points"]:
        assert p["found"], p["status"]
        (w,) = p["wheelsets"]
        assert w["lateral_force"] == pytest.approx(1427.0 * p["speed"] ** 2 / 500, rel=1e-8)
        assert len(w["L/V"]) == 2 and len(w["nadal"]) == 2
        assert w["flange_contact"] == "n/a"  # the cone law: no flange
        assert w["wheel_climb"] == "n/a"  # no contact table
    with pytest.raises(railcar.BadInput, match="friction"):
        car.curving(radius=500, speeds=[10], friction="glued")
    with pytest.raises(railcar.BadInput, match="radius"):
        car.curving(radius=5, speeds=[10])
