#!/usr/bin/env python3
"""The molecular-dynamics study of docs/md.md (opt-in; hours on two cores).

  nice -n 19 python3 tools/sonine-md-study.py --part PART [--out docs/data/md]
                                              [--only S1,S2] [--only-seed SEED]

zt        Z(t), the collision rate and T*(t) from the start at phi = 0.45, alpha = 1 (bath),
          N = 2000 and 8000 from the random start, N = 2000 from the fcc lattice
          (zt45.csv: one row per mean free time and run).
controls  the bath-free elastic hard-sphere fluid (gamma* = gamma0* = 0, NVE at T_b) at
          phi = 0.1, 0.3, 0.45: t_c/t_mf = 0.04, 0.02, 0.01 at N = 2000, and N = 8000 at 0.02
          and 0.04 for the system size (controls.csv); with the bath at alpha = 1 the
          Einstein relation eps = 1 is checked by the study's alpha = 1 rows.
limits    phi = 0.3, 0.45 x alpha = 1, 0.5: t_c/t_mf = 0.02, 0.01 at E* = 0.05 with the
          study's seeds 301-304 (--only-seed one of them, or a further seed; the study's rows
          are t_c = 0.04) and E* = 0.025 at t_c = 0.04 (seed 312), and N = 8000 at
          phi = 0.45, alpha = 0.5 (limits.csv): the t_c -> 0, E* -> 0 and size checks.
study     phi = 0.1, 0.3, 0.45 x alpha = 1, 0.9, 0.5, mechanically equal intruders, seeds
          301-304 (--only-seed one of them), and the tracers m0/m = 0.5 and 2 at phi = 0.45
          (study_seeds.csv); the equal-intruder runs include the response phase, whose
          C(t), R(t) and D*(omega), lambda*(omega), eps0(omega) go to spectra.csv (one row
          per run and frequency).
seeds     eight seeds of a short run at phi = 0.1 and 0.45 (seeds.csv; the chi^2 of the
          seed scatter against the reported errors).
perf      atom-steps per second of sonine-md against a bare LAMMPS run of the same input,
          serial and mpirun -np 2 (perf.csv).
figure    docs/figures/md_*.png from the CSV files.
tables    the Markdown tables of docs/md.md from the CSV files.

Each part appends one CSV row per finished run to its CSV file (named above) and skips runs
already there, so an interrupted part resumes where it stopped; a run that fails a trust check
is appended to <file>.failed with its message.  --only restricts a part to the runs whose key
(tag|phi|alpha|mass_ratio|gamma_star|grains|intruders|contact_time|steps_per_contact|field|
seed|start|np, numbers as floats) contains each comma-separated substring.  Run it with nice
on a shared machine; one LAMMPS process at a time.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

import sonine
import sonine.md as md

EST = ("T_star", "c", "T0_over_T", "c0", "Z", "coll_freq", "coll_freq0", "D_star",
       "D_star_gk", "D_star_short", "lambda_star", "lambda_star_2E", "linearity", "eps", "eps0",
       "T_star_field")
# the commit of the code that made a row (a run under git, or SONINE_MD_CODE)
CODE = os.environ.get("SONINE_MD_CODE") or subprocess.run(
    ["git", "-C", os.path.dirname(os.path.abspath(__file__)), "rev-parse", "--short", "HEAD"],
    capture_output=True, text=True).stdout.strip()
KEY = ("tag", "phi", "alpha", "mass_ratio", "gamma_star", "grains", "intruders",
       "contact_time", "steps_per_contact", "field", "seed", "start", "np")


def load(path):
    if not os.path.exists(path):
        return []
    with open(path) as fh:
        return list(csv.DictReader(fh))


def append(path, row):
    new = not os.path.exists(path)
    with open(path, "a", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(row))
        if new:
            w.writeheader()
        w.writerow(row)


def _key(tag, kw):
    d = dict(tag=tag, phi=kw.get("phi", 0.1), alpha=kw.get("alpha", 0.5),
             mass_ratio=kw.get("mass_ratio", 0.5),
             gamma_star="" if kw.get("gamma_star") is None else kw["gamma_star"],
             grains=kw.get("grains", md.OPTIONS["grains"]),
             intruders="" if kw.get("intruders") is None else kw["intruders"],
             contact_time=kw.get("contact_time", md.OPTIONS["contact_time"]),
             steps_per_contact=kw.get("steps_per_contact", md.OPTIONS["steps_per_contact"]),
             field=kw.get("field", md.OPTIONS["field"]), seed=kw.get("seed", 1),
             start=kw.get("start", "random"), np=kw.get("np", 1))
    return d


def _keystr(d):
    return "|".join("%s" % (float(d[k]) if _isnum(d[k]) else d[k]) for k in KEY)


def _isnum(x):
    try:
        float(x)
        return x != ""
    except (TypeError, ValueError):
        return False


def theory(**p):
    """The converged Enskog theory at the point (order 10, reference P = 11)."""
    r = sonine.converge(order=10, ref_order=11, **p)
    st, o = r["state"], r["orders"]
    return dict(th_T_star=float(st["T_star"]), th_c=float(st["c"]),
                th_T0_over_T=float(st["T0_over_T"]), th_c0=float(st["c0"]),
                th_D_star=float(o["D_star"][-1]), th_lambda_star=float(o["lambda_star"][-1]),
                th_eps0=float(o["eps0"][-1]), th_eps=float(o["eps"][-1]))


PHYS = ("phi", "alpha", "alpha0", "mass_ratio", "size_ratio", "Tb_star", "gamma_star",
        "gamma0_star")


def run_point(path, tag, args, extra=None, **kw):
    """One run of sonine.md.md, appended to path as a row unless its key is there."""
    key = _key(tag, kw)
    ks = _keystr(key)
    if args.only and not all(sub in ks for sub in args.only.split(",")):
        return None
    if ks in {_keystr(r) for r in load(path)}:
        print("skip", ks, flush=True)
        return None
    print("run ", ks, time.strftime("%H:%M:%S"), flush=True)
    t0 = time.time()
    try:
        r = md.md(**kw)
    except (sonine.NumericalError, sonine.ParameterError) as e:
        print("FAILED", ks, e, flush=True)
        row = dict(key)
        row.update(status="failed: %s" % e)
        append(path + ".failed", row)
        return None
    row = dict(key)
    row["status"] = "ok"
    for k in EST:
        e = r[k]
        row[k], row[k + "_err"] = (e.value, e.stderr) if e.n else ("", "")
    ru = r["run"]
    for k in ("time", "field_time", "warmup", "msd_window", "dt", "Z_enskog", "box",
              "particles"):
        row["run_" + k] = ru[k]
    row["warmup_msd"] = r["warmup"]["msd"]
    for k, v in r["warmup"]["z"].items():
        row["warmup_z_" + k] = v
    row["steady_z"] = r.get("steady_z", "")
    phys = {k: kw[k] for k in PHYS if k in kw}
    row.update(theory(**phys))
    row.update(code=CODE, wall_s=round(time.time() - t0, 1), lammps_s=r["perf"]["lammps_s"],
               atom_steps=r["perf"]["atom_steps"],
               atom_steps_per_s=r["perf"]["atom_steps_per_s"], load=os.getloadavg()[0])
    if extra:
        row.update(extra(r))
    append(path, row)
    print("done %s T*=%.5f Z=%.4g D*=%.4g(%.0e) lam*=%s eps0=%s [%.0f s, load %.1f]" % (
        ks, r["T_star"].value, r["Z"].value, r["D_star"].value, r["D_star"].stderr,
        "%.4g" % r["lambda_star"].value if r["lambda_star"].n else "-",
        "%.4g(%.0e)" % (r["eps0"].value, r["eps0"].stderr) if r["eps0"].n else "-",
        row["wall_s"], row["load"]), flush=True)
    return r


# ------------------------------------------------------------------------------------------
# Parts
# ------------------------------------------------------------------------------------------

def part_zt(out, args):
    """Z(t), nu(t)/nu_E, T*(t), MSD(t) from the start (the warm-up series of the runs)."""
    path = os.path.join(out, "zt45.csv")
    done = {(r["start"], r["grains"]) for r in load(path)}
    for start, N, wmax in (("random", 2000, 150), ("random", 8000, 150), ("lattice", 2000, 150)):
        if (start, str(N)) in done:
            print("skip zt", start, N)
            continue
        wd = os.path.join(args.scratch, "zt_%s_%d" % (start, N))
        t0 = time.time()
        try:
            r = md.md(phi=0.45, alpha=1.0, mass_ratio=1.0, grains=N, time=10, field=0,
                      seed=5, start=start, warmup=wmax, workdir=wd)
            s = r["warmup"]["series"]
            status = "plateau reached"
        except sonine.NumericalError as e:
            status = str(e)
            s = _warm_series(wd, N, start)
        for i in range(len(s["t"])):
            append(path, dict(start=start, grains=N, t=s["t"][i], Z=s["Z"][i],
                              coll_freq=s["coll_freq"][i], T_star=s["T_star"][i],
                              msd=s["msd"][i], status=status,
                              wall_s=round(time.time() - t0, 1)))
        print("zt", start, N, status, flush=True)


def _warm_series(wd, N, start):
    """The warm-up series of a run that ended in the plateau test (from its workdir)."""
    from sonine.md import _analysis as A, _run as R
    m, o, pl = R.prepare(dict(phi=0.45, alpha=1.0, mass_ratio=1.0),
                         dict(grains=N, time=10, field=0, start=start, warmup=150))
    ph = A.Phase(A.read_samples(os.path.join(wd, "samples_warm.txt"), A.NBASE + 1), m, pl)
    tm = ph.step * pl["dt"] / pl["t_mf"]
    nb = max(1, int(round(1.0 / pl["h"])))
    n = (len(ph) // nb) * nb
    b = lambda s: list(s[:n].reshape(-1, nb).mean(axis=1))  # noqa: E731
    return dict(t=b(tm), Z=b(ph.Z_series()), coll_freq=b(ph.coll_series()),
                T_star=b(ph.T_series()), msd=b(ph.extra[:, 0]))


CONTROL_TIME = {0.1: (200, 32), 0.3: (300, 64), 0.45: (400, 128)}


def _msd_extra(r):
    s = r["series"]
    return dict(msd_series=json.dumps(dict(t=s.get("msd_t"), msd=s.get("msd"),
                                           err=s.get("msd_err"), k=s.get("msd_reduce"))))


def part_controls(out, args):
    path = os.path.join(out, "controls.csv")
    runs = [(phi, 2000, tc) for tc in (0.04, 0.02) for phi in (0.1, 0.3, 0.45)]
    runs += [(phi, 2000, 0.01) for phi in (0.1, 0.3, 0.45)]
    runs += [(phi, 8000, tc) for tc in (0.04, 0.02) for phi in (0.1, 0.3, 0.45)]
    for phi, N, tc in runs:
        T, W = CONTROL_TIME[phi]
        run_point(path, "nve", args, extra=_msd_extra, phi=phi, alpha=1.0, mass_ratio=1.0,
                  gamma_star=0.0, gamma0_star=0.0, field=0.0, grains=N, contact_time=tc,
                  time=T, msd_window=W, seed=201 if N == 2000 else 202)


# Study runs: the field-free phase long enough for the MSD window the density needs
# (docs/md.md: flat beyond 64 t_mf at phi = 0.45), a weak field with a warm-up of the
# structural relaxation, and the response phase for the spectra.
STUDY_RUN = {0.1: dict(time=150, msd_window=32, field_time=150, field_warmup=10),
             0.3: dict(time=200, msd_window=64, field_time=200, field_warmup=20),
             0.45: dict(time=300, msd_window=128, field_time=300, field_warmup=30)}
# the weak field of each density (linear response holds to E* ~ 0.2 at phi = 0.1, not at
# phi = 0.45, docs/md.md)
STUDY_FIELD = {0.1: 0.1, 0.3: 0.05, 0.45: 0.05}
SPECTRUM = dict(spectrum=True, spectrum_time=200, spectrum_window=8.0)
SEEDS = (301, 302, 303, 304)


def _spectra_extra(path):
    """Rows of spectra.csv (one per frequency) for a run with a spectrum, and the MSD
    series for the study row."""
    def f(r):
        if "spectrum" in r:
            p = r["params"]
            for sp in r["spectrum"]:
                row = dict(phi=p["phi"], alpha=p["alpha"], mass_ratio=p["mass_ratio"],
                           seed=r["run"]["seed"], grains=r["run"]["grains"],
                           contact_time=r["run"]["contact_time"], T_star=r["T_star"].value,
                           T0_over_T=r["T0_over_T"].value, nu=r["spectrum_run"]["nu"],
                           R0_check=r["spectrum_run"]["R0_check"])
                row.update(sp)
                append(path, row)
        return _msd_extra(r)
    return f


def part_study(out, args):
    path = os.path.join(out, "study_seeds.csv")
    spath = os.path.join(out, "spectra.csv")
    for seed in SEEDS if args.only_seed is None else (args.only_seed,):
        for phi in (0.45, 0.1, 0.3):
            for alpha in (1.0, 0.5, 0.9):
                run_point(path, "equal", args, extra=_spectra_extra(spath), phi=phi,
                          alpha=alpha, mass_ratio=1.0, field=STUDY_FIELD[phi], seed=seed,
                          **STUDY_RUN[phi], **SPECTRUM)
        for m0 in (2.0, 0.5):
            run_point(path, "tracer", args, extra=_msd_extra, phi=0.45, alpha=0.5,
                      mass_ratio=m0, intruders=100, field=0.1, seed=seed, **STUDY_RUN[0.45])


def part_limits(out, args):
    """t_c -> 0 and E* -> 0 at phi = 0.3, 0.45, alpha = 1 and 0.5: the contact times with
    the study's seeds 301-304 (--only-seed one of them; the t_c = 0.04 rows are the study's),
    the weak field with seed 312."""
    path = os.path.join(out, "limits.csv")
    seeds = SEEDS if args.only_seed is None else (args.only_seed,)
    for phi in (0.45, 0.3):
        for alpha in (1.0, 0.5):
            for tc in (0.02, 0.01):
                for seed in seeds:
                    run_point(path, "tc", args, extra=_msd_extra, phi=phi, alpha=alpha,
                              mass_ratio=1.0, field=0.05, contact_time=tc, seed=seed,
                              **STUDY_RUN[phi])
            run_point(path, "field", args, extra=_msd_extra, phi=phi, alpha=alpha,
                      mass_ratio=1.0, field=0.025, seed=312,
                      **dict(STUDY_RUN[phi], field_time=2 * STUDY_RUN[phi]["field_time"]))
    # the system size at the claim's point
    run_point(path, "size", args, extra=_msd_extra, phi=0.45, alpha=0.5, mass_ratio=1.0,
              field=0.05, grains=8000, seed=313, **STUDY_RUN[0.45])


def part_seeds(out, args):
    """Eight seeds of one short run at phi = 0.1 and at 0.45 (the chi^2 of docs/md.md)."""
    path = os.path.join(out, "seeds.csv")
    for phi, kw in ((0.1, dict(time=40, field_time=40, field=0.2, msd_window=8)),
                    (0.45, dict(time=100, field_time=100, field=0.1, msd_window=32,
                                field_warmup=20))):
        for seed in range(401, 409):
            run_point(path, "seed", args, phi=phi, alpha=0.5, mass_ratio=1.0, grains=1000,
                      seed=seed, **kw)


def part_perf(out, args):
    """sonine-md against a bare LAMMPS run of the same input in the same benchmark.

    The bare run replays the run's own in.md (every command sonine-md sent, the automatic
    warm-up's chunks included) with the same lmp, so both execute the same atom-steps; the
    rows check that (atom_steps of both).  Three repetitions of each case, serial and
    mpirun -np 2, at phi = 0.1 and 0.45; within a repetition the two runs are interleaved
    and their order alternates (sonine-md first in even repetitions, the bare run first in
    odd ones), so a drift of the machine's load falls on both.  The ratio is wall time over
    wall time; the medians are in docs/md.md.  The runs are short (20 + 20 t_mf after the
    automatic warm-up, N = 4000), so they are not resumed: an interrupted part starts again.
    """
    import shutil
    from sonine.md._lammps import lammps_command, loop_times
    path = os.path.join(out, "perf.csv")
    done = {(r["rep"], r["np"], r["phi"]) for r in load(path)}
    for rep in range(3):
        for nproc in (1, 2):
            for phi in (0.1, 0.45):
                if (str(rep), str(nproc), str(phi)) in done:
                    print("skip perf", rep, nproc, phi, flush=True)
                    continue
                wd = os.path.join(args.scratch, "perf_%g_%d_%d" % (phi, nproc, rep))
                shutil.rmtree(wd, ignore_errors=True)
                os.makedirs(wd)
                kw = dict(phi=phi, alpha=0.5, mass_ratio=1.0, grains=4000, time=20,
                          field=0.1, field_time=20, np=nproc, seed=51)
                load0 = os.getloadavg()[0]

                def run_md():
                    t = time.time()
                    r = md.md(workdir=os.path.join(wd, "md"), **kw)
                    return time.time() - t, r

                def run_bare(src):
                    bd = os.path.join(wd, "bare")
                    shutil.rmtree(bd, ignore_errors=True)
                    shutil.copytree(src, bd, ignore=shutil.ignore_patterns(
                        "log.lammps", "sync.txt", "samples_*", "*.bin", "lmp.out"))
                    cmd = lammps_command("lmp", "mpirun", nproc)[:-5]
                    t = time.time()
                    subprocess.run(cmd + ["-in", "in.md", "-log", "bare.log", "-screen",
                                          "none", "-nocite"], cwd=bd, check=True,
                                   env=dict(os.environ, OMP_NUM_THREADS="1"))
                    tb = time.time() - t
                    with open(os.path.join(bd, "bare.log")) as fh:
                        lt = loop_times(fh.read())
                    return tb, sum(x[0] for x in lt), sum(x[2] * x[3] for x in lt)

                # the input an even repetition ran, kept for the next, bare-first one (same
                # options and seed, so the same in.md)
                saved = os.path.join(args.scratch, "perf_input_%g_%d" % (phi, nproc))
                if rep % 2 == 0:
                    t_md, r = run_md()
                    t_bare, bare_loop, bare_as = run_bare(os.path.join(wd, "md"))
                    shutil.copytree(os.path.join(wd, "md"), saved, dirs_exist_ok=True)
                else:
                    if not os.path.exists(os.path.join(saved, "in.md")):   # resumed here
                        run_md()
                        shutil.copytree(os.path.join(wd, "md"), saved, dirs_exist_ok=True)
                    t_bare, bare_loop, bare_as = run_bare(saved)
                    t_md, r = run_md()
                pf = r["perf"]
                append(path, dict(rep=rep, np=nproc, phi=phi, grains=4000,
                                  order="md,bare" if rep % 2 == 0 else "bare,md",
                                  warmup=r["run"]["warmup"],
                                  atom_steps=pf["atom_steps"], bare_atom_steps=bare_as,
                                  md_wall_s=round(t_md, 3), md_lammps_s=pf["lammps_s"],
                                  md_atom_steps_per_s=pf["atom_steps"] / t_md,
                                  bare_wall_s=round(t_bare, 3), bare_lammps_s=bare_loop,
                                  bare_atom_steps_per_s=bare_as / t_bare,
                                  ratio_wall=t_md / t_bare, code=CODE, load_before=load0,
                                  load_after=os.getloadavg()[0]))
                shutil.rmtree(wd, ignore_errors=True)
                print("perf rep %d np %d phi %g: sonine-md %.2f s, bare %.2f s, ratio %.3f "
                      "(atom-steps %d / %d)" % (rep, nproc, phi, t_md, t_bare, t_md / t_bare,
                                                pf["atom_steps"], bare_as), flush=True)


def perf_table(out):
    """Medians of perf.csv: sonine-md over the bare LAMMPS run of the same input."""
    rows = load(os.path.join(out, "perf.csv"))
    if not rows:
        return
    print("| np | φ | reps | atom-steps | sonine-md (s) | bare LAMMPS (s) | ratio (wall) | "
          "sonine-md atom-steps/s | bare atom-steps/s | load |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for nproc in ("1", "2"):
        for phi in ("0.1", "0.45"):
            rs = [r for r in rows if r["np"] == nproc and r["phi"] == phi]
            if not rs:
                continue
            med = lambda k: float(np.median([float(r[k]) for r in rs]))
            same = all(r["atom_steps"] == r["bare_atom_steps"] for r in rs)
            print("| %s | %s | %d | %.3g%s | %.2f | %.2f | %.3f (%.3f–%.3f) | %.3g | %.3g | "
                  "%.1f–%.1f |" % (
                      nproc, phi, len(rs), med("atom_steps"), "" if same else " (differ!)",
                      med("md_wall_s"), med("bare_wall_s"), med("ratio_wall"),
                      min(float(r["ratio_wall"]) for r in rs),
                      max(float(r["ratio_wall"]) for r in rs),
                      med("md_atom_steps_per_s"), med("bare_atom_steps_per_s"),
                      min(float(r["load_before"]) for r in rs),
                      max(float(r["load_after"]) for r in rs)))


# ------------------------------------------------------------------------------------------
# Analysis of the CSV files: tables and figures
# ------------------------------------------------------------------------------------------

def _f(r, k):
    try:
        return float(r[k])
    except (KeyError, TypeError, ValueError):
        return math.nan


def fmt(v, e):
    """value(error) with the error's two leading digits."""
    v, e = float(v), float(e)
    if not math.isfinite(v):
        return "--"
    if not (e > 0 and math.isfinite(e)):
        return "%.5g" % v
    digits = max(0, 1 - int(math.floor(math.log10(e))))
    return "%.*f(%d)" % (digits, v, round(e * 10 ** digits))


