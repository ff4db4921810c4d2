"""Symbols of the quarter-car model, with the assumptions the physics gives them.

Names follow DESIGN.md and the thesis (Table 3.1, (3.15)-(3.19)); SI units:
masses in kg, stiffnesses in N/m, damping coefficients in N*s/m.
"""
import sympy as sp

#: Laplace variable (rad/s)
s = sp.Symbol("s")

ms = sp.Symbol("ms", positive=True)  #: sprung mass M_s, kg
mu = sp.Symbol("mu", positive=True)  #: unsprung mass M_u, kg
ks = sp.Symbol("ks", positive=True)  #: suspension stiffness K_s, N/m
ku = sp.Symbol("ku", positive=True)  #: tire stiffness K_u, N/m
coff = sp.Symbol("coff", positive=True)  #: off-state damping C_off, N*s/m
con = sp.Symbol("con", positive=True)  #: on-state damping C_on, N*s/m
alpha = sp.Symbol("alpha", nonnegative=True)  #: skyhook share alpha in [0, 1]
switched = sp.Symbol("switched", nonnegative=True)  #: switched damping con - coff, N*s/m
csky = sp.Symbol("csky", nonnegative=True)  #: skyhooked damper alpha (con - coff), N*s/m
cgnd = sp.Symbol("cgnd", nonnegative=True)  #: groundhooked damper (1 - alpha)(con - coff), N*s/m
cs = sp.Symbol("cs", positive=True)  #: passive damping C_s, N*s/m
S0 = sp.Symbol("S0", positive=True)  #: two-sided spectral density of road velocity, m^2/s

#: The seven car parameters, in the order of the public API.
CAR = (ms, mu, ks, ku, coff, con, alpha)

# Dimensionless parameters (3.15)-(3.18)
rm = sp.Symbol("rm", positive=True)  #: mass ratio M_u / M_s
rk = sp.Symbol("rk", positive=True)  #: stiffness ratio K_u / K_s
zeta_off = sp.Symbol("zeta_off", positive=True)  #: C_off / (2 sqrt(K_s M_s))
zeta_on = sp.Symbol("zeta_on", positive=True)  #: C_on / (2 sqrt(K_s M_s))
omega_u = sp.Symbol("omega_u", positive=True)  #: sqrt(K_u / M_u), rad/s (3.19)

DIMENSIONLESS = (rm, rk, zeta_off, zeta_on, alpha)

#: Passive limit: the substitution coff = con = cs (thesis section 3.1).
PASSIVE = {coff: cs, con: cs}

beta = sp.Symbol("beta", nonnegative=True)  #: weight in [0, 1] of section 5.3.2's combined indices
