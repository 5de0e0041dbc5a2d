r"""
The convergence table of :math:`\epsilon_0 - 1`
===============================================

:math:`\epsilon_0 - 1` is driven by the non-Gaussian part of the intruders' reference
distribution, so transport order :math:`N` needs the reference state to order
:math:`P \ge N + 1`.  ``sonine.table`` solves the model on the whole grid of transport
orders :math:`N = 1 \dots 10` and reference orders :math:`P = 2 \dots 11` (the paper's
default case: :math:`\phi = 0.1`, :math:`m_0/m = 0.5`, :math:`\alpha = \alpha_0 = 0.5`);
the corner :math:`(10, 11)` is the best estimate and the tail along :math:`N` and along
:math:`P` its error.  This is the table of ``sonine-converge --table``.
"""
import matplotlib.pyplot as plt
import numpy as np

import sonine

t = sonine.table()                       # the full model, N = 1..10, P = 2..11
grid = t["eps0"] - 1                     # shape (P, N): entry [P - 2, N - 1]

print("eps0 - 1 on the (P, N) grid (rows P = 2..11, columns N = 1..10):")
print("  P\\N " + "".join("%13d" % n for n in t["N"]))
for j, P in enumerate(t["P"]):
    print("%4d  " % P + "".join("%13.5e" % v for v in grid[j]))
print()
print("best estimate eps0 - 1 = %.6e +- %.1e" % (t["eps0_minus_1"], t["eps0_error"]))
print("shift if the paper's linearised reference were used: %+.1e" % t["shift_reference"])
print("shift if the grains were Maxwellian in the collisions: %+.1e" % t["shift_grain_model"])

# %%
# How fast it converges: the distance of every entry from the corner, on a log scale.
# Along a row (fixed reference state) the transport series settles to :math:`10^{-9}` by
# :math:`N \approx 7`; down a column the reference order :math:`P` moves the answer by more
# than the transport order does.
distance = np.abs(grid - t["eps0_minus_1"])
fig, ax = plt.subplots(figsize=(5.2, 3.8))
im = ax.imshow(np.log10(np.maximum(distance, 1e-16)), origin="lower", cmap="viridis",
               extent=(0.5, t["N"][-1] + 0.5, 1.5, t["P"][-1] + 0.5), aspect="auto")
fig.colorbar(im, ax=ax, label=r"$\log_{10}|\epsilon_0(N,P) - \epsilon_0^{\rm best}|$")
ax.set_xlabel("transport order $N$")
ax.set_ylabel("reference order $P$")
fig.tight_layout()
