import matplotlib.pyplot as plt, numpy as np, sonine   # pip install "./pycffi[tables,figures]"
r = sonine.converge(alpha=np.linspace(0.2, 1, 17), mass_ratio=[[0.5], [2.0]])
print(r)                                                # the best estimate, T*, T0/T
df = r.to_pandas()                                      # tidy: one row per point and order N
top = df[df.N == df.N.max()]
for m, g in top.groupby("mass_ratio"):
    plt.errorbar(g.alpha, g["eps0_best.value"] - 1, yerr=g["eps0_best.error"], label=f"m0/m = {m}")
plt.xlabel("alpha"); plt.ylabel("eps0 - 1"); plt.legend(); plt.savefig("eps0.png")