def sfmt(v, e):
    """fmt with an explicit sign (+, or the typographic minus of docs/md.md)."""
    t = fmt(v, e)
    return t if t == "--" else ("−" + t[1:] if t.startswith("-") else "+" + t)


def wline(x, y, e):
    """Weighted straight line y = a + b x: (a, err a, b, err b, chi2/dof)."""
    x, y, e = (np.asarray(v, float) for v in (x, y, e))
    w = 1.0 / e ** 2
    A = np.vstack([np.ones(len(x)), x]).T
    cov = np.linalg.inv(A.T @ (A * w[:, None]))
    a = cov @ (A.T @ (w * y))
    res = y - A @ a
    dof = max(1, len(x) - 2)
    return a[0], math.sqrt(cov[0, 0]), a[1], math.sqrt(cov[1, 1]), float((w * res ** 2).sum() / dof)


def pool(vals, errs):
    """Seeds of one point: the mean, its error from the scatter (s/sqrt(n)), the error the
    runs report (sqrt(sum e^2)/n), and chi^2/dof of the scatter against the reported errors."""
    v, e = np.asarray(vals, float), np.asarray(errs, float)
    n = len(v)
    mean = v.mean()
    ext = v.std(ddof=1) / math.sqrt(n) if n > 1 else math.nan
    internal = math.sqrt((e ** 2).sum()) / n
    chi2 = float(((v - mean) ** 2 / e ** 2).sum() / (n - 1)) if n > 1 else math.nan
    return mean, ext, internal, chi2


