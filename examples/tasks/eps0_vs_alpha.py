"""eps0 - 1 against alpha at three solid fractions and two mass ratios, with error bars."""
import matplotlib.pyplot as plt
import numpy as np
import sonine

r = sonine.converge(alpha=np.linspace(0.2, 1, 17), phi=[[[0.05]], [[0.1]], [[0.2]]],
                    mass_ratio=[[0.5], [2.0]])
df = r.to_pandas()
df = df[df.N == df.N.max()]                          # one row per point: the top order
for (phi, m), g in df.groupby(["phi", "mass_ratio"]):
    plt.errorbar(g.alpha, g["eps0_best.value"] - 1, yerr=g["eps0_best.error"],
                 label=f"phi = {phi}, m0/m = {m}")
plt.xlabel("alpha"); plt.ylabel("eps0 - 1"); plt.legend(); plt.savefig("eps0_vs_alpha.png")
