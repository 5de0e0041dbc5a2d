"""A short DSMC run against the converged theory."""
import sonine

sim = sonine.dsmc(alpha=0.5, time=20, seed=1)
th = sonine.converge(alpha=0.5)
for k, theory in (("T_star", th.state.T_star), ("T0_over_T", th.state.T0_over_T),
                  ("D_star", th.top.D_star), ("eps0", th.eps0_best.value)):
    e = sim[k]
    print(f"{k:9s} DSMC {e.value:.4f} +- {e.stderr:.4f}   theory {theory:.4f}")
