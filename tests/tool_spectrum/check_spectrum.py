"""Checks of the tools' spectra: usage check_spectrum.py BINARY CASE.

Each case runs the built tool and exits non-zero (with a message) on the first failed check.
The physics is tested in tests/test_spectrum.c; here: the output's shape and keys, the exact
identities that tie it to the tool's own orders, and bad input.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from tool_check import check, finish, main, reject_constant, run  # noqa: E402

SPECTRUM_KEYS = {"omega", "N", "D_re", "D_im", "lambda_re", "lambda_im", "eps0", "eps"}
# spectrum_best's keys, in the order of the library's field table (JSON and the CSV header)
BEST_ORDER = ["omega", "N", "eps0", "eps0_error", "eps0_change_N", "eps0_change_P", "eps",
              "eps_error", "eps_change_N", "eps_change_P", "D_re", "D_im", "D_error",
              "lambda_re", "lambda_im", "lambda_error"]
BEST_KEYS = set(BEST_ORDER)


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
        # spectrum_best: one object per frequency, the corner N = 5 of "spectrum" (the same
        # numbers), its error the sum of the two tail changes; at omega = 0 the error is
        # eps0_best's (a second route to the same number: 1e-14 absolute, the roundoff of
        # epsilon0 ~ 1 from the two routes, measured 4e-16)
        best = point.get("spectrum_best", [])
        check([b.get("omega") for b in best] == [0, 0.5, 1, 1.5, 1e4], f"spectrum_best {best}")
        for b, e in zip(best, spec[4::5]):
            check(list(b) == BEST_ORDER, f"keys {list(b)}")
            check(b["N"] == 5 and all(b[k] == e[k] for k in ("omega", "eps0", "eps", "D_re",
                                                               "D_im", "lambda_re", "lambda_im")),
                  f"spectrum_best {b} vs the corner {e}")
            check(b["eps0_error"] == b["eps0_change_N"] + b["eps0_change_P"] and
                  b["eps_error"] == b["eps_change_N"] + b["eps_change_P"] and
                  min(b["eps0_change_N"], b["eps0_change_P"], b["eps_change_N"],
                      b["eps_change_P"], b["D_error"], b["lambda_error"]) > 0, f"errors {b}")
        if best:
            check(abs(best[0]["eps0_error"] - point["eps0_best"]["error"]) <= 1e-14,
                  f"error at omega = 0 {best[0]['eps0_error']} vs eps0_best's "
                  f"{point['eps0_best']['error']}")
        tau0 = point["state"]["T0_over_T"]
        hi = spec[-1]
        check(abs(1e4 * hi["D_im"] / tau0 - 1) < 2e-4, f"w Im D/tau0 = {1e4 * hi['D_im'] / tau0}")
        check(abs(1e4 * hi["lambda_im"] - 1) < 2e-4, f"w Im lambda = {1e4 * hi['lambda_im']}")
    rc, out, err = run("--format", "json")
    check(rc == 0 and "spectrum" not in json.loads(out)[0] and
          "spectrum_best" not in json.loads(out)[0], "no spectrum keys without --omega")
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
        best = json.loads(js)[0]["spectrum_best"]
        for r, e, b in zip(rows, spec, best):
            # the error columns: 2 significant digits of spectrum_best's eps0_error (after Δ)
            # and eps_error (after ε(ω)): 0.05 relative covers the rounding of %.1e
            check(len(r) == 10 and abs(float(r[0]) - e["omega"]) < 1e-12 and
                  abs(float(r[5]) - (e["eps0"] - 1)) <= 1e-6 * abs(e["eps0"] - 1) and
                  abs(float(r[7]) - b["eps0_error"]) <= 0.05 * b["eps0_error"] and
                  abs(float(r[8]) - e["eps"]) <= 1e-11 and
                  abs(float(r[9]) - b["eps_error"]) <= 0.05 * b["eps_error"],
                  f"row {r} vs {e}, {b}")
    finish()


def case_converge_usage():
    """Bad --omega and unsupported combinations exit 2 with one line naming --omega."""
    # --estimator mc|sobol: the spectra would rest on the exact rules beside sampled orders
    # (before: exit 0, spectrum D_re(0) = 0.29719 vs the orders' D* = 0.30082)
    for args in (["--omega", "-1"], ["--omega", "nan"], ["--omega", "abc"], ["--omega", ""],
                 ["--omega", "1", "--alpha", "0.3,0.5"], ["--omega", "1", "--table"],
                 ["--omega", "1", "--table", "--format", "csv"],
                 ["--omega", "0", "--estimator", "mc", "--samples", "64", "--replicas", "2",
                  "--format", "json"],
                 ["--omega", "0", "--estimator", "sobol", "--format", "json"]):
        rc, out, err = run(*args)
        check(rc == 2 and out == "" and "--omega" in err and len(err.strip().splitlines()) == 1,
              f"{args}: exit {rc}, stdout {out[:80]!r}, stderr {err.strip()!r}")
    finish()


def case_refused_frequency():
    """The issue's reproducer: --omega 1,1e200 (1e200 beyond the point's largest frequency,
    ~1.8e146).  Every format agrees: exit 1, one message naming 1e+200 and the valid range;
    the valid frequency kept with finite numbers (the same as alone), the refused one a row of
    missing values (null in JSON, '-' in text) and a note in JSON.  Before: JSON exited 0 with
    "spectrum": [] (omega = 1 lost too)."""
    rc0, js0, _ = run("--order", "3", "--omega", "1", "--format", "json")
    alone = [e for e in json.loads(js0)[0]["spectrum"]]
    for fmt in ("json", "text"):
        rc, out, err = run("--order", "3", "--omega", "1,1e200", "--format", fmt)
        where = f"{fmt}: exit {rc}, {err.strip()!r}"
        check(rc == 1 and "1e+200" in err and "|omega*| <= 1.8" in err, where)
        check("nan" not in out.lower(), where + ": nan printed")
        if fmt == "json":
            point = json.loads(out, parse_constant=reject_constant)[0]
            spec = point.get("spectrum", [])
            check([e["omega"] for e in spec] == [1] * 3 + [1e200] * 3, where + f": {spec}")
            check(spec[:3] == alone, where + ": omega = 1 differs from the run of it alone")
            check(all(v is None for e in spec[3:] for k, v in e.items()
                      if k not in ("omega", "N")), where + f": {spec[3:]}")
            check(any("1e+200" in n for n in point.get("notes", [])), where + ": no note")
            best = point.get("spectrum_best", [])
            check(len(best) == 2 and all(isinstance(v, float) for k, v in best[0].items()
                                         if k not in ("omega", "N")) and
                  all(v is None for k, v in best[1].items() if k not in ("omega", "N")),
                  where + f": spectrum_best {best}")
        else:
            tail = out.split("Frequency-resolved", 1)[-1].splitlines()
            rows = [l.split() for l in tail if l.strip().startswith(("1 ", "1e+200"))]
            check(len(rows) == 2 and rows[1][1:] == ["-"] * 9 and "-" not in rows[0][1:],
                  where + f": rows {rows}")
    finish()


def _csv_rows(text):
    """The CSV's header and rows (lists of fields)."""
    import csv
    import io
    rows = list(csv.reader(io.StringIO(text)))
    return (rows[0], rows[1:]) if rows else ([], [])