def speedy(phi):
    """Speedy (1987): D/D_B = (1 - rho/1.09)(1 + rho^2 (0.4 - 0.83 rho^2)), rho = 6 phi/pi,
    D_B = 3/(8 rho sigma^2) sqrt(T/(pi m)), the first Sonine Boltzmann value."""
    rho = 6 * phi / math.pi
    return (1 - rho / 1.09) * (1 + rho ** 2 * (0.4 - 0.83 * rho ** 2))


def controls_table(out):
    """Bath-free fluid: Z against Carnahan-Starling, D (Yeh-Hummer corrected) against
    Speedy, per run and extrapolated t_c -> 0 (straight line through the three t_c)."""
    from sonine.md._mapping import fluid
    rows = [r for r in load(os.path.join(out, "controls.csv")) if r.get("status") == "ok"]
    if not rows:
        return
    print("| φ | N | t_c/t_mf | Z | Z/Z_CS − 1 | ν/ν_E | D\*_L | D\*_∞ (YH) | D∞/D_E1 | "
          "Speedy |")
    print("|---" * 10 + "|")
    ext, size = {}, {}
    for r in sorted(rows, key=lambda r: (_f(r, "phi"), _f(r, "grains"), -_f(r, "contact_time"))):
        phi, T = _f(r, "phi"), _f(r, "T_star")
        m = md.mapping(alpha=1.0, mass_ratio=1.0, gamma_star=0.0, gamma0_star=0.0, phi=phi)
        cs = (1 + phi + phi ** 2 - phi ** 3) / (1 - phi) ** 3
        eta = fluid("enskog_viscosity", 3, phi, m["chi"], T)
        L = _f(r, "run_box")
        # D* = m nu D/T with nu = nu_b sqrt(T): the Yeh-Hummer shift in the same reduction
        nu = m["nu_b"] * math.sqrt(T)
        shift = fluid("yeh_hummer", T, eta, L) * nu / T
        D, De = _f(r, "D_star"), _f(r, "D_star_err")
        Dinf = D + shift
        print("| %g | %s | %s | %s | %s | %s | %s | %s | %s | %.3f |" % (
            phi, r["grains"], r["contact_time"], fmt(_f(r, "Z"), _f(r, "Z_err")),
            fmt(_f(r, "Z") / cs - 1, _f(r, "Z_err") / cs),
            fmt(_f(r, "coll_freq"), _f(r, "coll_freq_err")), fmt(D, De), fmt(Dinf, De),
            fmt(Dinf / 1.5, De / 1.5), speedy(phi) * m["chi"]))
        # the same fluid in a cube of N = 500, the size whose D Speedy's fit represents
        # (Sigurgeirsson and Heyes, "Transport coefficients of hard sphere fluids", Mol. Phys.
        # 2003), by the same Yeh-Hummer law (the shift goes as 1/L)
        D500 = Dinf - shift * (_f(r, "grains") / 500.0) ** (1.0 / 3.0)
        ext.setdefault((phi, r["grains"]), []).append((_f(r, "contact_time"), Dinf / 1.5,
                                                       De / 1.5, _f(r, "Z") / cs - 1,
                                                       _f(r, "Z_err") / cs, D500 / 1.5))
        size.setdefault((phi, _f(r, "contact_time")), {})[int(_f(r, "grains"))] = (
            D, De, shift, Dinf)
    print()
    print("| φ | N | D∞/D_E1 (t_c → 0) | Speedy | MD/Speedy − 1 | Z/Z_CS − 1 (t_c → 0) | "
          "D_500/D_E1 (t_c → 0) | MD_500/Speedy − 1 |")
    print("|---" * 8 + "|")
    for (phi, N), pts in sorted(ext.items()):
        if len(pts) < 2:
            continue
        x = [p[0] for p in pts]
        a, ea, _, _, _ = wline(x, [p[1] for p in pts], [p[2] for p in pts])
        z, ez, _, _, _ = wline(x, [p[3] for p in pts], [p[4] for p in pts])
        d5, ed5, _, _, _ = wline(x, [p[5] for p in pts], [p[2] for p in pts])
        m = md.mapping(alpha=1.0, mass_ratio=1.0, gamma_star=0.0, gamma0_star=0.0, phi=phi)
        sp = speedy(phi) * m["chi"]
        print("| %g | %s | %s | %.3f | %s | %s | %s | %s |" % (
            phi, N, fmt(a, ea), sp, fmt(a / sp - 1, ea / sp), fmt(z, ez), fmt(d5, ed5),
            fmt(d5 / sp - 1, ed5 / sp)))
    pairs = [(k, v) for k, v in sorted(size.items()) if 2000 in v and 8000 in v]
    if pairs:
        print()
        print("The size dependence against the Yeh-Hummer law (the same t_c, N = 2000 and 8000):")
        print()
        print("| φ | t_c/t_mf | D\\*(2000) | D\\*(8000) | measured D(8000) − D(2000) | "
              "Yeh–Hummer | measured / Yeh–Hummer | D\\*_∞ from 2000 | from 8000 |")
        print("|---" * 9 + "|")
        for (phi, tc), v in pairs:
            (d2, e2, s2, i2), (d8, e8, s8, i8) = v[2000], v[8000]
            dd, ed = d8 - d2, math.hypot(e2, e8)
            print("| %g | %g | %s | %s | %s | %+.4f | %s | %s | %s |" % (
                phi, tc, fmt(d2, e2), fmt(d8, e8), sfmt(dd, ed), s2 - s8,
                fmt(dd / (s2 - s8), ed / (s2 - s8)), fmt(i2, e2), fmt(i8, e8)))


