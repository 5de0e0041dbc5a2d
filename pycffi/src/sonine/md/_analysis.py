"""Reading LAMMPS's output of a run, the estimators, and their error bars (docs/md.md).

Error bars: every estimate is a mean (or a smooth function of means) of a time series, and
its standard error comes from the Flyvbjerg-Petersen block analysis of that series
(blocking()): pairwise block averages until the blocks are longer than the correlation
time, the level chosen by the criterion of Lee et al. (Phys. Rev. E 83, 066706 (2011)),
B^3 > 2 n (s_B/s_1)^4, B the block length.  Functions of means (ratios, the cumulants, Z)
take the block analysis of their linearised series (the delta method).  D* from the mean
square displacement takes the larger of two error bars: groups of particles (their
independent motion) and the block analysis of the time origins (their common motion).
"""
import math
import os
import struct

import numpy as np

from .._base import Estimate
from .._errors import NumericalError
from .._sonine import ffi, lib
from ._lammps import NBASE, NTYPES, TAG_TYPES

NONE = Estimate(math.nan, math.nan, n=0)


# ------------------------------------------------------------------------------------------
# Readers (tolerant of a truncated end: an interrupted run is analysed as far as it got)
# ------------------------------------------------------------------------------------------

def read_samples(path, ncol):
    """Rows of a fix ave/time file with ncol columns (step first); a truncated last line is
    dropped.  Missing file: an empty array."""
    if not os.path.exists(path):
        return np.zeros((0, ncol))
    rows = []
    with open(path) as fh:
        for line in fh:
            if line.startswith("#") or not line.endswith("\n"):
                continue
            w = line.split()
            if len(w) != ncol:
                continue
            try:
                rows.append([float(x) for x in w])
            except ValueError:
                continue
    return np.array(rows, float).reshape(-1, ncol)


def read_dump(path, columns):
    """Frames of a binary LAMMPS dump (dump custom ... file.bin) as (steps, data) with data
    of shape (frames, atoms, columns); a truncated last frame is dropped.  The file format is
    that of LAMMPS 2021 (DumpCustom::header_binary: magic string, endian, revision, then per
    frame the step, atom count, box, size_one, units, time, the column names and the chunks
    of doubles)."""
    if not os.path.exists(path):
        return np.zeros(0, np.int64), np.zeros((0, 0, columns))
    with open(path, "rb") as fh:
        buf = fh.read()
    steps, frames = [], []
    pos, n = 0, len(buf)

    def take(fmt):
        nonlocal pos
        size = struct.calcsize(fmt)
        if pos + size > n:
            raise EOFError
        v = struct.unpack_from(fmt, buf, pos)
        pos += size
        return v
    natoms0 = None
    try:
        while pos < n:
            start = pos
            (first,) = take("<q")
            if first < 0:                       # magic string, endian, revision
                pos += -first
                take("<ii")
                (step,) = take("<q")
            else:
                step = first
            (natoms,) = take("<q")
            (tri,) = take("<i")
            take("<6i")
            take("<%dd" % (9 if tri else 6))
            (size_one,) = take("<i")
            (ulen,) = take("<i")
            pos += ulen
            (tflag,) = take("<b")
            if tflag:
                take("<d")
            (clen,) = take("<i")
            pos += clen
            (nchunk,) = take("<i")
            parts = []
            for _ in range(nchunk):
                (m,) = take("<i")
                if pos + 8 * m > n:
                    raise EOFError
                parts.append(np.frombuffer(buf, "<f8", m, pos))
                pos += 8 * m
            data = np.concatenate(parts) if parts else np.zeros(0)
            if size_one != columns or data.size != natoms * size_one:
                raise NumericalError("%s: frame at step %d has %d values of %d columns, "
                                     "expected %d columns" % (os.path.basename(path), step,
                                                              data.size, size_one, columns))
            if natoms0 is None:
                natoms0 = natoms
            elif natoms != natoms0:
                raise NumericalError("%s: the atom count changes between frames"
                                     % os.path.basename(path))
            steps.append(step)
            frames.append(data.reshape(natoms, columns))
            del start
    except EOFError:
        pass
    if not frames:
        return np.zeros(0, np.int64), np.zeros((0, 0, columns))
    return np.array(steps, np.int64), np.stack(frames)


