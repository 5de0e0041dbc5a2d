"""Checks of the sonine-dsmc command line: python3 check_dsmc.py BINARY CASE."""
import csv
import io
import json
import math
import subprocess
import sys

TINY = ["--grains", "500", "--intruders", "300", "--time", "8", "--warmup", "1", "--seed", "3"]
KEYS = ["T_star", "c", "T0_over_T", "c0", "D_star", "D_star_gk", "lambda_star",
        "lambda_star_2E", "linearity", "eps", "eps0", "coll_freq", "coll_freq0"]


def run(binary, args):
    return subprocess.run([binary] + args, capture_output=True, text=True, timeout=100)


def usage_errors(binary):
    bad = [["--alpha", "1.5"], ["--grains", "1"], ["--grains", "ten"], ["--time", "-1"],
           ["--dt", "2"], ["--bath", "euler"], ["--splitting", "x"], ["--format", "xml"],
           ["--field", "nan"], ["--alpha", "0.5,0.6"], ["--nonsense"], ["--time"],
           ["--d", "2"], ["stray"]]
    for args in bad:
        p = run(binary, args)
        assert p.returncode == 2, (args, p.returncode, p.stderr)
        assert p.stdout == "", (args, p.stdout)
        assert p.stderr.startswith("sonine-dsmc: ") and p.stderr.count("\n") == 1, (args, p.stderr)
    p = run(binary, ["--help"])
    assert p.returncode == 0 and "--grains" in p.stdout and "--bath" in p.stdout


def json_keys(binary):
    p = run(binary, TINY + ["--format", "json"])
    assert p.returncode == 0, p.stderr
    rows = json.loads(p.stdout)
    assert len(rows) == 1
    r = rows[0]
    for k in KEYS:
        assert set(r[k]) == {"value", "stderr"}, (k, r[k])
    for k in ["T_star", "c", "T0_over_T", "D_star", "lambda_star", "eps", "eps0"]:
        assert isinstance(r[k]["value"], float) and math.isfinite(r[k]["value"]), k
        assert r[k]["stderr"] > 0, k
    for k in ["collisions", "wall_s", "raises", "raises0"]:
        assert k in r["perf"], k
    assert r["perf"]["collisions"] > 0
    assert r["interrupted"] == 0
    assert 0.85 < r["T_star"]["value"] < 0.97


def csv_json_agree(binary):
    pj = run(binary, TINY + ["--format", "json"])
    pc = run(binary, TINY + ["--format", "csv"])
    assert pj.returncode == 0 and pc.returncode == 0
    j = json.loads(pj.stdout)[0]
    rows = list(csv.DictReader(io.StringIO(pc.stdout)))
    assert len(rows) == 1
    c = rows[0]
    for k in KEYS:
        for f in ("value", "stderr"):
            a, b = float(c[k + "." + f]), j[k][f]
            assert a == b, (k, f, a, b)  # same seed: bit-identical runs


if __name__ == "__main__":
    globals()[sys.argv[2]](sys.argv[1])
