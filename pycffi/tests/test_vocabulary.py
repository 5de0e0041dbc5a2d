"""One vocabulary across the tools' JSON, Python and C: estimates are value, stderr, bias,
bias_err, extrapolated (and n) as in the JSON; grains is a count (dsmc, sonine-dsmc --grains
N) and the grains' model in the collision integrals is grain_model (--grain-model, the C
option field grain_model, the shift of the best estimate under the other one
shift_grain_model); the former spellings are refused naming their replacement."""
import math
import os
import re
import subprocess

import numpy as np
import pytest

import sonine
from sonine import Estimate

from conftest import SOURCE_DIR

# The former words of the grains' model (C, the tools' JSON and CSV, Python): none is left
# but the refusal of the Python key (sonine._results.FORMER_KEYS).
FORMER_WORDS = re.compile(r"shift_grains|shift-grains|grains_name|SONINE_GRAINS_")


def test_estimate_fields_are_the_jsons():
    e = Estimate(1.5, 0.1, bias=0.25, bias_err=0.05, n=7)
    assert e._fields == ("value", "stderr", "bias", "bias_err", "extrapolated", "n")
    assert (e.value, e.stderr, e.bias, e.bias_err, e.extrapolated, e.n) == (1.5, 0.1, 0.25, 0.05, 1.25, 7)
    plain = Estimate(2.0, 0.1)                # bias not estimated: nothing to extrapolate
    assert math.isnan(plain.bias) and math.isnan(plain.extrapolated) and plain.n == 0
    arr = Estimate(np.array([1.0, 2.0]), np.array([0.1, 0.2]), bias=np.array([0.5, 0.0]))
    assert list(arr.extrapolated) == [0.5, 2.0]
    with pytest.raises(AttributeError, match="stderr"):
        e.err


def test_dsmc_estimates_carry_the_extrapolated_value():
    r = sonine.dsmc(alpha=0.8, grains=300, intruders=200, time=20, seed=3)
    d = r.to_dict()[0]["D_star"]
    assert r.D_star.stderr == d["stderr"] and r.D_star.extrapolated == d["extrapolated"]
    assert r.D_star.extrapolated == r.D_star.value - r.D_star.bias


@pytest.mark.parametrize("call", [
    lambda: sonine.converge(order=3, grains="maxwellian"),
    lambda: sonine.table(order=3, grains="sonine"),
    lambda: sonine.transport_ratio(order=3, grains="sonine"),
    lambda: sonine.spectrum(0.0, order=3, grains="maxwellian"),
])
def test_former_grains_keyword_is_refused_naming_grain_model(call):
    with pytest.raises(sonine.ParameterError, match="has no grains: use grain_model"):
        call()


def test_grain_model_is_the_models_name():
    a = sonine.converge(order=3, grain_model="maxwellian", alpha=0.3)
    b = sonine.converge(order=3, grain_model="sonine", alpha=0.3)
    assert a.reference.grain_model == "maxwellian" and b.reference.grain_model == "sonine"
    # the shift of the best estimate is the switch of grain_model
    assert b.eps0_best.shift_grain_model == pytest.approx(a.eps0_best.value - b.eps0_best.value,
                                                          rel=1e-6)


def test_former_shift_grains_key_is_refused_naming_shift_grain_model():
    r = sonine.converge(order=3, alpha=0.3)
    t = sonine.table(order=3, alpha=0.3)
    for section in (r.eps0_best, r["eps0_best"], t):
        assert "shift_grains" not in section and "shift_grain_model" in section
        with pytest.raises(KeyError, match="has no shift_grains: it is now shift_grain_model"):
            section["shift_grains"]
        with pytest.raises(KeyError, match="it is now shift_grain_model"):
            section.get("shift_grains")
        with pytest.raises(AttributeError, match="it is now shift_grain_model"):
            section.shift_grains
    assert r.eps0_best.get("shift_grain_model") == r.eps0_best.shift_grain_model
    assert t.get("no_such_key", 1.5) == 1.5
    # the tool's JSON and the exports carry only the new key
    best = r.to_dict()[0]["eps0_best"]
    assert "shift_grain_model" in best and "shift_grains" not in best


def test_tool_refuses_former_grains_option_naming_grain_model(converge_tool):
    out = subprocess.run([converge_tool, "--grains", "maxwellian"], capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 2 and out.stdout == ""
    assert "now --grain-model" in out.stderr, out.stderr
    ok = subprocess.run([converge_tool, "--grain-model", "maxwellian", "--order", "2",
                         "--format", "json"], capture_output=True, text=True, timeout=60)
    assert ok.returncode == 0 and '"grain_model": "maxwellian"' in ok.stdout


def test_former_grain_model_words_are_gone_from_the_sources_and_docs():
    roots = ["include", "lib", "tools", "docs", "examples", os.path.join("pycffi", "src"),
             os.path.join("pycffi", "csrc"), "README.md", os.path.join("pycffi", "README.md")]
    if not os.path.isdir(os.path.join(SOURCE_DIR, "include")):
        pytest.skip("no source tree at %s (an installed package's tests)" % SOURCE_DIR)
    found = []
    for root in roots:
        path = os.path.join(SOURCE_DIR, root)
        files = [path] if os.path.isfile(path) else [
            os.path.join(d, f) for d, _, fs in os.walk(path) for f in fs
            if f.endswith((".h", ".c", ".py", ".md", ".rst", ".txt"))]
        for name in files:
            with open(name, encoding="utf-8", errors="replace") as f:
                for i, line in enumerate(f, 1):
                    if FORMER_WORDS.search(line) and not line.startswith("FORMER_KEYS = "):
                        found.append("%s:%d: %s" % (os.path.relpath(name, SOURCE_DIR), i,
                                                    line.strip()))
    assert not found, "former names left (now shift_grain_model, " \
        "sonine_converge_grain_model_name, SONINE_GRAIN_MODEL_*):\n" + "\n".join(found)