# ------------------------------------------------------------------------------------------
# Block analysis
# ------------------------------------------------------------------------------------------

def blocking(x, min_block=1):
    """Standard error of the mean of a correlated series by the Flyvbjerg-Petersen block
    analysis.  Returns (se, blocks, converged): the series is first cut into blocks of
    min_block samples (a known correlation time sets it: blocks at least twice that long, as
    the DSMC's), then the standard error is taken at the level of pairwise block averages
    chosen by the criterion B^3 > 2 n (s_B/s_1)^4 (Lee et al. 2011), with the number of
    blocks there, and whether some level met it.
    If none did, the largest error over the eligible levels with >= 8 blocks is returned (or
    the first level), a conservative choice for a series shorter than it should be; with
    fewer than 2 blocks of min_block samples the error is NaN."""
    x = np.asarray(x, float)
    b = max(1, int(min_block))
    if b > 1:                          # blocks of min_block samples first, then pairs of them
        nb = len(x) // b
        x = x[:nb * b].reshape(nb, b).mean(axis=1)
    n0 = len(x)
    if n0 < 2:
        return math.nan, n0, False
    levels = []
    y = x
    while len(y) >= 2:
        n = len(y)
        levels.append((math.sqrt(max(np.var(y, ddof=1), 0.0) / n), n))
        if len(y) % 2:
            y = y[:-1]
        y = 0.5 * (y[0::2] + y[1::2])
    s1 = levels[0][0]
    if s1 == 0.0:
        return 0.0, n0, True
    first = 0
    for lev in range(first, len(levels)):
        s, n = levels[lev]
        if (2 ** lev) ** 3 > 2.0 * n0 * (s / s1) ** 4 and n >= 4:
            return s, n, True
    ok = [(s, n) for s, n in levels[first:] if n >= 8] or levels[first:first + 1]
    s, n = max(ok)
    return s, n, False


def student_tail(t, dof):
    """P(T > t) of Student's t with dof >= 1 degrees of freedom (GSL's gsl_cdf_tdist_Q)."""
    return lib.gsl_cdf_tdist_Q(float(t), float(dof))


def significance_cut(z, blocks):
    """The cut, in reported standard errors, that has the one-sided tail of z normal standard
    errors when the error comes from `blocks` block means (Student's t with blocks - 1
    degrees of freedom): a refusal for a detected effect ("more than 4 standard errors")
    keeps its false-refusal rate however few blocks the error rests on.  An error from 4
    blocks is uncertain by 40 %; the cut for z = 4 is 4.3 at 64 blocks, 5.5 at 16, 33 at 4."""
    dof = int(blocks) - 1
    if dof < 1:
        return math.inf
    return lib.gsl_cdf_tdist_Qinv(0.5 * math.erfc(z / math.sqrt(2.0)), float(dof))


def est(series, value=None, min_block=1):
    """Estimate of the mean of series (or of a function whose linearised series it is,
    with the given value); the error by blocking() with blocks >= min_block samples."""
    s = np.asarray(series, float)
    if s.size == 0:
        return NONE
    if not np.all(np.isfinite(s)):
        raise NumericalError("a non-finite sample in the block analysis")
    se, nb, _ = blocking(s, min_block)
    return Estimate(float(s.mean()) if value is None else float(value), float(se), n=int(nb))


