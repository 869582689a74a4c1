"""The symbols of the paper, with their assumptions.

Names follow the paper (Nomenclature); LaTeX rendering uses the paper's
letters (``varphi`` renders as :math:`\\varphi`, ``varsigma`` as
:math:`\\varsigma`).  Assumptions encode what the paper states about each
quantity: lengths of the patch and stiffness are positive, the travelled
distance is non-negative, slips and spins are real.
"""

import sympy as sp

# --- coordinates (Sect. 2) and local coordinates (Eq. 37) -------------------
x, y = sp.symbols("x y", real=True)
s = sp.Symbol("s", nonnegative=True)  # travelled distance, m
xi, eta = sp.symbols("xi eta", real=True)  # Eq. (37): xi = x_L(y) - x, eta = y

# --- characteristic coordinates (Sect. 3) -----------------------------------
varsigma = sp.Symbol("varsigma", real=True)
rho1, rho2 = sp.symbols("rho_1 rho_2", real=True)

# --- slips and spins (Sect. 2) ----------------------------------------------
sigma_x, sigma_y = sp.symbols("sigma_x sigma_y", real=True)  # theoretical slips, -
phi = sp.Symbol("varphi", real=True)  # spin, 1/m
phi_gamma = sp.Symbol("varphi_gamma", real=True)  # camber spin, 1/m
phi_psi = sp.Symbol("varphi_psi", real=True)  # turn spin, 1/m
chi_gamma = sp.Symbol("chi_gamma", real=True)  # camber ratio, -
chi_psi = sp.Symbol("chi_psi", real=True)  # turn ratio, -

# --- patch, stiffness, friction ----------------------------------------------
a, b = sp.symbols("a b", positive=True)  # semilength, semiwidth, m
k = sp.Symbol("k", positive=True)  # isotropic bristle stiffness, N/m^3
kxx, kxy, kyx, kyy = sp.symbols("k_xx k_xy k_yx k_yy", real=True)
mu = sp.Symbol("mu", positive=True)  # friction coefficient, -
qz_star = sp.Symbol("q_z^*", positive=True)  # maximum pressure, N/m^2

# --- arbitrary functions ------------------------------------------------------
#: initial condition components u_x0, u_y0 (Eq. 11 / 41): arbitrary functions
u_x0 = sp.Function("u_x0", real=True)
u_y0 = sp.Function("u_y0", real=True)
#: leading edge x = x_L(y) (Sect. 4, Eq. 37): an arbitrary function
x_L = sp.Function("x_L", real=True)
#: vertical pressure q_z (Sect. 2)
q_z = sp.Function("q_z", real=True)

sigma = sp.Matrix([sigma_x, sigma_y])

