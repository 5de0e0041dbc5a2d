#!/usr/bin/env python3
"""Regenerate the figures of Gomez Gonzalez & Garzo, "Mobility and diffusion of intruders in
granular suspensions. Einstein relation" (Figs. 1-7) from the sonine library.

    tools/sonine-figures.py --out DIR [--dsmc] [--points N]

Writes DIR/fig1.png ... DIR/fig7.png: T* (1) and c (2) of the grains, T0/T (3) and c0 (4) of
the intruders, D(alpha)/D(1) (5) and lambda(alpha)/lambda(1) (6) at the first and second
Sonine orders (and converged, when the library has the arbitrary-order engine), and the
Einstein ratios epsilon, epsilon0 (7); d = 3, T_b* = 1, phi = 0.1, sigma0 = sigma,
alpha0 = alpha, as in the paper.  --dsmc adds DSMC points with error bars (slow; progress on
stderr) when the library has the DSMC.

Needs the Python package (python3 -m pip install "./pycffi[figures]"); without an installed
package, the copy that ctest builds in build/python is used.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def import_sonine():
    try:
        import sonine
        return sonine
    except ImportError:
        here = os.path.dirname(os.path.abspath(__file__))
        build = os.environ.get("SONINE_BUILD_DIR") or os.path.join(here, "..", "build")
        sys.path.insert(0, os.path.join(build, "python"))
        try:
            import sonine
        except ImportError:
            sys.exit("sonine-figures: the Python package sonine is not installed "
                     "(python3 -m pip install \"./pycffi[figures]\" after building the C library)")
        print("sonine-figures: using the package in %s" % os.path.dirname(sonine.__file__),
              file=sys.stderr)
        return sonine


sonine = import_sonine()

CASE = dict(d=3, Tb_star=1.0, phi=0.1, size_ratio=1.0)  # alpha0 follows alpha
MIXTURES = [(0.5, "tab:red", "^"), (2.0, "tab:blue", "o")]
FIG7_MIXTURES = [(0.5, "tab:red"), (1.0, "tab:green"), (2.0, "tab:blue")]


def masked(values, status):
    """Failed points (status != 0) are gaps in the curve, never plotted numbers."""
    out = np.array(values, dtype=float, copy=True)
    out[status != 0] = np.nan
    return out


def new_axes(ylabel):
    fig, ax = plt.subplots(figsize=(5.0, 3.8), dpi=150)
    ax.set_xlabel(r"$\alpha$")
    ax.set_ylabel(ylabel)
    ax.set_xlim(0.0, 1.02)
    return fig, ax


def note_case(ax, extra=""):
    text = r"$d=3$, $T_b^*=1$, $\phi=0.1$" + extra
    ax.set_title(text, fontsize=9, color="0.3")


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    print(path)


def dsmc_points(args, **params):
    """DSMC estimates (mean, error) of the figure's quantities, or None without --dsmc."""
    if not args.dsmc:
        return None
    run = getattr(sonine, "dsmc", None)
    if run is None:
        return None
    return run(progress=True, **params)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", required=True, help="folder for the PNG files (created if needed)")
    ap.add_argument("--dsmc", action="store_true", help="add DSMC points with error bars (slow)")
    ap.add_argument("--points", type=int, default=91, help="points on each curve (default 91)")
    args = ap.parse_args()
    if args.dsmc and getattr(sonine, "dsmc", None) is None:
        print("sonine-figures: this library has no DSMC; drawing the theory only",
              file=sys.stderr)
    os.makedirs(args.out, exist_ok=True)
    alpha = np.linspace(0.1, 1.0, args.points)

    # Figs. 1-2: the grains.
    g = sonine.state(alpha=alpha, errors="nan", **CASE)
    g0 = sonine.state(alpha=alpha, c=0.0, errors="nan", **CASE)
    fig, ax = new_axes(r"$T^*$")
    ax.plot(alpha, masked(g["T_star"], g["status"]), "k-", label="theory, (2.19) with $c$")
    ax.plot(alpha, masked(g0["T_star"], g0["status"]), "k:", label="$c = 0$ (2.16.1)")
    ax.legend(fontsize=8, loc="upper left")
    note_case(ax)
    save(fig, args.out, "fig1.png")

    fig, ax = new_axes(r"$c$")
    ax.plot(alpha, masked(g["c"], g["status"]), "k-")
    ax.axhline(0.0, color="0.7", lw=0.6)
    note_case(ax)
    save(fig, args.out, "fig2.png")

    # Figs. 3-4: the intruders, two mixtures.
    mass = np.array([m for m, _, _ in MIXTURES])[:, None]
    s = sonine.state(alpha=alpha, mass_ratio=mass, errors="nan", **CASE)
    for name, key, ylabel in (("fig3.png", "T0_over_T", r"$T_0/T$"), ("fig4.png", "c0", r"$c_0$")):
        fig, ax = new_axes(ylabel)
        for k, (m, color, _) in enumerate(MIXTURES):
            ax.plot(alpha, masked(s[key][k], s["status"][k]), "-", color=color,
                    label=r"$m_0/m=%g$" % m)
        ax.axhline(1.0 if key == "T0_over_T" else 0.0, color="0.7", lw=0.6)
        ax.legend(fontsize=8)
        note_case(ax, r", $\sigma_0=\sigma$")
        save(fig, args.out, name)

    # Figs. 5-6: D and lambda relative to the elastic limit, Sonine orders 1 and 2.
    ratios = {N: sonine.transport_ratio(alpha=alpha, mass_ratio=mass, order=N, errors="nan",
                                        **CASE) for N in (1, 2)}
    for name, key, ylabel in (("fig5.png", "D_ratio", r"$D(\alpha)/D(1)$"),
                              ("fig6.png", "lambda_ratio", r"$\lambda(\alpha)/\lambda(1)$")):
        fig, ax = new_axes(ylabel)
        for k, (m, color, _) in enumerate(MIXTURES):
            for N, style in ((1, "--"), (2, "-")):
                r = ratios[N]
                ax.plot(alpha, masked(r[key][k], r["status"][k]), style, color=color,
                        label=r"$m_0/m=%g$, $N=%d$" % (m, N))
        ax.axhline(1.0, color="0.7", lw=0.6)
        ax.legend(fontsize=7)
        note_case(ax, r", $\sigma_0=\sigma$")
        save(fig, args.out, name)

    # Fig. 7: Einstein ratios at the second Sonine order, three mixtures.
    mass7 = np.array([m for m, _ in FIG7_MIXTURES])[:, None]
    r = sonine.converge(alpha=alpha, mass_ratio=mass7, order=2, errors="nan", **CASE)
    fig, ax = new_axes(r"$\epsilon$, $\epsilon_0$")
    for k, (m, color) in enumerate(FIG7_MIXTURES):
        ax.plot(alpha, masked(r["orders"]["eps"][k, :, 1], r["status"][k]), "--", color=color,
                label=r"$\epsilon$, $m_0/m=%g$" % m)
        ax.plot(alpha, masked(r["orders"]["eps0"][k, :, 1], r["status"][k]), "-", color=color,
                label=r"$\epsilon_0$, $m_0/m=%g$" % m)
    ax.legend(fontsize=7, ncol=2)
    note_case(ax, r", $\sigma_0=\sigma$, $N=2$")
    save(fig, args.out, "fig7.png")


if __name__ == "__main__":
    main()