STUDY_KEYS = ("T_star", "Z", "coll_freq", "D_star", "lambda_star", "eps0")


def study_table(out):
    rows = [r for r in load(os.path.join(out, "study_seeds.csv")) if r.get("status") == "ok"]
    if not rows:
        return
    pts = {}
    for r in rows:
        pts.setdefault((r["tag"], _f(r, "phi"), _f(r, "alpha"), _f(r, "mass_ratio")), []).append(r)
    print("| run | φ | α | m0/m | seeds | T\*/T\*_E | Z/Z_E | ν/ν_E | T0/T (E) | D\*/D\*_E | "
          "λ\*/λ\*_E | ε0 − 1 | (ε0 − 1)/σ | χ²/dof of ε0 | Enskog ε0 − 1 |")
    print("|---" * 15 + "|")
    for (tag, phi, alpha, m0), rs in sorted(pts.items()):
        cells = [tag, "%g" % phi, "%g" % alpha, "%g" % m0,
                 ",".join(sorted(r["seed"] for r in rs))]

        def pooled(k, ref=None, shift=0.0):
            v = [(_f(r, k) - shift) / (ref(r) if ref else 1.0) for r in rs]
            e = [_f(r, k + "_err") / (ref(r) if ref else 1.0) for r in rs]
            return pool(v, e)
        for k, ref in (("T_star", lambda r: _f(r, "th_T_star")),
                       ("Z", lambda r: _f(r, "run_Z_enskog")), ("coll_freq", None),
                       ("T0_over_T", None),
                       ("D_star", lambda r: _f(r, "th_D_star")),
                       ("lambda_star", lambda r: _f(r, "th_lambda_star"))):
            mean, ext, internal, _ = pooled(k, ref)
            cells.append(fmt(mean, max(ext, internal) if len(rs) > 1 else internal))
        mean, ext, internal, chi2 = pooled("eps0", None, 1.0)
        err = max(ext, internal) if len(rs) > 1 else internal
        cells += [fmt(mean, err), "%.1f" % (mean / err), "%.2f" % chi2,
                  "%.1e" % (np.mean([_f(r, "th_eps0") for r in rs]) - 1)]
        if T0_theory_needed(tag):
            cells[8] += " (%.4f)" % _f(rs[0], "th_T0_over_T")
        print("| " + " | ".join(cells) + " |")