def case_converge_csv():
    """--format csv --omega: one row per (point, ω), tidy: the params, then spectrum_best.* in
    the JSON's key order (the library's field table), note, error.status, error.message.
    Against the JSON of the same call, field by field: the same numbers (both %.17g, so
    exactly equal), an empty field exactly where the JSON has null (the refused 1e200), the
    frequency's note the JSON's note, a failed point (γ* = 0, α = 0.5: no steady state) one
    row with its error and no spectrum fields."""
    args = ["--order", "4", "--omega", "0,3,1e200", "--alpha", "0.3,1", "--gamma-star", "0,1"]
    rc, out, err = run("--format", "csv", *args)
    rcj, js, _ = run("--format", "json", *args)
    check(rc == 1 and rcj == 1, f"exit {rc} (json {rcj}): {err.strip()[:300]}")
    data = json.loads(js, parse_constant=reject_constant)
    header, rows = _csv_rows(out)
    pkeys = ["params." + k for k in data[0]["params"]]
    want = pkeys + ["spectrum_best." + k for k in BEST_ORDER] + ["note", "error.status",
                                                                 "error.message"]
    check(header == want, f"header {header}")
    expect = []  # (point, its spectrum_best entry or None for a failed point)
    for point in data:
        expect += [(point, b) for b in point["spectrum_best"]] if "error" not in point \
            else [(point, None)]
    check(len(rows) == len(expect) == 3 * 3 + 1, f"{len(rows)} rows, {len(expect)} expected")
    failed = 0
    for row, (point, b) in zip(rows, expect):
        f = dict(zip(header, row))
        where = f"row {row}"
        for k, v in point["params"].items():
            check(f["params." + k] == str(v) if isinstance(v, str) else float(f["params." + k]) == v,
                  where + f": params.{k}")
        if b is None:
            failed += 1
            check(int(f["error.status"]) == point["error"]["status"] and
                  f["error.message"] == point["error"]["message"] and
                  all(f["spectrum_best." + k] == "" for k in BEST_ORDER), where)
            continue
        for k in BEST_ORDER:
            v, c = b[k], f["spectrum_best." + k]
            check((c == "") == (v is None), where + f": {k} {c!r} vs {v!r}")
            if v is not None and c != "":
                check((int(c) if k == "N" else float(c)) == v, where + f": {k} {c} vs {v}")
        refused = b["eps0"] is None
        check((f["note"] != "") == refused and (not refused or f["note"] in point["notes"]),
              where + f": note {f['note']!r}")
        check(f["error.status"] == "" and f["error.message"] == "", where)
    check(failed == 1, f"{failed} failed-point rows")
    finish()


