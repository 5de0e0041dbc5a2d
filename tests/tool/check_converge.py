"""Checks of the sonine-converge command line: usage check_converge.py BINARY CASE.

Each case runs the built tool and exits non-zero (with a message) on the first failed check.
"""
import csv
import io
import json
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from tool_check import BIN, check, finish, main, reject_constant, run, run_json  # noqa: E402


PARAMS_KEYS = {"d", "phi", "Tb_star", "alpha", "alpha0", "mass_ratio", "size_ratio", "system",
               "field_protocol"}
# the choices of the params section, printed as their words
CHOICE_KEYS = {"system": ("suspension", "cooling"), "field_protocol": ("constant", "scaled")}
STATE_KEYS = {"T_star", "c", "T0_over_T", "c0", "gamma_star", "gamma0_star",
              "chi", "chi0", "R", "R0"}
CLOSED_KEYS = {"nu1", "nu2", "nu3", "nu4", "D1", "D2", "lambda1", "lambda2",
               "eps_2", "eps0_2"}
PAPER_STATE_KEYS = {"T_star", "c", "T0_over_T", "c0", "gamma_star", "gamma0_star"}
POINT_KEYS = {"params", "state", "paper_state", "closed_form", "orders", "engine", "reference",
              "eps0_best"}
BEST_KEYS = {"value", "error", "shift_reference", "shift_grain_model"}
# The paper's model: its linearised reference at P = 2 (the paper's state) and Maxwellian
# grains in the collision integrals; the closed forms (4.27)-(4.31) are its orders 1 and 2.
PAPER = ["--reference", "paper", "--ref-order", "2", "--grain-model", "maxwellian"]
ORDER_KEYS = {"N", "D_star", "lambda_star", "eps", "eps0"}
STDERR_KEYS = {k + "_stderr" for k in ("D_star", "lambda_star", "eps", "eps0")}
ENGINE_KEYS = {"estimator", "N", "n_valid", "cond", "check"}


# ---------------------------------------------------------------------------------------------

def case_usage_errors():
    """Every bad-input class exits 2, prints nothing on stdout and one line on stderr naming
    the option (and, where the library knows it, the valid range)."""
    cases = [
        (["--bogus"], "--bogus"),
        (["--alpha"], "--alpha"),                       # missing value
        (["--alpha", "abc"], "--alpha"),                # non-numeric
        (["--alpha", "0.5x"], "--alpha"),               # trailing garbage
        (["--alpha", "nan"], "--alpha"),                # not finite
        (["--alpha", "inf"], "--alpha"),
        (["--alpha", ""], "--alpha"),                   # empty list
        (["--alpha", "0.3,,0.5"], "--alpha"),           # empty element
        (["--alpha", "0.3,"], "--alpha"),
        (["--alpha", "0.1:1:0"], "--alpha"),            # step <= 0
        (["--alpha", "0.1:1:-0.1"], "--alpha"),
        (["--alpha", "1:0.1:0.1"], "--alpha"),          # stop < start: empty range
        (["--alpha", "0.1:1"], "--alpha"),              # malformed range
        (["--alpha", "0.1:1:0.1:2"], "--alpha"),
        (["--mass-ratio", "1:2:1e-9"], "--mass-ratio"), # too many points
        (["--order", "0"], "--order"),                  # order out of range
        (["--order", "-1"], "--order"),
        (["--order", "1.5"], "--order"),
        (["--order", "two"], "--order"),
        (["--format", "xml"], "--format"),
        (["--d", "2.5"], "--d"),
        (["stray"], "stray"),                           # positional argument
        # invalid physical values, found by sonine_params_check / the closures
        (["--alpha", "1.5"], "--alpha"),
        (["--alpha", "0"], "--alpha"),
        (["--alpha", "0.3,0.6,1.2"], "--alpha"),        # one bad point in a sweep
        (["--alpha0", "0"], "--alpha0"),
        (["--mass-ratio", "-1"], "--mass-ratio"),
        (["--size-ratio", "0"], "--size-ratio"),
        (["--Tb-star", "0"], "--Tb-star"),
        (["--phi", "0.9"], "--phi"),
        (["--d", "4"], "--d"),
        # the engine and reference options
        (["--order", "41"], "--order"),                 # above SONINE_ENGINE_N_TESTED
        (["--estimator", "exactly"], "--estimator"),
        (["--estimator", "mc", "--samples", "1"], "--samples"),
        (["--estimator", "mc", "--samples", "ten"], "--samples"),
        (["--estimator", "mc", "--replicas", "1"], "--replicas"),
        (["--estimator", "sobol", "--seed", "-1"], "--seed"),
        (["--estimator", "sobol", "--seed", "65536"], "--seed"),
        (["--samples", "100"], "--samples"),            # exact estimator samples nothing
        (["--seed", "3"], "--seed"),
        (["--reference", "linear"], "--reference"),
        (["--ref-order", "1"], "--ref-order"),
        (["--ref-order", "17"], "--ref-order"),         # above SONINE_REFERENCE_PMAX
        (["--ref-order", "3.5"], "--ref-order"),
        (["--grains-in-collisions"], "--grains-in-collisions"),  # renamed: --grain-model sonine
        (["--grain-model", "gaussian"], "--grain-model"),
        (["--grain-model"], "--grain-model"),
        # the former name of --grain-model (grains are a count, as in sonine-dsmc --grains N):
        # refused naming its replacement
        (["--grains", "sonine"], "now --grain-model"),
        (["--grains", "maxwellian"], "now --grain-model"),
    ]
    for args, name in cases:
        rc, out, err = run(*args)
        check(rc == 2, f"{args}: exit {rc}, expected 2")
        check(out == "", f"{args}: printed on stdout: {out[:80]!r}")
        lines = err.strip().splitlines()
        check(len(lines) == 1, f"{args}: stderr has {len(lines)} lines: {err!r}")
        check(name in err, f"{args}: stderr does not name {name}: {err.strip()}")
    # The library's message carries the valid range of a physical value.
    rc, out, err = run("--alpha", "1.5")
    check("(0, 1]" in err, f"alpha=1.5: no valid range in {err.strip()}")
    rc, out, err = run("--order", "41")
    check("1 <= N <= 40" in err, f"--order 41: no valid range in {err.strip()}")
    finish()


def case_numeric_failure():
    """A point that fails numerically (γ* = 0 with α < 1: a freely cooling gas has no steady
    state) gives exit 1, the library's message on stderr, and an error object in JSON while
    the other points are still computed."""
    rc, out, err = run("--format", "json", "--alpha", "0.5", "--gamma-star", "0.4,0")
    check(rc == 1, f"exit {rc}, expected 1; stderr {err.strip()}")
    data = json.loads(out, parse_constant=reject_constant)
    check(len(data) == 2, f"{len(data)} points, expected 2")
    ok, bad = data
    check(set(ok) == POINT_KEYS, f"good point keys {set(ok)}")
    check(set(bad) == {"params", "error"}, f"failed point keys {set(bad)}")
    check(set(bad["params"]) == PARAMS_KEYS, f"failed point params {set(bad['params'])}")
    check(set(bad["error"]) == {"status", "message"}, f"error keys {set(bad['error'])}")
    check(isinstance(bad["error"]["status"], int) and bad["error"]["status"] > 0,
          f"status {bad['error']['status']!r}")
    msg = bad["error"]["message"]
    check(isinstance(msg, str) and msg != "", "empty error message")
    check(msg in err, f"stderr {err.strip()!r} lacks the library message {msg!r}")
    # The same failure in the other formats: exit 1 as well; CSV carries status and message.
    for fmt in ("text", "csv"):
        rc, out, err = run("--format", fmt, "--alpha", "0.5", "--gamma-star", "0.4,0")
        check(rc == 1, f"{fmt}: exit {rc}, expected 1")
        check(msg in err, f"{fmt}: stderr lacks the message")
        if fmt == "csv":
            # one row per order of the good point (default N = 10), one for the failed point
            rows = list(csv.DictReader(io.StringIO(out)))
            check(len(rows) == 11, f"csv: {len(rows)} rows")
            check(all(r["error.message"] == "" and r["state.T_star"] != "" for r in rows[:10]),
                  "csv good rows")
            check(rows[10]["error.message"] == msg and rows[10]["state.T_star"] == ""
                  and rows[10]["N"] == ""
                  and int(rows[10]["error.status"]) == bad["error"]["status"], "csv error row")
        else:
            check(msg in out, "text table lacks the message")
    finish()


