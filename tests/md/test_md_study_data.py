"""The committed molecular-dynamics study (docs/data/md/*.csv) against its own invariants, and
the study tool's analysis parts run on it: the tables and figures of docs/md.md must still be
reproducible from the committed rows by `tools/sonine-md-study.py --part tables|figure`.  No
LAMMPS run here; the runs themselves are opt-in (hours)."""
import csv
import math
import os
import shutil
import subprocess
import sys

import pytest

SRC = os.environ.get("SONINE_SOURCE_DIR") or os.path.join(os.path.dirname(__file__), "..", "..")
DATA = os.path.join(SRC, "docs", "data", "md")
TOOL = os.path.join(SRC, "tools", "sonine-md-study.py")


def rows(name):
    with open(os.path.join(DATA, name)) as fh:
        return list(csv.DictReader(fh))


def test_perf_rows_compare_like_for_like():
    # the bare run replays sonine-md's own input, so both must execute exactly the same
    # atom-steps (integers from the two logs' "Loop time" lines: equality, no tolerance); a
    # row where they differ measured two different runs and its ratio means nothing
    rs = rows("perf.csv")
    assert {(r["np"], r["phi"]) for r in rs} == {("1", "0.1"), ("1", "0.45"), ("2", "0.1"),
                                                  ("2", "0.45")}
    for r in rs:
        assert int(r["atom_steps"]) == int(r["bare_atom_steps"]) > 0, r
        # the ratio is the two wall times' (a transcription check of the row, rounding only)
        assert float(r["ratio_wall"]) == pytest.approx(
            float(r["md_wall_s"]) / float(r["bare_wall_s"]), rel=1e-3)
    # both orders were measured for each case (the interleaving that puts a load drift on both)
    for case in {(r["np"], r["phi"]) for r in rs}:
        assert {r["order"] for r in rs if (r["np"], r["phi"]) == case} == {"md,bare", "bare,md"}


@pytest.mark.parametrize("name", ["study_seeds.csv", "limits.csv", "controls.csv", "seeds.csv"])
def test_every_committed_run_passed_the_trust_checks(name):
    # a row is appended only after sonine.md.md returned, i.e. after every trust check passed;
    # a hand-edited or truncated row shows here as a status other than ok or a non-finite
    # estimate with a finite error
    for r in rows(name):
        assert r["status"] == "ok", r["status"]
        for k in ("T_star", "Z", "D_star"):
            v, e = float(r[k]), float(r[k + "_err"])
            assert math.isfinite(v) and math.isfinite(e) and e >= 0, (k, r)


def test_the_analysis_parts_reproduce_the_tables_and_figures(tmp_path):
    # the tool's figure part writes to <out>/../../figures, so the data go two levels down
    out = tmp_path / "docs" / "data" / "md"
    shutil.copytree(DATA, out)
    (tmp_path / "docs" / "figures").mkdir()
    env = dict(os.environ, SONINE_MD_CODE="test")
    t = subprocess.run([sys.executable, TOOL, "--part", "tables", "--out", str(out)], env=env,
                       capture_output=True, text=True, timeout=300)
    assert t.returncode == 0, t.stderr
    for head in ("Seed-pooled, t_c → 0", "| np | φ | reps | atom-steps", "χ²/dof"):
        assert head in t.stdout, head
    assert "differ!" not in t.stdout
    f = subprocess.run([sys.executable, TOOL, "--part", "figure", "--out", str(out)], env=env,
                       capture_output=True, text=True, timeout=300)
    assert f.returncode == 0, f.stderr
    for png in ("md_zt45.png", "md_spectra.png", "md_study.png", "md_limits.png"):
        assert (tmp_path / "docs" / "figures" / png).stat().st_size > 10000, png
