"""Glass beads in air with steel intruders, in SI units."""
import sonine

u = sonine.Units(sigma=100e-6, sigma0=100e-6, rho=2500.0, rho0=7800.0, eta_g=1.8e-5,
                 rho_g=1.2, phi=0.1, v_b=0.005)      # agitation speed 5 mm/s
print(u, u.params, u.warnings, sep="\n")             # the reduced parameters, the checks
r = sonine.converge(alpha=0.9, **u.params)           # glass and steel: alpha = alpha0 = 0.9
for k, v in u.values(r).items():
    print(f"{k:7s} = {v:.4g}")
