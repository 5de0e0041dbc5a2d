"""The Einstein ratio eps0(omega) - 1 at every frequency, with its truncation error."""
import matplotlib.pyplot as plt
import numpy as np
import sonine

s = sonine.spectrum(np.linspace(0, 30, 301), alpha=0.3)
best = s.eps0_best                                   # the top order and its error, per omega
plt.fill_between(s.omega, best.value - 1 - best.error, best.value - 1 + best.error, alpha=0.4)
plt.plot(s.omega, best.value - 1)
plt.xlabel("omega*"); plt.ylabel("eps0(omega) - 1"); plt.savefig("spectrum.png")
print(s)