def field_table(out):
    """E* -> 0 from the two fields of each run (the groups at E and 2E): lambda(E) = lambda0
    + b E^2 gives lambda0 = (4 lambda(E) - lambda(2E))/3; eps0 from D/(lambda T0/T) at E, 2E
    and E -> 0, per seed and pooled (mean, error the larger of scatter and reported)."""
    rows = [r for r in load(os.path.join(out, "study_seeds.csv")) if r.get("status") == "ok"]
    if not rows:
        return
    print("| φ | α | seed | E\* | λ\*(E) | λ\*(2E) | λ\*(E → 0) | ε0 − 1 (E) | ε0 − 1 (2E) | "
          "ε0 − 1 (E → 0) |")
    print("|---" * 10 + "|")
    pts = {}
    for r in sorted(rows, key=lambda r: (_f(r, "phi"), _f(r, "alpha"), r["seed"])):
        if r["tag"] != "equal":
            continue
        l1, e1, l2, e2 = (_f(r, k) for k in ("lambda_star", "lambda_star_err",
                                              "lambda_star_2E", "lambda_star_2E_err"))
        l0, e0 = (4 * l1 - l2) / 3, math.hypot(4 * e1, e2) / 3
        vals = _eps_fields(r)
        pts.setdefault((_f(r, "phi"), _f(r, "alpha")), []).append(vals)
        print("| %g | %g | %s | %g | %s | %s | %s | %s | %s | %s |" % (
            _f(r, "phi"), _f(r, "alpha"), r["seed"], _f(r, "field"), fmt(l1, e1), fmt(l2, e2),
            fmt(l0, e0), *(fmt(v, e) for v, e in vals)))
    for (phi, alpha), vs in sorted(pts.items()):
        cells = []
        for j in range(3):
            mean, ext, internal, chi2 = pool([v[j][0] for v in vs], [v[j][1] for v in vs])
            err = max(ext, internal) if len(vs) > 1 else internal
            cells.append("%s (χ²/dof %.2f)" % (fmt(mean, err), chi2))
        print("| %g | %g | pooled (%d) | | | | | %s | %s | %s |" % (phi, alpha, len(vs), *cells))


def T0_theory_needed(tag):
    return tag == "tracer"


