"""Model.periodic (docs/python.md, "Periodic responses"): its arguments are
checked as `railcar periodic` checks its options, before anything is computed."""

import os

import pytest

import railcar
from conftest import SOURCE

CORRECTED = os.path.join(SOURCE, "assemblies", "listing_car_corrected.toml")


def test_periodic_refuses_bad_speeds_and_tracks():
    car = railcar.load(CORRECTED)
    with pytest.raises(railcar.BadInput, match="speeds: expected"):
        car.periodic(speeds=(12,), track="harmonic")
    with pytest.raises(railcar.BadInput, match="same speed"):
        car.periodic(speeds=(12, 12), track="harmonic")
    with pytest.raises(railcar.BadInput, match=r"bounds of \[solver\] speed"):
        car.periodic(speeds=(0, 12), track="harmonic")
    with pytest.raises(railcar.BadInput, match="--track harmonic"):
        car.periodic(speeds=(4, 12))  # the file's track does not repeat
    with pytest.raises(TypeError):
        car.periodic(speeds=(4, 12), track="harmonic", duration_of_nothing=1)


def test_periodic_check_arguments_are_checked_as_the_command_line_checks_them():
    car = railcar.load(CORRECTED)
    with pytest.raises(railcar.BadInput, match="only with check=True"):
        car.periodic(speeds=(12, 13), track="harmonic", check_settle=5)
    with pytest.raises(railcar.BadInput, match="check_measure"):
        car.periodic(speeds=(12, 13), track="harmonic", check=True, check_measure=0)
    with pytest.raises(TypeError):
        car.periodic(speeds=(12, 13), track="harmonic", check=1)
    with pytest.raises(railcar.BadInput, match="stability_every"):
        car.periodic(speeds=(12, 13), track="harmonic", stability_every=0)
    with pytest.raises(railcar.BadInput, match="shooting: expected newton or newton-picard"):
        car.periodic(speeds=(12, 13), track="harmonic", shooting="picard")


def test_periodic_arclength_options_are_checked_as_the_command_line_checks_them():
    car = railcar.load(CORRECTED)
    with pytest.raises(railcar.BadInput, match="arclength_scale: expected step or slope"):
        car.periodic(speeds=(12, 13), track="harmonic", arclength_scale="balanced")
    with pytest.raises(railcar.BadInput, match="tangent: expected null-vector or secant"):
        car.periodic(speeds=(12, 13), track="harmonic", tangent="chord")
    with pytest.raises(railcar.BadInput, match="differences: expected forward or central"):
        car.periodic(speeds=(12, 13), track="harmonic", differences="backward")
    with pytest.raises(railcar.BadInput, match="periods"):
        car.periodic(speeds=(12, 13), track="harmonic", periods=0)
    with pytest.raises(railcar.BadInput, match="periods"):
        car.periodic(speeds=(12, 13), track="harmonic", periods=17)  # the command's bound, 16
    with pytest.raises(railcar.BadInput, match='lanes: expected "auto", 1, 4 or 8'):
        car.periodic(speeds=(12, 13), track="harmonic", lanes=3)
    with pytest.raises(railcar.BadInput, match='lanes: expected "auto", 1, 4 or 8'):
        car.periodic(speeds=(12, 13), track="harmonic", lanes="eight")
    with pytest.raises(railcar.BadInput, match="predictor_periods"):
        car.periodic(speeds=(12, 13), track="harmonic", predictor_periods=-1)
    with pytest.raises(railcar.BadInput, match="block"):
        car.periodic(speeds=(12, 13), track="harmonic", block=0)
    with pytest.raises(railcar.BadInput, match="block: block shooting is Newton's"):
        car.periodic(speeds=(12, 13), track="harmonic", block=4, shooting="newton-picard")
    with pytest.raises(TypeError, match="shared_rail_samples: expected True or False"):
        car.periodic(speeds=(12, 13), track="harmonic", shared_rail_samples="yes")


PARITY = dict(speeds=(13, 13.01), points=2, settle_periods=5, periods=1, arclength_scale="slope", tangent="secant",
              differences="forward", stability_every=1)


def test_periodic_gives_the_commands_numbers_with_its_arclength_options(tmp_path):
    """One short case both ways (the options not the defaults, the numbers
    compared exactly: the same code from the same inputs gives the same doubles),
    Python's one period integration at a time (lanes=1), the command's in lanes
    (--lanes auto): the lanes change no bit (docs/periodic.md, "Lanes")."""
    from conftest import railcar_cli, read_csv
    car = railcar.load(CORRECTED)
    r = car.periodic(track="harmonic", track_params={"amplitude": 0.0127}, lanes=1, **PARITY)
    assert r["lanes"] == 1 and r["lane_steps"] == 0 and r["batch_steps"] == 0
    out = tmp_path / "p"
    railcar_cli("periodic", CORRECTED, "--track", "harmonic", "--track-param", "amplitude=0.0127",
                "--speeds", "13:13.01", "--points", "2", "--settle-periods", "5", "--periods", "1",
                "--arclength-scale", "slope", "--tangent", "secant", "--differences", "forward",
                "--stability-every", "1", "--out", out)
    header, rows = read_csv(out / "periodic.csv")
    col = {h.split(" [")[0]: i for i, h in enumerate(header)}
    assert len(rows) == len(r["speed"]) >= 1
    for i, row in enumerate(rows):
        assert float(row[col["speed"]]) == r["speed"][i]
        assert float(row[col["roll_p2p"]]) == r["roll_p2p_deg"][i]
        assert float(row[col["wheel_load_ratio_min"]]) == r["wheel_load_ratio_min"][i]
        assert float(row[col["sidebearer_contact_fraction"]]) == r["sidebearer_contact_fraction"][i]
        assert float(row[col["max_multiplier"]]) == r["max_multiplier"][i]
        assert int(row[col["held_memories"]]) == r["held_memories"][i]
        assert (row[col["stable"]] == "1") == bool(r["stable"][i])
