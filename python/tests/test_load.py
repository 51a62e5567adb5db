"""railcar.load and what a Model shows: the DOFs, bodies, connectors and
parameters of the listing car (as `railcar describe` lists them), overrides
validated like --set with the command's messages."""
import pytest

import railcar
from conftest import CAR, railcar_cli


def test_inspect_listing_car():
    car = railcar.load(CAR)
    # The DOFs `railcar describe` lists, by name and count.
    described = railcar_cli("describe", CAR, "--no-equilibrium").stdout
    assert f"{len(car.dofs)} DOFs" in described
    for name in car.dofs:
        assert name in described
    assert car.states == car.dofs + [d + ".rate" for d in car.dofs]
    assert set(car.independent_dofs) <= set(car.dofs)
    bodies = {b["name"]: b for b in car.bodies}
    assert "carbody" in bodies and bodies["carbody"]["source"].startswith(CAR + ":")
    connectors = {c["name"]: c for c in car.connectors}
    assert any(c["type"] == "wheel_rail_contact" for c in connectors.values())
    assert car.parameters["solver.numerics"] == "listing"
    assert car.parameters["solver.step"] == 1e-4
    assert car.rail["type"] == "listing_random"
    assert "carbody.roll" in car.channels and car.channels["carbody.roll"] == "rad"
    assert car.total_weight > 0


def test_set_changes_parameters_like_the_command_line():
    car = railcar.load(CAR, set={"solver.speed": 11.5, "solver.numerics": "exact"})
    assert car.parameters["solver.speed"] == 11.5
    assert car.parameters["solver.numerics"] == "exact"
    assert car.sets == ["solver.speed=11.5", "solver.numerics=exact"]
    heavier = car.with_set({"parameters.MC": 120000.0})
    assert heavier.total_weight > car.total_weight
    assert car.sets == ["solver.speed=11.5", "solver.numerics=exact"]  # unchanged
    car.set(["solver.duration=0.5"])  # the command line's own text works too
    assert car.parameters["solver.duration"] == 0.5


def test_bad_set_raises_the_command_line_message():
    bad = "parameters.MC=-5"
    with pytest.raises(railcar.BadInput) as e:
        railcar.load(CAR, set=[bad])
    cli = railcar_cli("describe", CAR, "--no-equilibrium", "--set", bad, check=False)
    assert cli.returncode == 2
    assert str(e.value) == cli.stderr  # the same `file:line:col: error:` lines
    assert ": error: " in str(e.value)


def test_unknown_key_is_named_with_its_position():
    with pytest.raises(railcar.BadInput) as e:
        railcar.load(CAR, set={"body.carbodyy.mass": 1.0})
    assert str(e.value).startswith("--set:1:")
    car = railcar.load(CAR)
    with pytest.raises(railcar.BadInput):
        car.set({"solver.step": -1.0})
    assert car.sets == []  # a rejected override leaves the model as it was


def test_missing_file():
    with pytest.raises(railcar.BadInput) as e:
        railcar.load("no/such/car.toml")
    assert "no/such/car.toml" in str(e.value)


def test_model_pickles_as_file_and_overrides():
    import pickle
    car = railcar.load(CAR, set={"solver.speed": 9.0})
    back = pickle.loads(pickle.dumps(car))
    assert back.sets == car.sets and back.dofs == car.dofs


def test_a_changed_file_is_refused_not_run_under_the_old_dofs(tmp_path):
    import os
    import shutil
    car_file, truck_file = tmp_path / "car.toml", tmp_path / "trucks" / "three_piece_truck.toml"
    shutil.copy(CAR, car_file)
    shutil.copytree(os.path.join(os.path.dirname(CAR), "trucks"), tmp_path / "trucks")
    car = railcar.load(str(car_file))
    assert str(car_file) in car.files and str(truck_file) in car.files  # every file it read, with a hash
    truck_file.write_text(truck_file.read_text() + "\n# edited\n")
    with pytest.raises(railcar.BadInput, match="three_piece_truck.toml: changed on disk since railcar.load read it"):
        car.run(duration=0.01)
    car = railcar.load(str(car_file))
    car_file.write_text(car_file.read_text() + "\n# edited\n")
    for use in (lambda: car.run(duration=0.01), lambda: car.equilibrium(), lambda: car.with_set({"parameters.MC": 9e4}),
                lambda: railcar.sweep(car, [7.0], duration=0.01)):
        with pytest.raises(railcar.BadInput, match="car.toml: changed on disk since railcar.load read it"):
            use()
    assert railcar.load(str(car_file)).run(duration=0.01)["status"] == "completed"  # loaded again, it runs
