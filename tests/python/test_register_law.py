"""register_law's parameters: defaults of any length, read from a law's table like a built-in
law's, and every bad name or default refused at registration with a ValueError naming it. Run by
ctest as python.bindings (python3 -m pytest)."""
import math
import os

import numpy as np
import pytest

import stewartlab as sl
from results_support import SOURCE

MODEL = os.path.join(SOURCE, "models", "mathworks-stewart.toml")
seen = []  # the params each run's factory was given


class Recorder:
    def __init__(self, model, params):
        seen.append(params)

    def compute(self, measurement, reference, dt):
        return np.zeros(6)


@pytest.fixture(scope="module")
def model():
    return sl.load_model(MODEL)


def params_of(name, model, table):
    """The params a run of law `name` gets from its table `table` (a dict)."""
    seen.clear()
    sl.make_law(name, model, table).make(model)
    return seen[-1]


def test_a_three_term_default_is_read_like_a_builtin_laws_vector(model):
    sl.register_law("py_rho3", Recorder,
                    {"rho": ([10.0, 2.0, 0.5], "N, N/m, N s/m", "rho0 + rho1 |e| + rho2 |e'|"),
                     "k": 3.0})
    default = params_of("py_rho3", model, {})
    np.testing.assert_array_equal(default["rho"], [10.0, 2.0, 0.5])
    assert default["k"] == 3.0
    np.testing.assert_array_equal(params_of("py_rho3", model, {"rho": [1, 2, 3]})["rho"],
                                  [1.0, 2.0, 3.0])
    # One number for every term, as a built-in law's vectors take it.
    np.testing.assert_array_equal(params_of("py_rho3", model, {"rho": 4.0})["rho"], [4.0] * 3)
    with pytest.raises(ValueError, match="'rho'.*3 numbers"):
        sl.make_law("py_rho3", model, {"rho": [1.0, 2.0]})
    # Three numbers in a tuple are a default, not (default, unit, meaning).
    sl.register_law("py_rho3_tuple", Recorder, {"rho": (10.0, 2.0, 0.5)})
    np.testing.assert_array_equal(params_of("py_rho3_tuple", model, {})["rho"], [10.0, 2.0, 0.5])
    info = sl.law_info("py_rho3")["parameters"]
    assert [p["key"] for p in info] == ["rho", "k"] and info[0]["unit"] == "N, N/m, N s/m"


def test_a_callable_default_of_another_length_than_declared_names_the_parameter(model):
    sl.register_law("py_callable", Recorder, {"gain": lambda m: [1.0, 2.0]})
    np.testing.assert_array_equal(params_of("py_callable", model, {})["gain"], [1.0, 2.0])
    sl.register_law("py_callable_bad", Recorder, {"gain": lambda m: "stiff"})
    with pytest.raises(ValueError, match="'gain'"):
        sl.make_law("py_callable_bad", model, {})


@pytest.mark.parametrize("params, named", [
    ({"kp": "stiff"}, "'kp'"),
    ({"kp": math.nan}, "'kp'"),
    ({"kp": [1.0, math.inf]}, "'kp'"),
    ({"kp": []}, "'kp'"),
    ({"kp": True}, "'kp'"),
    ({"kp": ("stiff", "N/m", "gain")}, "'kp'"),
    ({"law": 1.0}, "'law'"),
    ({"": 1.0}, "''"),
])
def test_a_bad_default_or_parameter_name_is_refused_at_registration(params, named):
    with pytest.raises(ValueError, match=f"register_law\\(\"py_bad\"\\).*{named}"):
        sl.register_law("py_bad", Recorder, params)
    assert "py_bad" not in sl.laws()  # nothing half-registered: a fixed call may follow


def test_an_empty_law_name_is_refused():
    with pytest.raises(ValueError, match="register_law: the name must not be empty"):
        sl.register_law("", Recorder)
    assert "" not in sl.laws()
