"""Python values are converted as the command line reads its options: what it
would not read is refused with railcar's message, naming the keyword and what
was expected (pybind11's casters took True for 1, nan for True, 1.5 for seed
1 and a path up to its NUL, or said only "Unable to cast Python instance")."""
import math

import numpy as np
import pytest

import railcar
from conftest import CAR


@pytest.fixture(scope="module")
def car():
    return railcar.load(CAR)


def test_seeds_must_be_whole_numbers():
    with pytest.raises(TypeError, match=r"seeds: expected a whole number \(int\), got float 1.5"):
        railcar.sweep(CAR, [7.0], duration=0.1, track="fra_psd", seeds=[1.5, 1.9])
    with pytest.raises(TypeError, match="seeds: .*got bool"):
        railcar.sweep(CAR, [7.0], duration=0.1, track="fra_psd", seeds=[True])


def test_bool_where_a_whole_number_is_expected(car):
    with pytest.raises(TypeError, match=r"every: expected a whole number \(int\), got bool True"):
        car.run(duration=0.01, every=True)
    with pytest.raises(TypeError, match="every: .*got float 2.0"):
        car.run(duration=0.01, every=2.0)
    with pytest.raises(railcar.BadInput, match=r"every: expected a whole number in \[1, 2147483647\], got 0"):
        car.run(duration=0.01, every=0)
    with pytest.raises(TypeError, match="points: .*got bool"):
        car.frequency_response(points=True)
    with pytest.raises(TypeError, match="jobs: .*got bool"):
        railcar.sweep(CAR, [7.0], duration=0.1, jobs=True)


def test_nan_or_a_number_where_a_bool_is_expected(car):
    with pytest.raises(TypeError, match="allow_long: expected True or False, got float nan"):
        car.run(duration=0.01, allow_long=math.nan)
    with pytest.raises(TypeError, match="allow_unstable_step: expected True or False, got int 1"):
        car.run(duration=0.01, allow_unstable_step=1)
    with pytest.raises(TypeError, match="damping: expected True or False"):
        car.modes(damping="no")
    assert car.run(duration=0.01, allow_long=np.bool_(True))["status"] == "completed"  # NumPy's bool is a bool


def test_an_embedded_nul_is_refused_not_truncated():
    with pytest.raises(railcar.BadInput, match="path: the text has an embedded NUL"):
        railcar.load(CAR + "\0ignored")
    with pytest.raises(railcar.BadInput, match="set: the text has an embedded NUL"):
        railcar.load(CAR, set={"solver.numerics": "exact\0x"})
    with pytest.raises(railcar.BadInput, match="track: the text has an embedded NUL"):
        railcar.load(CAR).run(duration=0.01, track="harmonic\0")


def test_every_wrong_type_names_its_keyword(car):
    for call, keyword in [(lambda: car.run(speed="9"), "speed"), (lambda: car.run(duration=[1]), "duration"),
                          (lambda: car.run(numerics=3), "numerics"), (lambda: car.run(channels=3), "channels"),
                          (lambda: car.run(set=3), "set"), (lambda: car.frequency_response(frequencies=["1"]), "frequencies"),
                          (lambda: car.frequency_response(speed=True), "speed"), (lambda: railcar.load(3), "path"),
                          (lambda: railcar.sweep(3, [7.0]), "model"), (lambda: railcar.sweep(CAR, [True]), "speeds"),
                          (lambda: railcar.sweep(CAR, [7.0], vary=3), "vary"),
                          (lambda: railcar.sweep(CAR, [7.0], vary_track={"track_class": 4}), "vary_track"),
                          (lambda: railcar.sweep(CAR, [7.0], load_case=["a", 3]), "load_case")]:
        with pytest.raises(TypeError) as e:
            call()
        assert str(e.value).startswith(keyword + ": expected "), str(e.value)
        assert "Unable to cast" not in str(e.value)


def test_a_number_beyond_the_doubles_is_named(car):
    with pytest.raises(railcar.BadInput, match="speed: int 1000000000.* is beyond the range of a double"):
        car.run(speed=10 ** 400)


def test_a_path_like_is_a_path(tmp_path):
    import pathlib
    assert railcar.load(pathlib.Path(CAR)).dofs == railcar.load(CAR).dofs