def est_ratio(a, b, pa=1.0, pb=-1.0, k=1.0, min_block=1):
    """k <a>^pa <b>^pb with the block analysis of the linearised series."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    A, B = a.mean(), b.mean()
    v = k * A ** pa * B ** pb
    return est(v * (pa * (a - A) / A + pb * (b - B) / B) + v, v, min_block)


def combine(a, b, pa=1.0, pb=-1.0, k=1.0):
    """k a^pa b^pb of two independent estimates (first-order errors)."""
    if not (a.n and b.n):
        return NONE
    v = k * a.value ** pa * b.value ** pb
    rel = math.hypot(pa * a.stderr / a.value, pb * b.stderr / b.value)
    return Estimate(v, abs(v) * rel, n=min(a.n, b.n))


# ------------------------------------------------------------------------------------------
# Per-sample quantities of one phase
# ------------------------------------------------------------------------------------------

class Phase:
    """The samples of one phase: per-type moments, the virial pressure, the contacts."""

    def __init__(self, rows, m, pl):
        self.rows = rows
        self.step = rows[:, 0]
        mom = rows[:, 1:1 + 5 * NTYPES].reshape(len(rows), NTYPES, 5)
        self.mom = mom
        self.pvir = rows[:, 1 + 5 * NTYPES]
        self.nc_all = rows[:, 2 + 5 * NTYPES]
        self.nc_tag = rows[:, 3 + 5 * NTYPES]
        self.extra = rows[:, NBASE:]
        self.m, self.pl = m, pl
        # blocks at least twice the temperature's relaxation time (the DSMC's rule)
        self.min_block = max(1, int(math.ceil(2.0 * pl.get("relax_time", 0.0) / pl["h"])))
        n_tag, N = pl["n_tag"], pl["N"]
        cnt = {t: len(range(t - 2, n_tag, 4)) for t in TAG_TYPES}
        cnt[1] = N - n_tag
        mass = {t: (1.0 if pl["eq"] else m["m0"]) for t in TAG_TYPES}
        mass[1] = 1.0
        self.count, self.mass = cnt, mass
        self.grain_types = [t for t in ([1] + list(TAG_TYPES) if pl["eq"] else [1]) if cnt[t]]
        self.tag_types = [t for t in TAG_TYPES if cnt[t]]

    def __len__(self):
        return len(self.rows)

    def moments(self, types, drift=False):
        """Per-sample m<v^2>, m^2<v^4> pooled over types, weighted by their numbers.
        drift=True removes each type's mean velocity averaged over the phase (under the
        field the groups drift; the drift is not temperature)."""
        cnt = np.array([self.count[t] for t in types], float)
        w = cnt / cnt.sum()
        v2 = np.zeros(len(self))
        v4 = np.zeros(len(self))
        for wi, t in zip(w, types):
            mt = self.mass[t]
            u = self.mom[:, t - 1, :3].mean(axis=0) if drift else np.zeros(3)
            v2 += wi * mt * (self.mom[:, t - 1, 3] - (u * u).sum())
            v4 += wi * mt * mt * self.mom[:, t - 1, 4]
        return v2, v4

    def kinetic_sum(self):
        """sum over all atoms of m v^2, per sample."""
        tot = np.zeros(len(self))
        for t in range(1, NTYPES + 1):
            if self.count[t]:
                tot += self.count[t] * self.mass[t] * self.mom[:, t - 1, 3]
        return tot

    def T_series(self, drift=False):
        return self.moments(self.grain_types, drift)[0] / 3.0

    def Z_series(self):
        """Z = PV/(N T) per sample, T from the kinetic energy of all atoms (m<v^2>/3)."""
        V = self.pl["box"] ** 3
        return 1.0 + 3.0 * V * self.pvir / self.kinetic_sum()

    def coll_series(self):
        """Contacts of the grains per grain and unit time over nu(T) of (2.17), per sample:
        a contact of the linear law lasts t_c, so the mean number of contacts of a particle is
        its collision rate times t_c."""
        pl, m = self.pl, self.m
        nu = _nu_vec(m, self.T_series())
        if pl["eq"]:
            contacts, count = self.nc_all, pl["N"]
        else:
            contacts, count = self.nc_all - self.nc_tag, pl["n_grain"]
        return contacts / (count * pl["t_c"] * nu)

    def coll0_series(self):
        pl, m = self.pl, self.m
        nu = _nu_vec(m, self.T_series())
        return self.nc_tag / (pl["n_tag"] * pl["t_c"] * nu)


def _nu_vec(m, T):
    """nu(T) of (2.17) for an array: the library's value at T = 1 times sqrt(T)."""
    return lib.sonine_model_nu(3, m["n"], m["chi"], 1.0) * np.sqrt(np.maximum(T, 0.0))