def _num(text):
    """A number as the tool reads it (strtod: also hexadecimal floats)."""
    try:
        return float(text)
    except ValueError:
        return float.fromhex(text)


def _random_double(rng):
    """A double drawn with every exponent equally likely (random 64-bit patterns), as text."""
    import struct
    x = struct.unpack("<d", struct.pack("<Q", rng.getrandbits(64)))[0]
    return repr(x)


def case_omega_fuzz():
    """Seeded --omega lists with values across the full double range (subnormals to
    1.8e308, both signs, nan, inf, and some text), in JSON and text, one point and a sweep.
    Judgement: exit 0 => every frequency given is in the output with finite numbers; exit 2
    => one line naming --omega, nothing computed; exit 1 => a message naming the frequency
    and a non-empty valid range |omega*| <= X, and no number printed for it (null in JSON,
    '-' in text; the valid frequencies kept; at 1e161 the
    spectrum was subnormal with eps0 = 1 exactly, at 1e200 JSON printed "spectrum": [] with
    exit 0)."""
    import random
    import re
    rng = random.Random(20261222)
    tally = {0: 0, 1: 0, 2: 0}
    runs = 0
    for case in range(60):
        vals = []
        for _ in range(rng.randint(1, 4)):
            u = rng.random()
            if u < 0.5:
                vals.append(_random_double(rng).lstrip("-") if rng.random() < 0.8
                            else _random_double(rng))
            elif u < 0.8:
                vals.append("%.3g" % 10 ** rng.uniform(-6, 308))
            else:
                vals.append(rng.choice(["0", "1e-320", "1e145", "1.8e146", "1e154", "1e161",
                                        "1e200", "1.7976931348623157e308", "-0", "nan", "inf",
                                        "1e309", "0x1p3", "1,", "abc"]))
        arg = ",".join(vals)
        fmt = "text" if case % 3 == 0 else "csv" if case % 4 == 1 else "json"
        args = ["--order", "3", "--omega", arg, "--format", fmt]
        if fmt == "json" and case % 5 == 0:
            args += ["--alpha", "0.3,0.9"]
        rc, out, err = run(*args)
        runs += 1
        tally[rc] = tally.get(rc, 0) + 1
        where = f"--omega {arg!r} ({fmt}): exit {rc}, {err.strip()[:300]!r}"
        check(rc in (0, 1, 2), where)
        check(not re.search(r"(?i)\bnan\b|\binf", out), where + " prints nan/inf: " + out[:200])
        if rc == 2:
            check(out == "" and "--omega" in err and len(err.strip().splitlines()) == 1, where)
            continue
        if rc == 1:
            m = re.search(r"\|omega\*\| <= ([0-9.e+-]+)", err)
            check(m is not None and float(m.group(1)) > 0, where)
            if m:
                bound = float(m.group(1))
                bad = [_num(v) for v in vals if abs(_num(v)) > bound]
                check(bad, where + ": no frequency beyond the bound")
        if fmt == "csv" and rc in (0, 1):
            header, rows = _csv_rows(out)
            keys = [k for k in header if k.startswith("spectrum_best.") and
                    k not in ("spectrum_best.omega", "spectrum_best.N")]
            for row in rows:
                f = dict(zip(header, row))
                w = _num(f["spectrum_best.omega"])
                if rc == 1 and abs(w) > bound:  # refused: every number missing (empty)
                    check(all(f[k] == "" for k in keys), where + f": {row}")
                    continue
                check(all(f[k] != "" and math.isfinite(float(f[k])) for k in keys),
                      where + f": {row}")
            if rc == 0:
                got = sorted({_num(dict(zip(header, r))["spectrum_best.omega"]) for r in rows})
                check(got == sorted({_num(v) for v in vals}), where + f": {got}")
        if fmt == "json":
            data = json.loads(out, parse_constant=reject_constant)
            for point in data:
                for e in point.get("spectrum", []):
                    if rc == 1 and abs(e["omega"]) > bound:
                        # a refused frequency: its row says so, every number missing (null)
                        check(all(v is None for k, v in e.items() if k not in ("omega", "N")),
                              where + f": {e} printed for a refused frequency")
                        continue
                    check(all(isinstance(v, (int, float)) and math.isfinite(v)
                              for v in e.values()), where + f": {e}")
                    # no silent loss of precision: real parts are normal doubles (2^-970 and
                    # up, so that every term that matters at the roundoff is one)
                    check(abs(e["D_re"]) >= 2.0 ** -970 and abs(e["lambda_re"]) >= 2.0 ** -970,
                          where + f": real parts {e['D_re']}, {e['lambda_re']} at {e['omega']}")
                if rc == 0:
                    got = sorted({e["omega"] for e in point["spectrum"]})
                    check(got == sorted({_num(v) for v in vals}), where + f": {got}")
    print(f"omega fuzz: {runs} runs: exit 0: {tally[0]}, exit 1: {tally[1]}, exit 2: {tally[2]}")
    finish()


if __name__ == "__main__":
    main(globals())
