"""Checks of the tools' spectra: usage check_spectrum.py BINARY CASE.

Each case runs the built tool and exits non-zero (with a message) on the first failed check.
The physics is tested in tests/test_spectrum.c; here: the output's shape and keys, the exact
identities that tie it to the tool's own orders, and bad input.
"""
import json
import math
import subprocess
import sys

BIN = sys.argv[1]
SPECTRUM_KEYS = {"omega", "N", "D_re", "D_im", "lambda_re", "lambda_im", "eps0", "eps"}
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(*args):
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=100)
    return p.returncode, p.stdout, p.stderr


def reject_constant(name):
    raise ValueError("JSON holds the non-number " + name)


def finish():
    if failures:
        print(f"{len(failures)} check(s) failed")
        sys.exit(1)
    print("all checks passed")


def case_converge_json():
    """--omega adds "spectrum" to every point: one object per (frequency, order), orders
    fastest; at ω* = 0 the values are the point's own orders (the same matrix solved by two
    LU factorisations: 1e-13 relative); the imaginary parts vanish there; ω Im D*/τ0 → 1 and
    ω Im λ* → 1 at ω* = 1e4 (C(0) = T0/m0, R(0) = 1/m0: next term ~1e-4)."""
    rc, out, err = run("--format", "json", "--order", "5", "--omega", "0,0.5:1.5:0.5,1e4",
                       "--alpha", "0.3,0.7")
    check(rc == 0, f"exit {rc}: {err.strip()}")
    data = json.loads(out, parse_constant=reject_constant)
    check(len(data) == 2, f"{len(data)} points")
    for point in data:
        spec = point.get("spectrum", [])
        check(len(spec) == 5 * 5, f"{len(spec)} spectrum entries, expected 25")
        for e in spec:
            check(set(e) == SPECTRUM_KEYS, f"keys {set(e)}")
            check(all(isinstance(v, (int, float)) and math.isfinite(v) for v in e.values()),
                  f"non-finite entry {e}")
        check([e["omega"] for e in spec[::5]] == [0, 0.5, 1, 1.5, 1e4],
              f"frequencies {[e['omega'] for e in spec[::5]]}")
        check([e["N"] for e in spec[:5]] == [1, 2, 3, 4, 5], "orders 1..5, fastest")
        orders = {o["N"]: o for o in point["orders"]}
        for e in spec[:5]:
            o = orders[e["N"]]
            for a, b in (("D_re", "D_star"), ("lambda_re", "lambda_star"), ("eps0", "eps0"),
                         ("eps", "eps")):
                check(abs(e[a] - o[b]) <= 1e-13 * abs(o[b]), f"N={e['N']}: {a} {e[a]} vs {b} {o[b]}")
            check(e["D_im"] == 0 and e["lambda_im"] == 0, "imaginary parts at omega = 0")
        tau0 = point["state"]["T0_over_T"]
        hi = spec[-1]
        check(abs(1e4 * hi["D_im"] / tau0 - 1) < 2e-4, f"w Im D/tau0 = {1e4 * hi['D_im'] / tau0}")
        check(abs(1e4 * hi["lambda_im"] - 1) < 2e-4, f"w Im lambda = {1e4 * hi['lambda_im']}")
    rc, out, err = run("--format", "json")
    check(rc == 0 and "spectrum" not in json.loads(out)[0], "no spectrum key without --omega")
    finish()


def case_converge_text():
    """One point, text: the spectrum table follows the orders, one row per frequency, with
    ε0(ω) − 1 equal to the JSON's at the largest order (printed to 7 digits)."""
    rc, out, err = run("--order", "4", "--omega", "0,3,10")
    check(rc == 0, f"exit {rc}: {err.strip()}")
    lines = out.splitlines()
    i = next((k for k, l in enumerate(lines) if l.startswith("Frequency-resolved")), None)
    check(i is not None, "no spectrum table")
    if i is not None:
        rows = [l.split() for l in lines[i + 1:] if l.strip() and not l.startswith("#")][1:]
        check(len(rows) == 3, f"{len(rows)} rows")
        rc, js, _ = run("--format", "json", "--order", "4", "--omega", "0,3,10")
        spec = [e for e in json.loads(js)[0]["spectrum"] if e["N"] == 4]
        for r, e in zip(rows, spec):
            check(abs(float(r[0]) - e["omega"]) < 1e-12 and
                  abs(float(r[5]) - (e["eps0"] - 1)) <= 1e-6 * abs(e["eps0"] - 1),
                  f"row {r} vs {e}")
    finish()


def case_converge_usage():
    """Bad --omega and unsupported combinations exit 2 with one line naming --omega."""
    for args in (["--omega", "-1"], ["--omega", "nan"], ["--omega", "abc"], ["--omega", ""],
                 ["--omega", "1", "--format", "csv"], ["--omega", "1", "--alpha", "0.3,0.5"],
                 ["--omega", "1", "--table"]):
        rc, out, err = run(*args)
        check(rc == 2 and out == "" and "--omega" in err and len(err.strip().splitlines()) == 1,
              f"{args}: exit {rc}, stdout {out[:80]!r}, stderr {err.strip()!r}")
    finish()


if __name__ == "__main__":
    globals()["case_" + sys.argv[2]]()