def _eps_fields(r):
    """eps0 - 1 of one run at E, at 2E and at E -> 0 (lambda(E) = lambda0 + b E^2 through the
    two disjoint field groups: lambda0 = (4 lambda(E) - lambda(2E))/3), with errors."""
    l1, e1, l2, e2 = (_f(r, k) for k in ("lambda_star", "lambda_star_err",
                                          "lambda_star_2E", "lambda_star_2E_err"))
    l0, e0 = (4 * l1 - l2) / 3, math.hypot(4 * e1, e2) / 3
    D, De, tau = _f(r, "D_star"), _f(r, "D_star_err"), _f(r, "T0_over_T")
    out = []
    for lam, el in ((l1, e1), (l2, e2), (l0, e0)):
        eps = D / (lam * tau)
        out.append((eps - 1, eps * math.hypot(De / D, el / lam)))
    return out


# the quantities of the contact-time table: (label, value of a row, error of a row)
def _limits_quantities():
    def ratio(k, ref):
        return (lambda r: _f(r, k) / _f(r, ref), lambda r: _f(r, k + "_err") / _f(r, ref))

    def epsf(j):
        return (lambda r: _eps_fields(r)[j][0], lambda r: _eps_fields(r)[j][1])
    return (("T\\*/T\\*_E",) + ratio("T_star", "th_T_star"),
            ("Z/Z_E",) + ratio("Z", "run_Z_enskog"),
            ("ν/ν_E", lambda r: _f(r, "coll_freq"), lambda r: _f(r, "coll_freq_err")),
            ("D\\*/D\\*_E",) + ratio("D_star", "th_D_star"),
            ("λ\\*/λ\\*_E (E)",) + ratio("lambda_star", "th_lambda_star"),
            ("ε0 − 1 (E\\* = 0.05)",) + epsf(0),
            ("ε0 − 1 (2E\\* = 0.1)",) + epsf(1),
            ("ε0 − 1 (E → 0)",) + epsf(2))


def _pool_rows(rows, val, err):
    """Seeds of one point: (mean, error = the larger of the scatter s/sqrt(n) and the reported
    one, n, chi^2/dof)."""
    mean, ext, internal, chi2 = pool([val(r) for r in rows], [err(r) for r in rows])
    return mean, (max(ext, internal) if len(rows) > 1 else internal), len(rows), chi2


TCS = (0.04, 0.02, 0.01)


def _tc_rows(out):
    """The contact-time runs with the bath: a function rows_at(phi, alpha, tc) giving the
    study's equal-intruder rows at t_c = 0.04 and the limits rows (tag tc) below it, and
    the limits rows themselves (None where there are none)."""
    st = [r for r in load(os.path.join(out, "study_seeds.csv"))
          if r.get("status") == "ok" and r["tag"] == "equal"]
    li = [r for r in load(os.path.join(out, "limits.csv")) if r.get("status") == "ok"]
    tc_rows = [r for r in li if r["tag"] == "tc"]

    def rows_at(phi, alpha, tc):
        return [r for r in (st if tc == 0.04 else tc_rows) if _f(r, "phi") == phi and
                _f(r, "alpha") == alpha and _f(r, "contact_time") == tc]
    return rows_at, li


def _tc_points(rows_at, phi, alpha, val, err):
    """[(t_c, seed-pooled mean, error, seeds, chi2)] of one quantity at each contact time."""
    return [(tc,) + _pool_rows(rows_at(phi, alpha, tc), val, err) for tc in TCS
            if rows_at(phi, alpha, tc)]


def limits_table(out):
    """t_c -> 0 with the bath: the seed-pooled study rows at t_c = 0.04 with the seed-pooled
    limits rows at 0.02 (and 0.01 when run), a weighted straight line in t_c through them
    (through 0.04 and 0.02 alone: 2 y(0.02) - y(0.04)); the difference alpha = 0.5 - 1 with its
    significance; E* -> 0 from the field rows."""
    rows_at, li = _tc_rows(out)
    if not li:
        return
    print("Per run (t_c = 0.02, 0.01):")
    print()
    print("| φ | α | t_c/t_mf | seed | D\\*/D\\*_E | ε0 − 1 (E) | ε0 − 1 (2E) | ε0 − 1 (E → 0) | "
          "ε0 − 1 (E), same seed at t_c = 0.04 | atom-steps | wall s |")
    print("|---" * 11 + "|")
    for r in sorted((r for r in li if r["tag"] == "tc"),
                    key=lambda r: (_f(r, "phi"), _f(r, "alpha"), _f(r, "contact_time"),
                                   r["seed"])):
        ev = _eps_fields(r)
        same = [q for q in rows_at(_f(r, "phi"), _f(r, "alpha"), 0.04) if q["seed"] == r["seed"]]
        print("| %g | %g | %g | %s | %s | %s | %s | %s | %s | %.3g | %.0f |" % (
            _f(r, "phi"), _f(r, "alpha"), _f(r, "contact_time"), r["seed"],
            fmt(_f(r, "D_star") / _f(r, "th_D_star"), _f(r, "D_star_err") / _f(r, "th_D_star")),
            *(sfmt(v, e) for v, e in ev),
            sfmt(*_eps_fields(same[0])[0]) if same else "--", _f(r, "atom_steps"),
            _f(r, "wall_s")))
    print()
    print("Seed-pooled, t_c → 0 (weighted straight line in t_c):")
    print()
    print("| φ | α | quantity | t_c = 0.04 (seeds) | 0.02 (seeds) | 0.01 (seeds) | "
          "y(0.02) − y(0.04) | t_c → 0 | χ²/dof of the line |")
    print("|---" * 9 + "|")
    ext = {}
    for phi in (0.3, 0.45):
        for alpha in (0.5, 1.0):
            for lab, val, err in _limits_quantities():
                pts = _tc_points(rows_at, phi, alpha, val, err)
                if len(pts) < 2 or all(p[0] != 0.04 for p in pts):
                    continue
                a, ea, b, eb, chi2 = wline([p[0] for p in pts], [p[1] for p in pts],
                                           [p[2] for p in pts])
                ext[(phi, alpha, lab)] = (a, ea, {p[0]: p for p in pts})
                f = sfmt if lab.startswith("ε0") else fmt
                cells = {p[0]: "%s (%d)" % (f(p[1], p[2]), p[3]) for p in pts}
                byt = {p[0]: p for p in pts}
                step = (sfmt(byt[0.02][1] - byt[0.04][1], math.hypot(byt[0.02][2], byt[0.04][2]))
                        if 0.02 in byt else "--")
                print("| %g | %g | %s | %s | %s | %s | %s | %s | %s |" % (
                    phi, alpha, lab, cells.get(0.04, "--"), cells.get(0.02, "--"),
                    cells.get(0.01, "--"), step, f(a, ea),
                    "%.2f" % chi2 if len(pts) > 2 else "--"))
    print()
    print("α = 0.5 − α = 1 (errors combined in quadrature; significance in σ); the last column "
          "assumes no t_c dependence (weighted mean over the contact times of each α):")
    print()
    print("| φ | quantity | t_c = 0.04 | 0.02 | 0.01 | t_c → 0 | t_c-independent |")
    print("|---" * 7 + "|")
    for phi in (0.3, 0.45):
        for lab, _, _ in _limits_quantities():
            if not lab.startswith("ε0") or (phi, 0.5, lab) not in ext or \
                    (phi, 1.0, lab) not in ext:
                continue
            a5, e5, p5 = ext[(phi, 0.5, lab)]
            a1, e1, p1 = ext[(phi, 1.0, lab)]
            cells = []
            for tc in TCS:
                if tc in p5 and tc in p1:
                    d, e = p5[tc][1] - p1[tc][1], math.hypot(p5[tc][2], p1[tc][2])
                    cells.append("%s, %.1fσ" % (sfmt(d, e), d / e))
                else:
                    cells.append("--")
            d, e = a5 - a1, math.hypot(e5, e1)
            cells.append("%s, %.1fσ" % (sfmt(d, e), d / e))
            means = []
            for p in (p5, p1):
                w = np.array([1 / q[2] ** 2 for q in p.values()])
                y = np.array([q[1] for q in p.values()])
                means.append(((w * y).sum() / w.sum(), 1 / math.sqrt(w.sum())))
            d, e = means[0][0] - means[1][0], math.hypot(means[0][1], means[1][1])
            cells.append("%s vs %s: %s, %.1fσ" % (sfmt(*means[0]), sfmt(*means[1]),
                                                  sfmt(d, e), d / e))
            print("| %g | %s | %s |" % (phi, lab, " | ".join(cells)))
    field = [r for r in li if r["tag"] == "field"]
    if field:
        print()
        print("Weak field (t_c = 0.04, the field phase twice as long):")
        print()
        print("| φ | α | seed | E\\* | λ\\*(E\\*) | λ\\*(2E\\*) | ε0 − 1 (E\\*) | ε0 − 1 (2E\\*) | "
              "ε0 − 1 (E → 0) |")
        print("|---" * 9 + "|")
        for r in sorted(field, key=lambda r: (_f(r, "phi"), _f(r, "alpha"), r["seed"])):
            print("| %g | %g | %s | %g | %s | %s | %s | %s | %s |" % (
                _f(r, "phi"), _f(r, "alpha"), r["seed"], _f(r, "field"),
                fmt(_f(r, "lambda_star"), _f(r, "lambda_star_err")),
                fmt(_f(r, "lambda_star_2E"), _f(r, "lambda_star_2E_err")),
                *(sfmt(v, e) for v, e in _eps_fields(r))))


