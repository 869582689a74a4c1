#ifndef BRUSHSYM_FRICTION_H
#define BRUSHSYM_FRICTION_H

/*
 * Steady state with limited friction (brushsym.solvers.friction) in C99, libm only.
 *
 * The march of brushsym.solvers.friction.steady_state: the characteristics of the classic theory
 * (the lines y = const, Sect. 4) or of the exact theory (the circles (26a) about the cambering
 * centre, Sect. 3), the BDF2 return map along each of them (adhesion (4a), sliding on the bound
 * (4b), (5), re-adhesion), the pressures parabolic, biparabolic and paraboloid, the quadrature of
 * the forces and moment, and the self-checks of check_result (grid area, load, friction bound at
 * every node, force bound, finiteness).
 *
 * Use: brushsym_friction_size gives the number of doubles of the workspace for a grid of n steps
 * and m characteristics; the caller provides that memory (nothing is allocated by the library);
 * brushsym_friction_init checks the parameters and builds the grid (the classic one at once, the
 * exact one at the first call of each phi_gamma = chi_gamma phi); brushsym_steady_forces then
 * computes one operating point, without allocation.
 *
 * IEEE 754 semantics required (isfinite checks): the source refuses to compile with -ffast-math.
 * If brushsym_numeric.h is included too, include it first: both declare the status codes and
 * brushsym_error (the same definitions).
 */

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* @BRUSHSYM_COMMON_DECLARATIONS@ */

/** Limits, as brushsym.solvers.friction: MAX_STEPS, MAX_LINES, MAX_NODES, SIZE_RANGE. */
#define BRUSHSYM_FRICTION_MAX_STEPS 20000
#define BRUSHSYM_FRICTION_MAX_LINES 4000
#define BRUSHSYM_FRICTION_MAX_NODES 10000000

/**
 * Workspace and parameters of the steady state (fill with brushsym_friction_init; the fields are
 * read-only for the caller). The arrays point into the caller's buffer.
 */
typedef struct brushsym_friction {
    int theory, patch, pressure, n, m;
    double a, b, Fz, mu, kxx, kxy, kyy;
    int iso;            /**< K_t = k I */
    double kinv[4];     /**< K_t^-1, row major */
    int npanel;         /**< panels across the patch (Gauss-Legendre on each) */
    int counts[3];      /**< nodes of each panel */
    double *gt[3], *gw[3]; /**< Gauss-Legendre nodes and weights on [-1, 1] of each panel */
    size_t cap_lines;   /**< room for this many characteristics */
    size_t lines;       /**< characteristics of the current grid */
    double *x, *y, *w, *qz, *h; /**< nodes (lines x (n + 1)), pressure, step of each line */
    double *eta, *weta; /**< feet and weights across the patch (exact theory) */
    int have_grid;      /**< a grid is built */
    double phi_gamma;   /**< of the current grid */
    double area, load, qmax, mload; /**< sum w, sum w q_z, largest q_z, sum w q_z |x| */
    double area_h, load_h, mload_h; /**< the same sums on the grid of n / 2 steps (n a multiple of 4) */
} brushsym_friction;

/**
 * Number of doubles of the workspace for theory, patch, n steps (even, 2..20000) and m
 * characteristics (2..4000; m <= 0: the default of brushsym.solvers.friction.DEFAULT_LINES).
 * Returns a status code (BRUSHSYM_E_CONDITION for a bad theory, patch, n or m).
 */
int brushsym_friction_size(int theory, int patch, int n, int m, size_t *ndoubles, brushsym_error *err);

/**
 * Check the parameters and prepare the workspace ws in buf (nbuf doubles, at least
 * brushsym_friction_size). mu > 0 (infinite: full adhesion), K_t = [[kxx, kxy], [kxy, kyy]]
 * positive definite (8), a, b in [1e-100, 1e100] (55)/(65), Fz > 0; the paraboloid only on the
 * ellipse (Assumption 4.2). The classic grid is built and checked (area, load) here.
 */
int brushsym_friction_init(brushsym_friction *ws, double *buf, size_t nbuf, int theory, int patch,
                           int pressure, double a, double b, double Fz, double mu, double kxx,
                           double kxy, double kyy, int n, int m, brushsym_error *err);

/**
 * Steady forces and moment at one operating point: out[0] = Fx, out[1] = Fy (N), out[2] = Mz (N m),
 * out[3] = the sliding fraction of the area. sigma_x, sigma_y (-), phi (1/m), chi_gamma (-,
 * the exact theory only; chi_psi = 1 - chi_gamma) finite; in the exact theory
 * b |chi_gamma phi| < 1 (54a/54b) and, on the ellipse, (a^2 - b^2) |chi_gamma phi| <= b; a new
 * phi_gamma rebuilds the grid in the workspace. Every result passes the self-checks of
 * brushsym.solvers.friction.check_result or the call fails (BRUSHSYM_E_CONDITION naming it,
 * BRUSHSYM_E_NONFINITE_OUTPUT); out[] is then NaN.
 */
int brushsym_steady_forces(brushsym_friction *ws, double sigma_x, double sigma_y, double phi,
                           double chi_gamma, double *out, brushsym_error *err);

/**
 * The same operating point extrapolated in the step count (Richardson; the march is second order in
 * the steps): out = F(n) + (F(n) - F(n / 2)) / 3 for Fx, Fy, Mz from the march on the n steps of the
 * workspace and on its even nodes (n / 2 steps); out[3] the sliding fraction of the n-step run. n a
 * multiple of 4. Both runs pass the self-checks (the n / 2 run its own load and force bound), and the
 * extrapolated forces |F| <= mu (4 L(n) + L(n / 2)) / 3 (L = sum w q_z; the same for Mz), or the call
 * fails. As brushsym.solvers.friction.steady_state(..., extrapolate=True).
 */
int brushsym_steady_forces_extrapolated(brushsym_friction *ws, double sigma_x, double sigma_y, double phi,
                                        double chi_gamma, double *out, brushsym_error *err);

#ifdef __cplusplus
}
#endif

#endif /* BRUSHSYM_FRICTION_H */