def case_json_keys():
    """JSON: a list of objects with exactly the stable keys, every value a finite number."""
    for args in ([], ["--alpha", "0.3,0.9", "--mass-ratio", "0.5,2"], ["--order", "1"]):
        data = run_json(*args)
        check(isinstance(data, list) and len(data) >= 1, f"{args}: not a non-empty list")
        for point in data:
            check(set(point) == POINT_KEYS, f"{args}: keys {set(point)}")
            for group, keys in (("params", PARAMS_KEYS), ("state", STATE_KEYS),
                                ("paper_state", PAPER_STATE_KEYS), ("closed_form", CLOSED_KEYS)):
                got = set(point.get(group, {}))
                check(got == keys, f"{args}: {group} keys differ: extra {got - keys}, "
                                   f"missing {keys - got}")
                for k, v in point.get(group, {}).items():
                    if group == "params" and k in CHOICE_KEYS:
                        check(v in CHOICE_KEYS[k], f"{args}: {group}.{k} = {v!r}")
                        continue
                    check(isinstance(v, (int, float)) and not isinstance(v, bool)
                          and math.isfinite(v), f"{args}: {group}.{k} = {v!r}")
            check(isinstance(point["params"]["d"], int), f"{args}: d is not an integer")
            check(set(point["eps0_best"]) == BEST_KEYS, f"{args}: eps0_best {point['eps0_best']}")
            check(all(math.isfinite(v) for v in point["eps0_best"].values()), f"{args}: eps0_best")
            r = point["reference"]
            check(r["model"] == "full" and r["grain_model"] == "sonine"
                  and r["order"] == len(point["orders"]) + 1, f"{args}: default model {r}")
    default = run_json()[0]["params"]
    # sonine_params_default: d = 3, φ = 0.1, T_b* = 1, σ0 = σ, m0/m = 0.5, α = α0 = 0.5.
    check(default == {"d": 3, "phi": 0.1, "Tb_star": 1, "alpha": 0.5, "alpha0": 0.5,
                      "mass_ratio": 0.5, "size_ratio": 1, "system": "suspension",
                      "field_protocol": "constant"}, f"default params {default}")
    finish()


def case_sweep_count():
    """Ranges include their stop despite float drift, give the decimal values a user would
    type, and the Cartesian product has the documented order (last option fastest)."""
    data = run_json("--alpha", "0.1:1:0.05")
    alphas = [p["params"]["alpha"] for p in data]
    want = [float(f"{0.1 + 0.05 * i:.2f}") for i in range(19)]
    check(len(data) == 19, f"0.1:1:0.05 gave {len(data)} points, expected 19")
    check(alphas == want, f"0.1:1:0.05 values {alphas}")
    # 0.1 + 2*0.1 = 0.30000000000000004 > 0.3: the stop must still be included, as 0.3.
    data = run_json("--alpha", "0.1:0.3:0.1")
    check([p["params"]["alpha"] for p in data] == [0.1, 0.2, 0.3], "0.1:0.3:0.1")
    # A stop off the grid is not reached: 0.2:0.5:0.2 -> 0.2, 0.4.
    data = run_json("--alpha", "0.2:0.5:0.2")
    check([p["params"]["alpha"] for p in data] == [0.2, 0.4], "0.2:0.5:0.2")
    # Mixed list and range.
    data = run_json("--alpha", "0.2:0.4:0.1,0.9")
    check([p["params"]["alpha"] for p in data] == [0.2, 0.3, 0.4, 0.9], "mixed list")
    # Product: 3 alphas x 4 mass ratios = 12, mass_ratio (listed after alpha) innermost.
    data = run_json("--alpha", "0.3,0.5,0.7", "--mass-ratio", "1:4:1")
    check(len(data) == 12, f"3x4 product gave {len(data)} points")
    pairs = [(p["params"]["alpha"], p["params"]["mass_ratio"]) for p in data]
    check(pairs == [(a, m) for a in (0.3, 0.5, 0.7) for m in (1, 2, 3, 4)], f"order {pairs}")
    # The order is the documented one, not the command line's.
    data = run_json("--mass-ratio", "1,2", "--alpha", "0.3,0.5")
    pairs = [(p["params"]["alpha"], p["params"]["mass_ratio"]) for p in data]
    check(pairs == [(0.3, 1), (0.3, 2), (0.5, 1), (0.5, 2)], f"order {pairs}")
    # Three swept options: 2 x 2 x 3 = 12.
    data = run_json("--phi", "0.1,0.2", "--alpha", "0.5,0.9", "--size-ratio", "0.5:1.5:0.5")
    check(len(data) == 12, f"2x2x3 product gave {len(data)} points")
    finish()


def case_alpha0_follows():
    """Without --alpha0, α0 equals α at every point of a sweep; with it, it is held."""
    data = run_json("--alpha", "0.3,0.6,0.9")
    check(all(p["params"]["alpha0"] == p["params"]["alpha"] for p in data), "alpha0 != alpha")
    data = run_json("--alpha", "0.3,0.6", "--alpha0", "0.8")
    check(len(data) == 2 and all(p["params"]["alpha0"] == 0.8 for p in data), "alpha0 held")
    data = run_json("--alpha", "0.3,0.6", "--alpha0", "0.8,1")
    check(len(data) == 4, "alpha0 sweep is a product dimension")
    # Following α is not the same as holding the default α0 = 0.5: the physics must differ.
    a = run_json("--alpha", "0.9")[0]
    b = run_json("--alpha", "0.9", "--alpha0", "0.5")[0]
    check(a["state"]["T0_over_T"] != b["state"]["T0_over_T"], "alpha0 has no effect")
    finish()