def seeds_table(out):
    rows = [r for r in load(os.path.join(out, "seeds.csv")) if r.get("status") == "ok"]
    if not rows:
        return
    print("| φ | quantity | seeds | mean | scatter s/√n | reported σ/√n | χ²/dof |")
    print("|---" * 7 + "|")
    for phi in sorted({_f(r, "phi") for r in rows}):
        rs = [r for r in rows if _f(r, "phi") == phi]
        for k in ("T_star", "Z", "coll_freq", "D_star", "D_star_gk", "lambda_star", "eps0"):
            mean, ext, internal, chi2 = pool([_f(r, k) for r in rs],
                                             [_f(r, k + "_err") for r in rs])
            print("| %g | %s | %d | %.5g | %.2g | %.2g | %.2f |" % (phi, k, len(rs), mean, ext,
                                                                   internal, chi2))


def part_tables(out, args):
    for f in (controls_table, limits_table, study_table, field_table, seeds_table,
              perf_table):
        f(out)
        print()


def part_figure(out, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    figdir = os.path.join(out, "..", "..", "figures")
    zt = load(os.path.join(out, "zt45.csv"))
    if zt:
        fig, ax = plt.subplots(1, 3, figsize=(14, 3.8))
        cs = (1 + 0.45 + 0.45 ** 2 - 0.45 ** 3) / (1 - 0.45) ** 3
        for (start, N), col in ((("random", "2000"), "C0"), (("random", "8000"), "C1"),
                                (("lattice", "2000"), "C3")):
            rs = [r for r in zt if r["start"] == start and r["grains"] == N]
            if not rs:
                continue
            b5 = lambda k: np.array([_f(r, k) for r in rs][:len(rs) // 5 * 5]).reshape(  # noqa
                -1, 5).mean(axis=1)                 # means over 5 mean free times
            t = b5("t")
            lab = "%s start, N = %s" % (start, N)
            ax[0].plot(t, b5("Z"), color=col, marker=".", label=lab)
            ax[1].plot(t, b5("coll_freq"), color=col, marker=".", label=lab)
            ax[2].plot(t, np.sqrt(np.maximum(b5("msd"), 0)), color=col, label=lab)
        ax[0].axhline(cs, color="k", ls="--", label="Carnahan-Starling")
        ax[1].axhline(1.0, color="k", ls="--", label="Enskog")
        ax[0].set_ylabel("Z = PV/(NT)")
        ax[1].set_ylabel(r"$\nu_{MD}/\nu_E$")
        ax[2].set_ylabel(r"rms displacement since the start ($\sigma$)")
        for a in ax:
            a.set_xlabel(r"$t/t_{mf}$")
        ax[0].legend(fontsize=8)
        ax[0].set_title(r"$\phi = 0.45$, $\alpha = 1$, bath, $t_c = 0.04\,t_{mf}$")
        fig.tight_layout()
        fig.savefig(os.path.join(figdir, "md_zt45.png"), dpi=110)
        print("wrote md_zt45.png")
    sp = load(os.path.join(out, "spectra.csv"))
    if sp:
        _spectra_figure(sp, figdir, plt)
    st = [r for r in load(os.path.join(out, "study_seeds.csv")) if r.get("status") == "ok"]
    if st:
        _study_figure(st, figdir, plt)
    _limits_figure(out, figdir, plt)


OMEGA_SHOWN = 4.0


def spectrum_pooled(sp, phi, alpha, key="eps0", shift=1.0, omega_max=None):
    """key(omega) - shift pooled over the seeds of one point: the j-th frequency of every run
    (the grids differ by the runs' nu, by < 1 %) is pooled at the runs' mean omega.
    Returns lists (omega, mean, error, seeds)."""
    runs = {}
    for r in sp:
        if _f(r, "phi") == phi and _f(r, "alpha") == alpha:
            runs.setdefault(r["seed"], []).append(r)
    n = min(len(v) for v in runs.values())
    w, y, e = [], [], []
    for j in range(n):
        rr = [v[j] for v in runs.values()]
        om = float(np.mean([_f(r, "omega") for r in rr]))
        if omega_max is not None and om > omega_max:
            break
        mean, ext, internal, _ = pool([_f(r, key) - shift for r in rr],
                                      [_f(r, key + "_stderr") for r in rr])
        w.append(om)
        y.append(mean)
        e.append(max(ext, internal) if len(rr) > 1 else internal)
    return w, y, e, sorted(runs)


def _spectra_figure(sp, figdir, plt):
    """eps0(omega) - 1 of the MD (seed-pooled) against the Enskog spectrum."""
    pts = sorted({(_f(r, "phi"), _f(r, "alpha")) for r in sp})
    fig, axes = plt.subplots(1, len(pts), figsize=(4.2 * len(pts), 3.8), squeeze=False)
    for ax, (phi, alpha) in zip(axes[0], pts):
        # beyond omega* ~ 4 the response of 0.1 v_th impulses drowns in the noise
        w, y, e, seeds = spectrum_pooled(sp, phi, alpha, omega_max=OMEGA_SHOWN)
        rs = [r for r in sp if _f(r, "phi") == phi and _f(r, "alpha") == alpha]
        ax.errorbar(w, y, e, fmt="o", ms=3, capsize=2, label="MD (%d seeds)" % len(
            {r["seed"] for r in rs}))
        om = np.linspace(0, max(w), 200)
        th = sonine.spectrum(om, alpha=alpha, mass_ratio=1.0, phi=phi)
        D, L = np.asarray(th["D_star"])[..., -1], np.asarray(th["lambda_star"])[..., -1]
        ax.plot(om, np.real(D) / np.real(L) - 1, "k-", label="Enskog")
        ax.axhline(0, color="grey", lw=0.5)
        ax.set_title(r"$\phi = %g$, $\alpha = %g$" % (phi, alpha))
        ax.set_xlabel(r"$\omega^* = \omega/\nu$")
        ax.set_ylabel(r"$\epsilon_0(\omega) - 1$")
        ax.set_ylim(-0.4, 0.4)
        ax.set_xlim(0, OMEGA_SHOWN)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "md_spectra.png"), dpi=110)
    print("wrote md_spectra.png")


