"""Checks of the sonine-converge command line: usage check_converge.py BINARY CASE.

Each case runs the built tool and exits non-zero (with a message) on the first failed check.
"""
import csv
import io
import json
import math
import subprocess
import sys

BIN = sys.argv[1]

PARAMS_KEYS = {"d", "phi", "Tb_star", "alpha", "alpha0", "mass_ratio", "size_ratio"}
STATE_KEYS = {"T_star", "c", "T0_over_T", "c0", "gamma_star", "gamma0_star",
              "chi", "chi0", "R", "R0"}
CLOSED_KEYS = {"nu1", "nu2", "nu3", "nu4", "D1", "D2", "lambda1", "lambda2",
               "eps_2", "eps0_2"}

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(*args):
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout, p.stderr


def reject_constant(name):
    raise ValueError("JSON holds the non-number " + name)


def run_json(*args, expect=0):
    rc, out, err = run("--format", "json", *args)
    check(rc == expect, f"{args}: exit {rc}, expected {expect}; stderr: {err.strip()}")
    # NaN and Infinity are not JSON; the tool must never print them.
    return json.loads(out, parse_constant=reject_constant)


def finish():
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all checks passed")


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
    rc, out, err = run("--order", "3")
    check(rc == 2 and "engine" in err, f"--order 3: exit {rc}, {err.strip()}")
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
    check(set(ok) == {"params", "state", "closed_form"}, f"good point keys {set(ok)}")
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
            rows = list(csv.DictReader(io.StringIO(out)))
            check(len(rows) == 2, f"csv: {len(rows)} rows")
            check(rows[0]["error.message"] == "" and rows[0]["state.T_star"] != "", "csv good row")
            check(rows[1]["error.message"] == msg and rows[1]["state.T_star"] == ""
                  and int(rows[1]["error.status"]) == bad["error"]["status"], "csv error row")
        else:
            check(msg in out, "text table lacks the message")
    finish()


def case_json_keys():
    """JSON: a list of objects with exactly the stable keys, every value a finite number."""
    for args in ([], ["--alpha", "0.3,0.9", "--mass-ratio", "0.5,2"], ["--order", "1"]):
        data = run_json(*args)
        check(isinstance(data, list) and len(data) >= 1, f"{args}: not a non-empty list")
        for point in data:
            check(set(point) == {"params", "state", "closed_form"}, f"{args}: keys {set(point)}")
            for group, keys in (("params", PARAMS_KEYS), ("state", STATE_KEYS),
                                ("closed_form", CLOSED_KEYS)):
                got = set(point.get(group, {}))
                check(got == keys, f"{args}: {group} keys differ: extra {got - keys}, "
                                   f"missing {keys - got}")
                for k, v in point.get(group, {}).items():
                    check(isinstance(v, (int, float)) and not isinstance(v, bool)
                          and math.isfinite(v), f"{args}: {group}.{k} = {v!r}")
            check(isinstance(point["params"]["d"], int), f"{args}: d is not an integer")
    default = run_json()[0]["params"]
    # sonine_params_default: d = 3, φ = 0.1, T_b* = 1, σ0 = σ, m0/m = 0.5, α = α0 = 0.5.
    check(default == {"d": 3, "phi": 0.1, "Tb_star": 1, "alpha": 0.5, "alpha0": 0.5,
                      "mass_ratio": 0.5, "size_ratio": 1}, f"default params {default}")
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
    rows = list(csv.DictReader(io.StringIO(out)))
    check(len(rows) == len(data) == 4, f"{len(rows)} CSV rows, {len(data)} JSON points")
    flat_keys = {f"{g}.{k}" for g, keys in (("params", PARAMS_KEYS), ("state", STATE_KEYS),
                                          ("closed_form", CLOSED_KEYS)) for k in keys}
    header = set(rows[0]) if rows else set()
    check(flat_keys <= header, f"CSV lacks {flat_keys - header}")
    check(header - flat_keys <= {"error.status", "error.message"}, f"CSV extra {header - flat_keys}")
    for row, point in zip(rows, data):
        for g in ("params", "state", "closed_form"):
            for k, v in point[g].items():
                check(float(row[f"{g}.{k}"]) == v, f"{g}.{k}: CSV {row[f'{g}.{k}']} JSON {v}")
        check(row["error.status"] == "" and row["error.message"] == "", "error fields set")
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
        s, cf, par = p["state"], p["closed_form"], p["params"]
        check(abs(cf["eps0_2"] - 1) < 1e-13, f"eps0_2 - 1 = {cf['eps0_2'] - 1} at {par}")
        t0_over_tb = s["T0_over_T"] * s["T_star"] / par["Tb_star"]
        check(abs(cf["eps_2"] / t0_over_tb - 1) < 1e-13, f"eps_2 = {cf['eps_2']}, T0/Tb = {t0_over_tb} at {par}")
    finish()


def case_text_table():
    """Text: note lines, one header, one aligned row per point; --order selects the columns."""
    rc, out, err = run()
    check(rc == 0, f"default run exit {rc}: {err.strip()}")
    lines = [l for l in out.splitlines() if not l.startswith("#")]
    check(len(lines) == 2, f"default run: {len(lines)} non-note lines")
    header = lines[0].split()
    for col in ("T*", "c", "T0/T", "c0", "D*[1]", "λ*[1]", "ε[1]", "ε0[1]-1",
                "D*[2]", "λ*[2]", "ε[2]", "ε0[2]-1"):
        check(col in header, f"default header lacks {col}: {header}")
    check(len(lines[1].split()) == len(header), "row and header widths differ")
    check(all(line.rstrip() == line for line in out.splitlines()), "trailing blanks")
    # Right-aligned numeric columns: every line has the same display length.
    check(len({len(line) for line in lines}) == 1, "rows are not aligned")
    # The text values agree with JSON to the printed 6 digits.
    j = run_json()[0]
    row = dict(zip(header, lines[1].split()))
    for col, val in (("T*", j["state"]["T_star"]), ("D*[2]", j["closed_form"]["D2"]),
                     ("ε0[2]-1", j["closed_form"]["eps0_2"] - 1)):
        check(float(row[col]) == float(f"{val:.6g}"), f"{col}: text {row[col]} json {val}")
    rc, out, err = run("--order", "1")
    check(rc == 0 and "D*[1]" in out and "D*[2]" not in out, "--order 1 columns")
    # A sweep shows the varying parameters as columns.
    rc, out, err = run("--alpha", "0.3,0.6", "--mass-ratio", "1,2")
    lines = [l for l in out.splitlines() if not l.startswith("#")]
    check(len(lines) == 5, f"2x2 sweep: {len(lines)} lines")
    check(lines[0].split()[:3] == ["α", "α0", "m0/m"], f"sweep header {lines[0].split()[:3]}")
    finish()


def case_help_version():
    rc, out, err = run("--help")
    check(rc == 0 and err == "", f"--help exit {rc}")
    for opt in ("--d", "--alpha", "--alpha0", "--mass-ratio", "--size-ratio", "--phi",
                "--Tb-star", "--chi", "--chi0", "--R", "--R0", "--gamma-star",
                "--gamma0-star", "--tau0", "--c0", "--c", "--order", "--format", "--help",
                "--version"):
        check(f"  {opt} " in out, f"--help does not document {opt}")
    rc, out, err = run("--version")
    check(rc == 0 and out.startswith("sonine-converge") and any(ch.isdigit() for ch in out),
          f"--version: {out!r}")
    finish()


globals()["case_" + sys.argv[2]]()
