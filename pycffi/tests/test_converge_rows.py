"""converge() reads its numbers from the pipeline's rows by one view per group of fields (the
scalars, the orders, the reference's coefficients: sonine._core.Layout) and makes its result's
sections when they are first read (Section.deferred).  Checked against a second route: the
same fields asked one by one, each in a call of its own (evaluate_converge with one field),
so that a field read from the wrong place of the rows, or put under the wrong key, differs.
The two routes run the same points through the same library code, so they agree exactly
(equality, NaN where both are NaN)."""
import numpy as np
import pytest

import sonine
from sonine import _core
from sonine._base import FIELDS
from sonine._results import Section

PAPER = dict(reference="paper", ref_order=2, grain_model="maxwellian")
CASES = [
    (dict(PAPER, order=4), {}),
    (dict(order=3), dict(alpha=[0.3, 0.5, 0.7], mass_ratio=[[0.5], [2]])),
    (dict(order=3, ref_order=2), dict(alpha=0.5)),  # orders and coefficients of one length
    (dict(order=2, estimator="mc", samples=1000, replicas=4, seed=3), dict(alpha=[0.4, 0.8])),
    (dict(order=3, errors="nan"), dict(alpha=[0.3, -1.0])),  # a failing point: NaN rows
]
# where each field of the tool's sections sits in converge()'s result (the key differs)
PATH = {("orders", "cond"): ("engine", "cond"), ("orders", "check"): ("engine", "check"),
        ("orders", "n_valid"): ("engine", "n_valid")}


def alone(group, key, opts, params, errors):
    """The field (group, key) by a call that asks for it alone."""
    _, out, _ = _core.evaluate_converge(params, opts, [(group, key)], errors)
    return out[(group, key)]


@pytest.mark.parametrize("model,params", CASES)
def test_converge_reads_every_field_where_a_call_of_that_field_alone_finds_it(model, params):
    model = dict(model)
    errors = model.pop("errors", "raise")
    r = sonine.converge(errors=errors, **model, **params)
    opts = _core.converge_options(model.get("order", 10), model.get("reference", "full"),
                                  model.get("ref_order"), model.get("grain_model", "sonine"),
                                  model.get("estimator", "exact"), model.get("samples"),
                                  model.get("replicas"), model.get("seed"))
    sampled = opts["estimator"] != "exact"
    checked = 0
    for (group, key) in FIELDS:
        if group not in ("state", "paper_state", "closed_form", "orders", "reference",
                         "eps0_best") or key in ("eps_1", "eps0_1"):
            continue  # not in converge()'s result (the tool leaves eps_1, eps0_1 out)
        if key.endswith("_stderr") and not sampled or key.startswith("shift_"):
            continue  # the shifts are the corner's solves (test_converge.c, test_physics)
        sec, k = PATH.get((group, key), (group, key))
        ours = np.asarray(r[sec][k], dtype=float)
        theirs = np.asarray(alone(group, key, opts, params, errors), dtype=float)
        if key in ("converging", "consistent"):  # the result's bools: 1 is True
            theirs = theirs == 1
        assert ours.shape == theirs.shape, (group, key)
        np.testing.assert_array_equal(ours, theirs, err_msg="%s.%s" % (group, key))
        checked += 1
    assert checked == 48 + 4 * sampled  # every field of the sections (the errors sampled)


def test_a_section_is_made_once_when_first_read_and_then_is_a_section():
    made = []

    def make():
        made.append(1)
        return {"x": 1.0, "y": 2.0}

    s = Section.deferred(make, "demo")
    assert made == []
    assert s.x == 1.0 and s["y"] == 2.0 and list(s) == ["x", "y"] and len(s) == 2
    assert made == [1]  # made once
    assert repr(s) == repr(Section({"x": 1.0, "y": 2.0}, "demo"))
    with pytest.raises(AttributeError, match="demo has no 'z'"):
        s.z


def test_a_converge_result_is_the_same_read_in_any_order():
    kw = dict(PAPER, order=5, alpha=0.4)
    first = sonine.converge(**kw)
    d = first.to_dict()  # every section read through the tool's JSON first
    second = sonine.converge(**kw)
    verdict = second["reference"]["verdict"]  # one section first, the summary's, then all
    text = repr(second)
    assert second.to_dict() == d and verdict == first["reference"]["verdict"]
    assert text.replace("shifts on access", "") == repr(sonine.converge(**kw)).replace(
        "shifts on access", "")