def _study_figure(st, figdir, plt):
    fig, ax = plt.subplots(1, 4, figsize=(16, 3.8))
    styles = {1.0: ("C7", "D"), 0.9: ("C1", "o"), 0.5: ("C0", "o")}
    for alpha, (col, mk) in styles.items():
        rs = [r for r in st if _f(r, "alpha") == alpha and r["tag"] == "equal"]
        phis = sorted({_f(r, "phi") for r in rs})
        for a, (k, ref, lab) in zip(ax, (("D_star", "th_D_star", r"$D^*_{MD}/D^*_E$"),
                                         ("lambda_star", "th_lambda_star",
                                          r"$\lambda^*_{MD}/\lambda^*_E$"),
                                         ("Z", "run_Z_enskog", r"$Z_{MD}/Z_E$"),
                                         ("eps0", None, r"$\epsilon_0 - 1$ (grey: $\alpha = 1$, "
                                                        "exact 0)"))):
            y, e = [], []
            for phi in phis:
                rr = [r for r in rs if _f(r, "phi") == phi]
                if ref:
                    v = [_f(r, k) / _f(r, ref) for r in rr]
                    er = [_f(r, k + "_err") / _f(r, ref) for r in rr]
                else:
                    v = [_f(r, k) - 1 for r in rr]
                    er = [_f(r, k + "_err") for r in rr]
                mean, ext, internal, _ = pool(v, er)
                y.append(mean)
                e.append(max(ext, internal) if len(rr) > 1 else internal)
            a.errorbar(phis, y, e, color=col, marker=mk, capsize=3, label=r"$\alpha = %g$" % alpha)
            a.set_title(lab)
            a.set_xlabel(r"$\phi$")
            a.axhline(0 if ref is None else 1, color="k", lw=0.5)
    ax[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "md_study.png"), dpi=110)
    print("wrote md_study.png")


def _limits_figure(out, figdir, plt):
    """md_limits.png: eps0 - 1 (E* = 0.05 and E -> 0) and D*/D*_E against t_c/t_mf at
    phi = 0.3, 0.45, alpha = 0.5 and 1, seed-pooled, with the weighted straight line of the
    limits table extrapolated to t_c = 0."""
    rows_at, li = _tc_rows(out)
    li = [r for r in li if r["tag"] == "tc"]
    if not li:
        return
    q = {lab: (v, e) for lab, v, e in _limits_quantities()}
    panels = (("ε0 − 1 (E\\* = 0.05)", r"$\varepsilon_0 - 1$ at $E^* = 0.05$"),
              ("ε0 − 1 (E → 0)", r"$\varepsilon_0 - 1$, $E \to 0$"),
              ("D\\*/D\\*_E", r"$D^*/D^*_E$"))
    phis = [phi for phi in (0.3, 0.45) if any(_f(r, "phi") == phi for r in li)]
    fig, ax = plt.subplots(len(phis), 3, figsize=(13, 3.6 * len(phis)), squeeze=False)
    for i, phi in enumerate(phis):
        for j, (lab, title) in enumerate(panels):
            a = ax[i][j]
            val, err = q[lab]
            for alpha, col, mk in ((0.5, "C3", "o"), (1.0, "C0", "s")):
                pts = _tc_points(rows_at, phi, alpha, val, err)
                if len(pts) < 2:
                    continue
                x = [p[0] for p in pts]
                a.errorbar(x, [p[1] for p in pts], [p[2] for p in pts], color=col, marker=mk,
                           ls="none", capsize=3,
                           label=r"$\alpha = %g$ (%s seeds)" % (alpha, "/".join(
                               str(p[3]) for p in pts)))
                a0, ea0, b, _, _ = wline(x, [p[1] for p in pts], [p[2] for p in pts])
                xx = np.array([0, 0.04])
                a.plot(xx, a0 + b * xx, color=col, lw=0.8)
                a.errorbar([0], [a0], [ea0], color=col, marker=mk, mfc="white", capsize=3)
            if j < 2:
                a.axhline(0, color="k", lw=0.5)
            a.set_xlim(-0.003, 0.043)
            a.set_xlabel(r"$t_c / t_{mf}$")
            a.set_title(r"$\phi = %g$: %s" % (phi, title))
            a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "md_limits.png"), dpi=110)
    print("wrote md_limits.png")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--part", required=True,
                    choices=("zt", "controls", "limits", "study", "seeds", "perf", "figure",
                             "tables"))
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                  "..", "docs", "data", "md"))
    ap.add_argument("--scratch", default=os.path.join("/tmp", "sonine-md-study"))
    ap.add_argument("--only", default=None,
                    help="only the runs whose key contains each of these (comma list)")
    ap.add_argument("--only-seed", type=int, default=None, help="study, limits: only this seed")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.scratch, exist_ok=True)
    globals()["part_" + args.part](args.out, args)


if __name__ == "__main__":
    main()