# ------------------------------------------------------------------------------------------
# Stationarity
# ------------------------------------------------------------------------------------------

PLATEAU_Z = 3.0        # |linear trend over the last half of the warm-up|, in standard errors
DRIFT_Z = 6.0          # |drift| between the halves of the measurement (the DSMC's limit)
MSD_MIN = 1.0          # the warm-up lasts until the rms displacement since the start is sigma
PLATEAU_KEYS = ("Z", "coll_freq", "T_star")
TREND_BLOCKS = 8


def trend(y, t, min_block=1):
    """Least-squares slope of the means of TREND_BLOCKS consecutive blocks of y against
    their mean times, with its standard error from the block analysis of the residuals of
    the straight line (each block mean then has the error se_mean sqrt(blocks); the
    residuals, not y, so that the trend itself does not inflate the error).  Returns (change
    over the span, z)."""
    nb = TREND_BLOCKS
    L = (len(y) // nb) * nb
    if L < 2 * nb or L < nb * min_block:        # too short to test yet
        return math.nan, math.inf
    y, t = np.asarray(y[:L], float), np.asarray(t[:L], float)
    yb = y.reshape(nb, -1).mean(axis=1)
    tb = t.reshape(nb, -1).mean(axis=1)
    dt = tb - tb.mean()
    slope = float((dt * (yb - yb.mean())).sum() / (dt * dt).sum())
    se_mean, _, _ = blocking(y - slope * (t - t.mean()), min_block)
    se = se_mean * math.sqrt(nb) / math.sqrt((dt * dt).sum())
    span = float(t[-1] - t[0])
    if not math.isfinite(se):
        return slope * span, math.inf
    if se == 0:
        return slope * span, 0.0 if slope == 0 else math.inf
    return slope * span, abs(slope) / se


def plateau(ph, t0_step, h_mft, msd=None, msd_min=MSD_MIN):
    """The plateau test on the warm-up so far.  Over its last half, the linear trend of Z,
    the collision rate and T* (block means, block-analysis errors, trend()) is within
    PLATEAU_Z standard errors of zero for each; and the rms displacement since the start
    (msd: the mean square displacement per sample, sigma^2) has reached msd_min, so that
    the particles have left the neighbours of the start.  The report holds three windows of
    the last half (their means and errors), the trends and their z, and the MSD.
    Returns (passed, report)."""
    n = len(ph)
    half = n // 2
    report = dict(windows=[], z={}, change={}, passed=False,
                  msd=float(msd[-1]) if msd is not None and len(msd) else math.nan)
    if n - half < 2 * TREND_BLOCKS:
        return False, report
    series = dict(Z=ph.Z_series(), coll_freq=ph.coll_series(), T_star=ph.T_series())
    t = (ph.step - t0_step) * h_mft
    w = (n - half) // 3
    for a, b in [(half + k * w, half + (k + 1) * w) for k in range(3)]:
        row = dict(t_start=float(t[a]), t_end=float(t[b - 1]))
        for k, s in series.items():
            e = est(s[a:b], min_block=ph.min_block)
            row[k], row[k + "_stderr"] = e.value, e.stderr
        report["windows"].append(row)
    ok = True
    for k, s in series.items():
        change, z = trend(s[half:], t[half:], ph.min_block)
        report["z"][k], report["change"][k] = z, change
        ok = ok and z <= PLATEAU_Z
    if msd is not None:
        ok = ok and report["msd"] >= msd_min
    report["passed"] = bool(ok)
    return bool(ok), report


def halves_drift(series, min_block=1):
    """|mean(second half) - mean(first half)| / its standard error (block analysis); NaN
    (not tested) when a half holds fewer than 8 blocks of min_block samples."""
    s = np.asarray(series, float)
    h = len(s) // 2
    if h < 8 * max(1, min_block):
        return math.nan
    a, b = est(s[:h], min_block=min_block), est(s[h:2 * h], min_block=min_block)
    se = math.hypot(a.stderr, b.stderr)
    return abs(b.value - a.value) / se if se > 0 else 0.0


# ------------------------------------------------------------------------------------------
# Estimators
# ------------------------------------------------------------------------------------------

def state_estimates(ph):
    """T*, c, T0/T, c0, Z, coll_freq, coll_freq0 of a phase."""
    b = ph.min_block
    v2g, v4g = ph.moments(ph.grain_types)
    v2i, v4i = ph.moments(ph.tag_types)
    T = est(v2g / 3.0, min_block=b)
    c = est_ratio(v4g, v2g, 1.0, -2.0, 3.0 / 5.0, b)
    c = Estimate(c.value - 1.0, c.stderr, n=c.n)
    if ph.pl["eq"]:
        tau0, c0 = Estimate(1.0, 0.0, n=T.n), c
    else:
        tau0 = est_ratio(v2i, v2g, min_block=b)
        c0 = est_ratio(v4i, v2i, 1.0, -2.0, 3.0 / 5.0, b)
        c0 = Estimate(c0.value - 1.0, c0.stderr, n=c0.n)
    V = ph.pl["box"] ** 3
    K = ph.kinetic_sum()
    zr = est_ratio(ph.pvir, K, 1.0, -1.0, 3.0 * V, b)
    Z = Estimate(1.0 + zr.value, zr.stderr, n=zr.n)
    return dict(T_star=T, c=c, T0_over_T=tau0, c0=c0, Z=Z,
                coll_freq=est(ph.coll_series(), min_block=b),
                coll_freq0=est(ph.coll0_series(), min_block=b))


def msd_estimates(steps, x, h_frame, W_frames, groups=16):
    """D_s (simulation units) from the MSD slope between W/4 and W, origins every W/4, per
    tagged particle; with the error the larger of the particle-group and the time-origin
    block analyses.  Also the MSD at lags 1, 2, 4, ... frames (for local slopes)."""
    nf = len(x)
    q = W_frames // 4
    if nf <= W_frames or q < 1:
        return NONE, None
    origins = np.arange(0, nf - W_frames, q)
    d1 = ((x[origins + q] - x[origins]) ** 2).sum(axis=2)       # (origins, particles)
    d2 = ((x[origins + W_frames] - x[origins]) ** 2).sum(axis=2)
    slope = (d2 - d1) / (6.0 * (W_frames - q) * h_frame)
    per_part = slope.mean(axis=0)
    ng = min(groups, x.shape[1])
    g = np.array([per_part[k::ng].mean() for k in range(ng)])
    err_groups = g.std(ddof=1) / math.sqrt(ng) if ng > 1 else math.inf
    per_origin = slope.mean(axis=1)
    # consecutive origins share 3/4 of their window: blocks of at least 4 origins
    se_o, nb_o, _ = blocking(per_origin, 4) if len(per_origin) >= 8 else (math.nan, 0, False)
    err = max(err_groups, se_o) if math.isfinite(se_o) else err_groups
    D = Estimate(float(per_part.mean()), float(err), n=int(ng))
    lags = []
    lag = 1
    while lag < nf:
        o = np.arange(0, nf - lag, max(1, lag // 4))
        dd = ((x[o + lag] - x[o]) ** 2).sum(axis=2).mean(axis=0)
        gg = np.array([dd[k::ng].mean() for k in range(ng)])
        lags.append((lag * h_frame, float(dd.mean()), float(gg.std(ddof=1) / math.sqrt(ng))
                     if ng > 1 else math.nan))
        lag *= 2
    return D, lags


def green_kubo_series(v, lags, h):
    """Per time origin t0, the Green-Kubo integral h (C(0)/2 + C(1) + ... + C(lags-1)) of the
    products v(t0).v(t0 + k)/3 averaged over the particles (the trapezoidal rule of the
    sampled VACF, the same sum as the DSMC's): a series over every origin whose mean is the
    all-origin D and whose block analysis gives its error."""
    n = len(v) - lags + 1
    if n < 2:
        return np.zeros(0)
    c = np.cumsum(np.concatenate([np.zeros((1,) + v.shape[1:]), v]), axis=0)
    window = c[lags:lags + n] - c[:n]                  # sum_{k < lags} v(t0 + k)
    prod = (v[:n] * window).sum(axis=2) - 0.5 * (v[:n] * v[:n]).sum(axis=2)
    return h * prod.mean(axis=1) / 3.0


def vacf_mean(v, lags):
    """The all-origin VACF <v(t).v(t+k)>/3 for k < lags (Wiener-Khinchin, zero-padded)."""
    n = len(v)
    nfft = 1 << int(math.ceil(math.log2(2 * n)))
    power = np.zeros(nfft // 2 + 1)
    flat = v.reshape(n, -1)
    for a in range(0, flat.shape[1], 256):         # in chunks of columns: bounded memory
        f = np.fft.rfft(flat[:, a:a + 256], n=nfft, axis=0)
        power += (f.real ** 2 + f.imag ** 2).sum(axis=1)
    ac = np.fft.irfft(power, n=nfft)[:lags]
    return ac / ((n - np.arange(lags)) * v.shape[1] * 3.0)


def vacf_segments(v, lags):
    """All-origin velocity autocorrelation <v(t).v(t+k)>/3 for k < lags, per segment of
    2 lags samples (Wiener-Khinchin by numpy's FFT, zero-padded): array (segments, lags)."""
    L = 2 * lags
    nseg = len(v) // L
    out = []
    nfft = 1 << int(math.ceil(math.log2(2 * L)))
    norm = (L - np.arange(lags)) * v.shape[1] * 3.0
    for s in range(nseg):
        seg = v[s * L:(s + 1) * L].reshape(L, -1)   # (L, particles x 3)
        power = np.zeros(nfft // 2 + 1)
        for a in range(0, seg.shape[1], 1024):
            f = np.fft.rfft(seg[:, a:a + 1024], n=nfft, axis=0)
            power += (f.real ** 2 + f.imag ** 2).sum(axis=1)
        out.append(np.fft.irfft(power, n=nfft)[:lags] / norm)
    return np.array(out).reshape(-1, lags)


def transform(series, h_star, omega):
    """The DSMC's spectrum estimator (sonine_dsmc_spectrum_estimate: the transform of the
    linear interpolant over the window) of one series at the given frequencies."""
    f = np.ascontiguousarray(series, float)
    om = np.ascontiguousarray(omega, float)
    re = np.empty(len(om))
    im = np.empty(len(om))
    st = lib.sonine_dsmc_spectrum_estimate(ffi.from_buffer("double[]", f), len(f), h_star,
                                           len(om), ffi.from_buffer("double[]", om),
                                           ffi.from_buffer("double[]", re),
                                           ffi.from_buffer("double[]", im))
    if st:
        raise NumericalError("spectrum estimator: %s" % ffi.string(lib.sonine_last_error())
                             .decode("utf-8", "replace"))
    return re, im