def case_csv_json_agree():
    """CSV (keys flattened as group.name) and JSON hold the same numbers, bit for bit (both
    are printed with %.17g, which round-trips a double)."""
    args = ["--alpha", "0.4,0.8", "--mass-ratio", "0.5,3", "--phi", "0.2"]
    data = run_json(*args)
    rc, out, err = run("--format", "csv", *args)
    check(rc == 0, f"csv exit {rc}")
    # CSV is long: one row per (point, N), the point's fields repeated on each.
    rows = list(csv.DictReader(io.StringIO(out)))
    check(len(data) == 4 and len(rows) == 4 * 10, f"{len(rows)} CSV rows, {len(data)} JSON points")
    flat_keys = {f"{g}.{k}" for g, keys in (("params", PARAMS_KEYS), ("state", STATE_KEYS),
                                          ("paper_state", PAPER_STATE_KEYS),
                                          ("closed_form", CLOSED_KEYS)) for k in keys}
    header = set(rows[0]) if rows else set()
    check(flat_keys <= header, f"CSV lacks {flat_keys - header}")
    extra = {"N", "P", "D_star", "lambda_star", "eps", "eps0", "cond", "check", "note",
             "error.status", "error.message"} | {f"eps0_best.{k}" for k in BEST_KEYS}
    check(header - flat_keys == extra, f"CSV extra {header - flat_keys}")
    for i, row in enumerate(rows):
        point = data[i // 10]
        for g in ("params", "state", "paper_state", "closed_form", "eps0_best"):
            for k, v in point[g].items():
                if isinstance(v, str):  # a choice's word
                    check(row[f"{g}.{k}"] == v, f"{g}.{k}: CSV {row[f'{g}.{k}']} JSON {v}")
                    continue
                check(float(row[f"{g}.{k}"]) == v, f"{g}.{k}: CSV {row[f'{g}.{k}']} JSON {v}")
        check(int(row["P"]) == point["reference"]["order"], f"row {i}: P {row['P']}")
        order = point["orders"][i % 10]
        check(int(row["N"]) == order["N"] == i % 10 + 1, f"row {i}: N {row['N']}")
        for k in ("D_star", "lambda_star", "eps", "eps0"):
            check(float(row[k]) == order[k], f"row {i}: {k} CSV {row[k]} JSON {order[k]}")
        for k, v in (("cond", point["engine"]["cond"][i % 10]),
                     ("check", point["engine"]["check"][i % 10])):
            check(float(row[k]) == v, f"row {i}: {k}")
        check(row["error.status"] == "" and row["error.message"] == "" and row["note"] == "",
              "error fields set")
    finish()


def case_csv_table_rows():
    """With --table, CSV holds each (point, N, P) once: the rows per N at P_max (engine
    orders, with cond and check) and one row per (N, P < P_max) whose numbers are those of the
    JSON table (printed by another path, bit for bit by %.17g)."""
    args = ["--order", "4", "--table", "--alpha", "0.4,0.7"]
    data = run_json(*args)
    rc, out, err = run("--format", "csv", *args)
    check(rc == 0, f"csv exit {rc}")
    rows = list(csv.DictReader(io.StringIO(out)))
    pmax = data[0]["reference"]["order"]
    keys = [(r["alpha"] if "alpha" in r else r["params.alpha"], int(r["N"]), int(r["P"]))
            for r in rows]
    check(len(keys) == len(set(keys)), f"CSV repeats (point, N, P) rows: {len(keys)} rows")
    check(len(rows) == 2 * (4 + 4 * (pmax - 2)), f"{len(rows)} CSV rows, P_max {pmax}")
    for k, point in enumerate(data):
        table = {(e["N"], e["P"]): e for e in point["table"]}
        mine = [r for r in rows if float(r["params.alpha"]) == point["params"]["alpha"]]
        for r in mine:
            n, p = int(r["N"]), int(r["P"])
            if p == pmax:
                check(r["cond"] != "", f"point {k}: row N = {n} at P_max lacks cond")
                continue
            e = table[(n, p)]
            for q in ("D_star", "lambda_star", "eps", "eps0"):
                check(float(r[q]) == e[q], f"point {k} (N, P) = ({n}, {p}): {q}")
    finish()


def _help_shape(text):
    """The JSON shape in --help: {key: [nested keys] or None} in the printed order."""
    start = text.index("its keys in this order:")
    part = " ".join(text[start:text.index("  --help ")].split())
    shape = {}
    i = 0
    import re
    for m in re.finditer(r"([A-Za-z_0-9]+)([\[{])", part):
        if m.start() < i:
            continue
        depth, j = 0, m.end() - 1
        while True:  # the matching bracket
            depth += part[j] in "[{"
            depth -= part[j] in "]}"
            j += 1
            if depth == 0:
                break
        inner = part[m.end():j - 1]
        words = re.findall(r"[A-Za-z_][A-Za-z_0-9]*", inner)
        shape[m.group(1)] = [w for w in words if w not in ("mc", "sobol", "also", "messages")]
        i = j
    return shape


def case_help_json_shape():
    """--help lists the JSON keys in the order the tool prints them, with every nested key,
    checked against real outputs: a point with --table, --omega and the sampled estimator,
    a point with refused orders (notes) and a failed point."""
    rc, out, err = run("--help")
    shape = _help_shape(out)
    names = list(shape)
    objs = run_json("--order", "3", "--table", "--estimator", "mc", "--samples", "64")
    objs += run_json("--order", "3", "--omega", "0,1")
    objs += run_json("--tau0", "0.02", "--c0", "0", "--order", "6", *PAPER, expect=1)
    objs += run_json("--alpha", "0.5", "--gamma-star", "0", expect=1)
    for o in objs:
        keys = list(o)
        check(all(k in shape for k in keys), f"help lacks {[k for k in keys if k not in shape]}")
        pos = [names.index(k) for k in keys if k in shape]
        check(pos == sorted(pos), f"help order {names} differs from the output's {keys}")
        for k, v in o.items():
            if isinstance(v, dict):
                check(list(v) == [w for w in shape[k] if w in v] and set(v) <= set(shape[k]),
                      f"{k}: help {shape.get(k)} output {list(v)}")
            elif isinstance(v, list) and v and isinstance(v[0], dict):
                check(set(v[0]) <= set(shape[k]), f"{k}[]: help {shape.get(k)} output {list(v[0])}")
    # the optional keys are all documented with their conditions
    check({"table", "spectrum", "notes", "error"} <= set(shape), f"help shape {names}")
    finish()


def case_elastic_identity():
    """Elastic grains and intruders (α = α0 = 1; α0 follows α): collisions conserve energy, so
    the only energy balance left in (2.19) and (3.15) is bath drag against bath noise, whose
    fixed point is T = T0 = T_b with Maxwellian distributions (c = c0 = 0).  For a Maxwellian
    reference at T0 = T_b the right-hand sides of the D and λ problems are proportional
    (fluctuation-dissipation), so D = T_b λ: ε = ε0 = 1 at every order.  1e-12: the state is a
    root-finder result and the ratios are products of a few closed-form terms, each good to a
    few ulps; 1e-12 leaves room for that and still catches any O(1 − α) slip."""
    args = ["--alpha", "1", "--Tb-star", "0.5,1,3", "--mass-ratio", "0.3,1,4",
            "--phi", "0.05,0.3", "--size-ratio", "0.5,2"]
    data = run_json(*args)
    check(len(data) == 36, f"{len(data)} points")
    tol = 1e-12
    for p in data:
        s, cf, par = p["state"], p["closed_form"], p["params"]
        where = f"{par}"
        check(par["alpha0"] == 1, f"alpha0 did not follow alpha at {where}")
        check(abs(s["T_star"] / par["Tb_star"] - 1) < tol, f"T*/Tb* = {s['T_star'] / par['Tb_star']} at {where}")
        check(abs(s["T0_over_T"] - 1) < tol, f"T0/T = {s['T0_over_T']} at {where}")
        check(abs(s["c"]) < tol and abs(s["c0"]) < tol, f"c = {s['c']}, c0 = {s['c0']} at {where}")
        check(abs(cf["eps_2"] - 1) < tol, f"eps_2 = {cf['eps_2']!r} at {where}")
        check(abs(cf["eps0_2"] - 1) < tol, f"eps0_2 = {cf['eps0_2']!r} at {where}")
    # Control: the identity is not built in; an inelastic point breaks it (ε0[2] ≠ 1 through c0).
    p = run_json("--alpha", "0.5")[0]
    check(abs(p["closed_form"]["eps0_2"] - 1) > 1e-6, f"inelastic eps0_2 = {p['closed_form']['eps0_2']}")
    finish()


def case_equal_intruders():
    """Intruders mechanically equal to the grains (m0 = m, σ0 = σ, α0 = α) are grains: the
    intruder equations (3.14)-(3.15), solved separately from the grains' (2.15), (2.19), must
    give T0/T = 1, c0 = c, γ0* = γ* and χ0 = χ.  1e-12: two independent root solves of the
    same equations differ by rounding (measured ~2e-16); an error in the intruder moments
    (A1)-(A6) shows up at O(1 - α)."""
    data = run_json("--alpha", "0.2:0.9:0.35", "--mass-ratio", "1", "--phi", "0.05,0.3",
                    "--Tb-star", "0.5,2")
    check(len(data) == 12, f"{len(data)} points")
    tol = 1e-12
    for p in data:
        s, where = p["state"], p["params"]
        check(abs(s["T0_over_T"] - 1) < tol, f"T0/T - 1 = {s['T0_over_T'] - 1} at {where}")
        check(abs(s["c0"] - s["c"]) < tol, f"c0 - c = {s['c0'] - s['c']} at {where}")
        check(abs(s["gamma0_star"] / s["gamma_star"] - 1) < tol, f"gamma0*/gamma* at {where}")
        check(abs(s["chi0"] / s["chi"] - 1) < tol, f"chi0/chi at {where}")
    # Control: a different mass breaks the equality, so the check can fail.
    p = run_json("--mass-ratio", "2")[0]
    check(abs(p["state"]["T0_over_T"] - 1) > 1e-3, "m0/m = 2 gave T0 = T")
    finish()


def case_c0_zero():
    """With the intruders' reference distribution forced Maxwellian (--c0 0) the right-hand
    sides of the D and λ problems are proportional, so ε0[2] = 1 however inelastic the
    collisions (physics notes §5); ε[2] = (T0*/T_b*)·ε0[2] then is just T0/T_b.  1e-13: both are
    exact algebraic identities of the closed forms, met to a few ulps."""
    data = run_json("--c0", "0", "--alpha", "0.2,0.6,0.9", "--mass-ratio", "0.3,3")
    check(len(data) == 6, f"{len(data)} points")
    for p in data:
        s, cf, par = p["paper_state"], p["closed_form"], p["params"]
        check(abs(cf["eps0_2"] - 1) < 1e-13, f"eps0_2 - 1 = {cf['eps0_2'] - 1} at {par}")
        t0_over_tb = s["T0_over_T"] * s["T_star"] / par["Tb_star"]
        check(abs(cf["eps_2"] / t0_over_tb - 1) < 1e-13, f"eps_2 = {cf['eps_2']}, T0/Tb = {t0_over_tb} at {par}")
    finish()


def case_text_table():
    """Text, one point: note lines (state, closed forms, engine), then a header N, D*, ΔD*, λ*,
    Δλ*, ε, Δε, ε0-1, Δε0 and one aligned row per order.  A sweep: one row per point with the
    order-N values and their change from N - 1."""
    rc, out, err = run()
    check(rc == 0 and err == "", f"default run exit {rc}: {err.strip()}")
    notes = [l for l in out.splitlines() if l.startswith("#")]
    body = [l for l in out.splitlines() if not l.startswith("#")]
    tail = [k for k, l in enumerate(body) if l.startswith("best estimate:")]
    check(len(tail) == 1, "no best estimate line")
    lines, after = body[:tail[0]], body[tail[0]:] if tail else []
    check(len(lines) == 11, f"default run: {len(lines)} table lines, expected 1 + 10")
    header = lines[0].split()
    check(header == ["N", "D*", "ΔD*", "λ*", "Δλ*", "ε", "Δε", "ε0-1", "Δε0"], f"header {header}")
    check(all(line.rstrip() == line for line in out.splitlines()), "trailing blanks")
    check(len({len(line) for line in lines}) == 1, "rows are not aligned")
    j = run_json()[0]
    check(any(f"T* = {j['state']['T_star']:.10g}" in n for n in notes), "state missing from the notes")
    check(any(f"D*[2] = {j['closed_form']['D2']:.10g}" in n for n in notes), "closed forms missing")
    # the best estimate with its error and, beside it, the shift of each named approximation
    b = j["eps0_best"]
    check(f"ε0 - 1 = {b['value'] - 1:.10g} ± {b['error']:.2g}" in after[0], f"best line {after[0]}")
    check(any(f"--reference paper: {b['shift_reference']:+.3g}" in l
              and f"--grain-model maxwellian: {b['shift_grain_model']:+.3g}" in l for l in after),
          f"shift line missing: {after}")
    cols = ("D_star", "lambda_star", "eps", "eps0")
    for k, line in enumerate(lines[1:]):
        row = line.split()
        check(len(row) == len(header) and int(row[0]) == k + 1, f"row {k + 1}: {row}")
        o = j["orders"][k]
        for c, key in enumerate(cols):
            want = o[key] - (1 if key == "eps0" else 0)
            check(float(row[1 + 2 * c]) == float(f"{want:.10g}"), f"N={k + 1} {key}: {row[1 + 2 * c]} vs {want}")
            if k == 0:
                check(row[2 + 2 * c] == "-", f"N=1 has a change {row[2 + 2 * c]}")
            else:
                d = o[key] - j["orders"][k - 1][key]
                check(float(row[2 + 2 * c]) == float(f"{d:.3g}"), f"N={k + 1} Δ{key}: {row[2 + 2 * c]} vs {d}")
    rc, out, err = run("--order", "1")
    lines = [l for l in out.splitlines() if not l.startswith("#")]
    check(rc == 0 and len(lines) >= 3 and lines[1].split()[0] == "1"
          and lines[2].startswith("best estimate"), "--order 1 rows")
    # A sweep shows the varying parameters, the state and the order-N values as columns.
    rc, out, err = run("--alpha", "0.3,0.6", "--mass-ratio", "1,2", "--order", "7")
    lines = [l for l in out.splitlines() if not l.startswith("#")]
    check(len(lines) == 5, f"2x2 sweep: {len(lines)} lines")
    header = lines[0].split()
    check(header[:3] == ["α", "α0", "m0/m"], f"sweep header {header[:3]}")
    for col in ("T*", "c", "T0/T", "c0", "D*[7]", "ΔD*", "λ*[7]", "Δλ*", "ε[7]", "Δε", "ε0[7]-1", "Δε0",
                "ε0-1(best)", "±", "shift-ref", "shift-grain-model", "reference"):
        check(col in header, f"sweep header lacks {col}: {header}")
    data = run_json("--alpha", "0.3,0.6", "--mass-ratio", "1,2", "--order", "7")
    for line, p in zip(lines[1:], data):
        row = dict(zip(header, line.split()))
        check(float(row["D*[7]"]) == float(f"{p['orders'][6]['D_star']:.8g}"), f"sweep D*[7] {row}")
        d = p["orders"][6]["eps0"] - p["orders"][5]["eps0"]
        check(float(row["Δε0"]) == float(f"{d:.3g}"), f"sweep Δε0 {row['Δε0']} vs {d}")
        check(float(row["±"]) == float(f"{p['eps0_best']['error']:.2g}"), f"sweep error {row}")
        check(float(row["shift-grain-model"]) == float(f"{p['eps0_best']['shift_grain_model']:.2g}"),
              f"sweep shift {row}")
    finish()


def case_engine_closed_form():
    """Orders 1 and 2 of the engine (Gauss quadrature of the collision integrals in the
    orthonormal Laguerre basis) against the printed algebra of (4.27)-(4.31) with (B14)-(B19):
    independent routes to the same numbers, over mixtures, d = 2, and every override (which
    must reach the engine through the state).  1e-12 relative (absolute for ε0 - 1, whose
    size is ~1e-4): the quadrature is exact for these polynomial degrees, so only rounding
    separates the routes (measured ≤ 3e-16); a wrong ν or a missed override is O(1e-3) or
    more."""
    sets = [
        ["--alpha", "0.2,0.7,1", "--mass-ratio", "0.1,1,10", "--size-ratio", "0.5,2"],
        ["--gamma0-star", "0,0.7", "--tau0", "0.8,1.5", "--c0", "-0.05,0.1"],
        ["--gamma-star", "0.3,2", "--alpha", "0.8"],
        ["--d", "2", "--R", "1.5", "--R0", "2", "--alpha", "0.4,0.9", "--phi", "0.2,0.4"],
    ]
    tol = 1e-12
    n = 0
    for args in sets:
        for p in run_json("--order", "2", *PAPER, *args):
            cf, o, where = p["closed_form"], p["orders"], p["params"]
            pairs = [(o[0]["D_star"], cf["D1"]), (o[0]["lambda_star"], cf["lambda1"]),
                     (o[1]["D_star"], cf["D2"]), (o[1]["lambda_star"], cf["lambda2"]),
                     (o[1]["eps"], cf["eps_2"])]
            for a, b in pairs:
                check(abs(a / b - 1) < tol, f"engine {a!r} vs closed form {b!r} at {where} {args}")
            check(abs(o[1]["eps0"] - cf["eps0_2"]) < tol,
                  f"eps0: engine {o[1]['eps0']!r} vs {cf['eps0_2']!r} at {where} {args}")
            n += 1
    check(n == 18 + 8 + 2 + 4, f"{n} points")
    # Control: the overrides change the engine's numbers (so the comparison above sees them).
    base = run_json("--order", "2", *PAPER)[0]["orders"][1]
    for opt, val in (("--gamma0-star", "0"), ("--tau0", "1.5"), ("--c0", "0.1"),
                     ("--gamma-star", "0.3")):
        o = run_json("--order", "2", *PAPER, opt, val)[0]["orders"][1]
        check(abs(o["eps0"] - base["eps0"]) > 1e-7 or abs(o["D_star"] / base["D_star"] - 1) > 1e-6,
              f"{opt} {val} does not reach the engine")
    finish()


def case_engine_elastic():
    """α = α0 = 1: the reference state is the Maxwellian at T0 = T = T_b, the right-hand sides
    of the D and λ problems are proportional at every order (fluctuation-dissipation), so
    ε = ε0 = 1 at every N, not only N = 2.  1e-12: the ratio of two solutions of one linear
    system, cond ≤ 80, each to a few ulps; any O(1 - α) slip is far larger."""
    args = ["--alpha", "1", "--Tb-star", "0.5,3", "--mass-ratio", "0.01,1,100",
            "--size-ratio", "0.5,2", "--order", "20"]
    data = run_json(*args)
    check(len(data) == 12, f"{len(data)} points")
    for p in data:
        check(len(p["orders"]) == 20, f"{len(p['orders'])} orders at {p['params']}")
        for o in p["orders"]:
            check(abs(o["eps"] - 1) < 1e-12 and abs(o["eps0"] - 1) < 1e-12,
                  f"N={o['N']}: eps = {o['eps']!r}, eps0 = {o['eps0']!r} at {p['params']}")
    # Control: inelastic collisions break it beyond N = 2 as well.
    o = run_json("--alpha", "0.5", "--order", "20")[0]["orders"]
    check(all(abs(x["eps0"] - 1) > 1e-5 for x in o[1:]), "inelastic eps0 = 1 at some N > 1")
    finish()


def case_engine_c0_zero():
    """--c0 0 on the paper's state (P = 2) makes the intruders' reference Maxwellian (b_p = 0
    for p ≥ 1): r_D = r_λ, so D* = τ0 λ* and ε0 = 1 at every order however inelastic.  1e-12
    for the same reason as in engine_elastic.  Control: c0 = 0.05 breaks it at N ≥ 2; and in
    the full model (b_3, b_4, ... still free) c0 = 0 alone does not give ε0 = 1."""
    data = run_json("--c0", "0", "--alpha", "0.2,0.9", "--mass-ratio", "0.3,3", "--order", "15",
                    *PAPER)
    check(len(data) == 4, f"{len(data)} points")
    for p in data:
        for o in p["orders"]:
            check(abs(o["eps0"] - 1) < 1e-12, f"N={o['N']}: eps0 - 1 = {o['eps0'] - 1} at {p['params']}")
    o = run_json("--c0", "0.05", "--order", "15", *PAPER)[0]["orders"]
    check(all(abs(x["eps0"] - 1) > 1e-4 for x in o[1:]), "c0 = 0.05 gave eps0 = 1")
    o = run_json("--c0", "0", "--alpha", "0.2", "--order", "15")[0]["orders"]
    check(abs(o[-1]["eps0"] - 1) > 1e-7, "full model with c0 = 0 gave eps0 = 1")
    finish()


def case_orders_keys():
    """JSON orders: exactly N entries with exactly the keys N, D_star, lambda_star, eps, eps0
    (and the *_stderr keys with mc/sobol), N = 1..N in order; engine diagnostics under their
    own key."""
    for N, extra in ((10, []), (1, ["--order", "1"]), (25, ["--order", "25"])):
        for p in run_json(*extra, "--alpha", "0.4,0.8"):
            o = p["orders"]
            check(len(o) == N, f"{extra}: {len(o)} orders, expected {N}")
            check([x["N"] for x in o] == list(range(1, N + 1)), f"{extra}: N values")
            check(all(set(x) == ORDER_KEYS for x in o), f"{extra}: order keys {set(o[0])}")
            check(all(isinstance(v, (int, float)) and math.isfinite(v) for x in o for v in x.values()),
                  f"{extra}: non-finite value")
            e = p["engine"]
            check(set(e) == ENGINE_KEYS, f"{extra}: engine keys {set(e)}")
            check(e["estimator"] == "exact" and e["N"] == N and e["n_valid"] == N
                  and len(e["cond"]) == N and len(e["check"]) == N, f"{extra}: engine {e}")
            check(all(c >= 1 for c in e["cond"]), f"{extra}: condition numbers {e['cond']}")
    p = run_json("--order", "3", "--estimator", "sobol", "--samples", "16", "--replicas", "4")[0]
    check(len(p["orders"]) == 3 and all(set(x) == ORDER_KEYS | STDERR_KEYS for x in p["orders"]),
          f"sobol order keys {set(p['orders'][0])}")
    check(set(p["engine"]) == ENGINE_KEYS | {"samples", "replicas", "seed"}
          and p["engine"]["estimator"] == "sobol" and p["engine"]["samples"] == 16
          and p["engine"]["replicas"] == 4, f"sobol engine {p['engine']}")
    finish()


def case_mc_estimator():
    """The sampled estimators against the exact rule at N = 3: every value within 4 standard
    errors (R = 16 replicas: the error estimate has 15 degrees of freedom, so a 4σ excursion
    of one of the ~10 independent comparisons has probability ~1e-2 for a random seed; the
    seeds here are fixed).  ε[1] and ε0[1] are exact identities of the ratio (ε0[1] = 1), so
    their errors are rounding: a floor of 1e-14 covers that.  Controls: errors are positive,
    shrink like 1/√K for pseudo-random samples (4x samples: ratio 0.5; accepted 0.25..0.8,
    about 2.3 times the ±18% spread of a 15-dof error estimate), Sobol points beat them, and
    the seed changes the numbers."""
    exact = run_json("--order", "3")[0]["orders"]
    keys = ("D_star", "lambda_star", "eps", "eps0")
    errs = {}
    for est, seed in (("mc", "1"), ("sobol", "1"), ("mc", "7")):
        rc, out, err = run("--format", "json", "--order", "3", "--estimator", est, "--samples", "64",
                           "--replicas", "16", "--seed", seed)
        check(rc == 0, f"{est}: exit {rc}: {err.strip()}")
        o = json.loads(out)[0]["orders"]
        errs[(est, seed)] = o
        for x, y in zip(o, exact):
            for k in keys:
                e = x[k + "_stderr"]
                check(abs(x[k] - y[k]) <= 4 * e + 1e-14,
                      f"{est} N={x['N']} {k}: {x[k]!r} vs exact {y[k]!r}, stderr {e!r}")
            check(x["D_star_stderr"] > 0 and x["lambda_star_stderr"] > 0, f"{est}: zero errors")
    mc, sob = errs[("mc", "1")], errs[("sobol", "1")]
    check(all(s["D_star_stderr"] < m["D_star_stderr"] for s, m in zip(sob, mc)), "sobol not better")
    check(mc[2]["D_star"] != errs[("mc", "7")][2]["D_star"], "the seed has no effect")
    big = run_json("--order", "3", "--estimator", "mc", "--samples", "256", "--replicas", "16")[0]["orders"]
    ratio = big[2]["D_star_stderr"] / mc[2]["D_star_stderr"]
    check(0.25 < ratio < 0.8, f"stderr ratio for 4x samples: {ratio}")
    finish()


def reference_json(*args):
    return run_json(*args)


def case_reference_corner():
    """The (N, P) table at its corner N = 2, P = 2 with the paper's linearised reference is
    the paper's state and transport: eps0 there equals closed_form.eps0_2, D*, λ* equal D2,
    lambda2.  Independent routes: the reference module's moment solver at P = 2 versus the
    state module's root solve of (3.14)-(3.15) plus the closed forms.  1e-11 (relative; absolute
    for ε0): both root solves converge to ~1e-15 relative and the transport is well
    conditioned (measured ≤ 4e-16).  Control: the full reference differs at P = 2 already
    (the paper drops the c0² terms), by ~1e-9 in ε0."""
    args = PAPER + ["--order", "2", "--alpha", "0.3,0.8", "--mass-ratio", "0.5,3", "--table"]
    data = run_json(*args)
    check(len(data) == 4, f"{len(data)} points")
    for p in data:
        cf, where = p["closed_form"], p["params"]
        check(set(p) == POINT_KEYS | {"table"}, f"keys {set(p)}")
        corner = [x for x in p["table"] if x["N"] == 2 and x["P"] == 2]
        check(len(corner) == 1, f"no corner at {where}")
        c = corner[0]
        check(abs(c["eps0"] - cf["eps0_2"]) < 1e-11, f"eps0 {c['eps0']!r} vs {cf['eps0_2']!r} at {where}")
        check(abs(c["D_star"] / cf["D2"] - 1) < 1e-11, f"D* at {where}")
        check(abs(c["lambda_star"] / cf["lambda2"] - 1) < 1e-11, f"lambda* at {where}")
    full = run_json("--reference", "full", "--ref-order", "2", "--order", "2", "--grain-model",
                    "maxwellian", "--table")[0]
    c = [x for x in full["table"] if x["N"] == 2][0]
    check(abs(c["eps0"] - full["closed_form"]["eps0_2"]) > 1e-10, "full reference equals the paper's")
    finish()


def case_reference_error_bar():
    """The full-reference best estimate of ε0 - 1 (corner of the table, error from its tail)
    must cover its difference to the corner of a larger table (N, P) = (6, 7) -> (12, 13).
    JSON layout: reference{order, a[P+1], b[P+1], T_star, T0_over_T, ...}, table with one entry
    per (N, P) and the keys N, P, D_star, lambda_star, eps, eps0, eps0_best{value, error}.
    Control: the error bar is not vacuous, i.e. smaller than the change from N = 2 to 6."""
    for extra in ([], ["--alpha", "0.3", "--mass-ratio", "2"], ["--alpha", "0.8", "--mass-ratio", "0.2"]):
        small = run_json("--order", "6", "--table", *extra)[0]
        large = run_json("--order", "12", *extra)[0]
        r = small["reference"]
        check(r["order"] == 7 and len(r["a"]) == 8 and len(r["b"]) == 8 and r["a"][0] == 1
              and r["b"][0] == 1 and r["a"][1] == 0, f"reference {r}")
        check(r["converging"] is True, f"{extra}: reference not converging")
        check(r["T_star"] == small["state"]["T_star"]
              and r["T0_over_T"] == small["state"]["T0_over_T"], "state is the reference's")
        check(abs(r["T_star"] / small["paper_state"]["T_star"] - 1) < 1e-3
              and abs(r["T0_over_T"] / small["paper_state"]["T0_over_T"] - 1) < 1e-3,
              "reference T*, T0/T near the paper's")
        check(len(small["table"]) == 6 * 6, f"{len(small['table'])} table entries")
        check(all(set(x) == {"N", "P", "D_star", "lambda_star", "eps", "eps0"} for x in small["table"]),
              "table keys")
        b, B = small["eps0_best"], large["eps0_best"]
        check(set(b) == BEST_KEYS, f"eps0_best keys {set(b)}")
        diff = abs(b["value"] - B["value"])
        check(diff <= b["error"], f"{extra}: |best(6,7) - best(12,13)| = {diff:.3g} > error {b['error']:.3g}")
        t = {(x["N"], x["P"]): x["eps0"] for x in small["table"]}
        check(b["error"] < abs(t[(6, 7)] - t[(2, 7)]), f"{extra}: error bar {b['error']} is vacuous")
        check(B["error"] < b["error"], f"{extra}: the larger table is not more precise")
    finish()


def case_reference_enoconv():
    """A reference series that stops converging (α = 0.1 with a weak bath, γ* = 0.001, so
    T/T_b ≈ 0.006 < 1/2) cannot be trusted: exit 1, a warning on stderr, JSON
    reference.converging false with the SONINE_ENOCONV verdict, and the text marks the best
    estimate unreliable.  Control: the default case converges (reference_error_bar)."""
    args = ["--alpha", "0.1", "--gamma-star", "0.001", "--reference", "full", "--order", "3",
            "--ref-order", "12"]
    rc, out, err = run(*args)
    check(rc == 1, f"exit {rc}")
    check("warning" in err and "does not converge" in err, f"stderr {err.strip()!r}")
    check("SONINE_ENOCONV" in out and "unreliable" in out, "text verdict")
    r = run_json(*args, expect=1)[0]["reference"]
    check(r["converging"] is False and r["verdict"].startswith("SONINE_ENOCONV"), f"verdict {r['verdict']}")
    check(r["T_over_Tb"] < 0.5, f"T/T_b = {r['T_over_Tb']}")
    finish()


def case_refused_orders():
    """Orders the engine refuses (here τ0 = 0.02 with c0 = 0 on the paper's state, inside
    the admissible range of c0: the expansion about a cold intruder Maxwellian is
    ill-conditioned from order 5 on) are never printed as numbers: exit 1,
    stderr names them, JSON holds the valid orders and a note, text shows only valid rows,
    CSV rows of refused orders have no values but a note."""
    rc, out, err = run("--tau0", "0.02", "--c0", "0", "--order", "6", *PAPER)
    check(rc == 1, f"exit {rc}")
    check("orders 5..6 refused" in err, f"stderr {err.strip()}")
    rows = [l for l in out.splitlines() if not l.startswith("#")]
    rows = rows[:[k for k, l in enumerate(rows) if l.startswith("best estimate")][0]]
    check(len(rows) == 1 + 4, f"text rows {len(rows)}")
    check("REFUSED" in out and "nan" not in out.lower(), "text output")
    data = run_json("--tau0", "0.02", "--c0", "0", "--order", "6", *PAPER, expect=1)[0]
    check(len(data["orders"]) == 4 and data["engine"]["n_valid"] == 4, "JSON orders")
    check(len(data["notes"]) >= 1 and all("order" in n and "5" in n for n in data["notes"]),
          f"notes {data.get('notes')}")
    rc, out, err = run("--format", "csv", "--tau0", "0.02", "--c0", "0", "--order", "6", *PAPER)
    r = list(csv.DictReader(io.StringIO(out)))
    check(rc == 1 and len(r) == 6, f"csv rows {len(r)}")
    check(all(x["D_star"] != "" and x["note"] == "" for x in r[:4]), "csv valid rows")
    check(all(x["D_star"] == "" and "5" in x["note"] for x in r[4:]), "csv refused rows")
    # Control: the same point at a lower order is accepted.
    rc, out, err = run("--tau0", "0.02", "--c0", "0", "--order", "4", *PAPER)
    check(rc == 0 and err == "", f"--order 4 exit {rc}: {err.strip()}")
    finish()


def case_progress_line():
    """The progress line appears only when stderr is a terminal and is erased at the end: with
    a pseudo-terminal as stderr a sweep that takes more than half a second draws it (carriage
    returns, 'point k of n') and ends with the line blanked; without one nothing is printed.
    The sweep is sized from a timed probe to last about 1.5 s (3x the delay before the first
    draw), so the check neither depends on the machine's speed nor runs long under sanitizers."""
    import os
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
    from pty_capture import stderr_on_tty
    import time
    t0 = time.monotonic()
    probe = subprocess.run([BIN, "--format", "csv", "--mass-ratio", "1:20:1", "--order", "15"],
                           capture_output=True, text=True, timeout=60)
    per_point = (time.monotonic() - t0) / 20
    n = max(20, min(20000, math.ceil(1.5 / per_point)))
    args = [BIN, "--format", "csv", "--mass-ratio", f"1:{n}:1", "--order", "15"]
    check(probe.returncode == 0 and probe.stderr == "", f"no tty: stderr {probe.stderr[:80]!r}")
    p = subprocess.run(args, capture_output=True, text=True, timeout=60)
    check(p.returncode == 0 and p.stderr == "", f"no tty: stderr {p.stderr[:80]!r}")
    status, text = stderr_on_tty(args, timeout=60)
    check(status == 0, f"tty run exit {status}")
    check("point " in text and f" of {n}" in text, f"no progress line ({n} points): {text[:120]!r}")
    # the fields of tqdm's line: elapsed time, rate, time left
    line = next((l for l in text.split("\r") if "point " in l), "")
    check(re.search(r"point \d+ of \d+ \(\d+%\) \| \d+:\d\d elapsed \| \S+ points/s \| "
                    r"(\d+:\d\d|\?) left", line) is not None, f"progress line fields: {line!r}")
    tail = text.rstrip(" ")
    check(text.endswith("\r") and tail.endswith("\r"), f"progress line not erased: {text[-60:]!r}")
    finish()


def case_help_version():
    rc, out, err = run("--help")
    check(rc == 0 and err == "", f"--help exit {rc}")
    for opt in ("--d", "--alpha", "--alpha0", "--mass-ratio", "--size-ratio", "--phi",
                "--Tb-star", "--chi", "--chi0", "--R", "--R0", "--gamma-star",
                "--gamma0-star", "--tau0", "--c0", "--c", "--order", "--format", "--help",
                "--version", "--estimator", "--samples", "--replicas", "--seed", "--reference",
                "--ref-order", "--grain-model", "--table"):
        check(f"  {opt} " in out, f"--help does not document {opt}")
    rc, out, err = run("--version")
    check(rc == 0 and out.startswith("sonine-converge") and any(ch.isdigit() for ch in out),
          f"--version: {out!r}")
    # a help or version that cannot be written is a failure (exit 1, a message), not success
    for opt in ("--help", "--version"):
        with open("/dev/full", "w") as full:
            p = subprocess.run([BIN, opt], stdout=full, stderr=subprocess.PIPE, text=True,
                               timeout=60)
        check(p.returncode == 1 and "cannot write" in p.stderr,
              f"{opt} > /dev/full: exit {p.returncode}, stderr {p.stderr.strip()!r}")
    finish()


def case_edge_reproducers():
    """Issue reproducers at the numeric edges, each now refused or answered honestly:
    --mass-ratio 1e8 refused every order with "orders 1..0 are valid"; --d 2 named the C
    fields (R, gamma_star) instead of the options; --tau0 1e-4 --order 2 printed
    eps0 - 1 = -5.16 with exit 0 (the derived c0 = 898005 is now bad input); the Monte Carlo
    estimator at --order 40 took 252 s whatever --samples (its cost now scales with the
    samples: this run must finish well inside the test's timeout)."""
    rc, out, err = run("--mass-ratio", "1e8")
    check(rc == 1, f"--mass-ratio 1e8: exit {rc}")
    check("1..0" not in err and "1..0" not in out, f"--mass-ratio 1e8 message: {err.strip()}")
    check("no order is valid" in err, f"--mass-ratio 1e8: {err.strip()}")
    rc, out, err = run("--d", "2")
    check(rc == 2 and "--R" in err and "--gamma-star" in err and "gamma_star" not in err
          and "callback" not in err, f"--d 2: exit {rc}: {err.strip()}")
    rc, out, err = run("--d", "2", "--R", "2", "--size-ratio", "2")
    check(rc == 2 and "--R0" in err and "--gamma0-star" in err and "--size-ratio" in err,
          f"--d 2 --size-ratio 2: {err.strip()}")
    rc, out, err = run("--tau0", "1e-4", "--order", "2")
    check(rc == 2 and "--tau0" in err and out == "", f"--tau0 1e-4: exit {rc}: {err.strip()}")
    import time
    t0 = time.monotonic()
    rc, out, err = run("--estimator", "mc", "--samples", "2", "--order", "40", "--format", "json")
    check(rc in (0, 1), f"mc order 40: exit {rc}: {err.strip()[:200]}")
    print(f"--estimator mc --samples 2 --order 40: {time.monotonic() - t0:.1f} s (252 s before)")
    finish()


def case_fuzz():
    """A seeded random fuzz over every option of the tool (physical values in and far out of
    range, sweeps, the model and estimator options, formats): exit 0 must carry only finite,
    physically admissible numbers (T* > 0, D* > 0, λ* > 0, |c|, |c0| < 1 unless given), any
    other exit is 1 or 2 with a message on stderr.  Bounded budget: at most 40 s or 1500 runs."""
    import random
    import time
    rng = random.Random(20261215)
    wild = ["0", "-1", "1e-300", "1e300", "nan", "inf", "1e-8", "1e8", "abc", "0.5:0.2:0.1", ""]

    def val(lo, hi, log=False):
        if rng.random() < 0.2:
            return rng.choice(wild)
        if log:
            return "%.6g" % math.exp(rng.uniform(math.log(lo), math.log(hi)))
        return "%.6g" % rng.uniform(lo, hi)

    phys = {"--alpha": (0.05, 1), "--alpha0": (0.05, 1), "--mass-ratio": (0.01, 100, True),
            "--size-ratio": (0.1, 10, True), "--phi": (0.001, 0.5), "--Tb-star": (0.01, 100, True),
            "--chi": (0.5, 5), "--chi0": (0.5, 5), "--R": (0.5, 10), "--R0": (0.5, 10),
            "--gamma-star": (0.01, 10, True), "--gamma0-star": (0.01, 10, True),
            "--tau0": (0.3, 3), "--c0": (-0.3, 0.5), "--c": (-0.3, 0.5)}
    other = {"--d": lambda: rng.choice(["2", "3", "3", "3", "4", "2.5"]),
             "--order": lambda: rng.choice(["1", "2", "4", "6", "0", "41", "x"]),
             "--reference": lambda: rng.choice(["full", "paper", "linear"]),
             "--ref-order": lambda: rng.choice(["2", "3", "5", "7", "1", "17"]),
             "--grain-model": lambda: rng.choice(["sonine", "maxwellian", "gaussian"]),
             "--estimator": lambda: rng.choice(["exact", "exact", "mc", "sobol", "bad"]),
             "--samples": lambda: rng.choice(["2", "16", "64", "1", "1e3"]),
             "--replicas": lambda: rng.choice(["2", "4", "1", "70000"]),
             "--seed": lambda: rng.choice(["0", "7", "65535", "65536", "-1"]),
             "--table": None}
    t_end = time.monotonic() + 40
    runs = 0
    exits = {0: 0, 1: 0, 2: 0}
    while time.monotonic() < t_end and runs < 1500:
        args = ["--format", "json", "--order", rng.choice(["2", "3", "4"])]
        for opt in rng.sample(sorted(phys), rng.randint(0, 4)):
            spec = phys[opt]
            v = val(*spec)
            if rng.random() < 0.1 and v not in wild:
                v = v + "," + val(*spec)  # a two-point sweep
            args += [opt, v]
        for opt in rng.sample(sorted(other), rng.randint(0, 3)):
            args += [opt] if other[opt] is None else [opt, other[opt]()]
        p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=60)
        runs += 1
        exits[p.returncode] = exits.get(p.returncode, 0) + 1
        if p.returncode not in (0, 1, 2):
            check(False, f"{args}: exit {p.returncode} (a crash?) {p.stderr[-200:]!r}")
            continue
        if p.returncode != 0:
            check(p.stderr.strip() != "", f"{args}: exit {p.returncode} without a message")
            if p.returncode == 2:
                check(p.stdout == "", f"{args}: exit 2 but printed {p.stdout[:80]!r}")
                continue
        try:
            data = json.loads(p.stdout, parse_constant=reject_constant)
        except ValueError as e:
            check(False, f"{args}: exit {p.returncode}, output not JSON without NaN: {e}")
            continue
        given = set(a for a in args if a.startswith("--"))
        for point in data:
            if "error" in point:
                check(p.returncode == 1, f"{args}: an error object with exit 0")
                continue
            s = point["state"]
            ok = s["T_star"] > 0 and s["T0_over_T"] > 0
            ok &= "--c" in given or abs(s["c"]) < 1
            ok &= "--c0" in given or abs(s["c0"]) < 1
            for o in point["orders"]:
                ok &= o["D_star"] > 0 and o["lambda_star"] > 0
            ok &= all(math.isfinite(v) for v in point["eps0_best"].values())
            check(ok, f"{args}: inadmissible numbers with exit {p.returncode}: {s}")
    print(f"fuzz: {runs} runs, exits {exits}")
    check(runs >= 50, f"only {runs} runs in the budget")
    check(exits[0] >= runs // 10 and exits[2] >= runs // 10, f"the fuzz misses a class: {exits}")
    finish()


def _catches_sigint(pid):
    """Whether process pid has a SIGINT handler installed (SigCgt of /proc/PID/status)."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("SigCgt:"):
                    return bool(int(line.split()[1], 16) >> 1 & 1)
    except (OSError, ValueError):
        pass
    return False


def case_interrupt_sweep():
    """Ctrl-C in a serial sweep prints the points computed, marked interrupted, exit 1 (before:
    `--alpha 0.1:1:0.002 --order 20` was killed with nothing printed).  Seeded SIGINT times
    (0 to 1.2 s after the tool has installed its handler), JSON, CSV and text: exit 1, one
    stderr line "interrupted after k of n points", the output valid in its format with
    exactly k points (the JSON list, the CSV rows' distinct alpha, the text note), each the
    same as in the run of those points alone (the first k of the sweep, bit for bit in JSON).
    A sweep not interrupted is unchanged (exit 0, no note)."""
    import random
    import signal
    import time
    rng = random.Random(20261222)
    sweep = ["--alpha", "0.1:1:0.01", "--order", "12"]
    n = 91
    stopped, printed = 0, []
    for case in range(6):
        fmt = ("json", "csv", "text")[case % 3]
        delay = rng.uniform(0.0, 1.2)
        proc = subprocess.Popen([BIN, *sweep, "--format", fmt], stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        t0 = time.monotonic()
        while not _catches_sigint(proc.pid) and proc.poll() is None and time.monotonic() - t0 < 30:
            time.sleep(0.005)
        time.sleep(delay)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=120)
        where = f"{fmt}, SIGINT {delay:.2f} s in: exit {proc.returncode}, {err.strip()[:200]!r}"
        if proc.returncode == 0:  # the sweep finished before the signal: nothing to judge
            check(len(json.loads(out)) == n if fmt == "json" else True, where)
            continue
        import re
        m = re.fullmatch(r"sonine-converge: interrupted after (\d+) of (\d+) points; printing "
                         r"those\n", err)
        check(proc.returncode == 1 and m is not None and int(m.group(2)) == n, where)
        if not m:
            continue
        k = int(m.group(1))
        stopped += 1
        printed.append(k)
        first = ["--alpha", f"0.1:{0.1 + 0.01 * (k - 1):.2f}:0.01", "--order", "12"]
        if fmt == "json":
            got = json.loads(out, parse_constant=reject_constant)
            check(len(got) == k, where + f": {len(got)} points printed")
            if k:
                rc, ref, _ = run(*first, "--format", "json")
                check(got == json.loads(ref), where + ": differs from the run of those points")
        elif fmt == "csv":
            rows = list(csv.DictReader(io.StringIO(out)))
            check(len({r["params.alpha"] for r in rows}) == k, where + f": {len(rows)} rows")
        else:
            check(f"# INTERRUPTED: the first {k} of {n} points" in out, where + ": no note")
    print(f"{stopped} of 6 sweeps interrupted (points printed: {printed})")
    check(stopped >= 4, "the signals came too late to test anything")
    rc, out, err = run("--alpha", "0.1:0.2:0.05", "--order", "3")
    check(rc == 0 and "INTERRUPTED" not in out and err == "", f"no signal: exit {rc}, {err!r}")
    finish()


if __name__ == "__main__":
    main(globals())
