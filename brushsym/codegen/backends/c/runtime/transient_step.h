#ifndef BRUSHSYM_TRANSIENT_H
#define BRUSHSYM_TRANSIENT_H

/*
 * Transient brush tyre with limited friction (brushsym.solvers.transient) in C99, libm only.
 *
 * The step of brushsym.solvers.transient.step_arrays on the grid of TransientModel: rows
 * y = eta_j (Gauss-Legendre in the classic theory, Gauss-Lobatto in the exact theory) with n + 1
 * equally spaced columns each, in coordinates normalised by the semilength a (which may change
 * from step to step); per node the back-traced foot (16b), the old field interpolated there
 * (cubic Lagrange along and across the rows), the entry time through the moving leading edge for
 * bristles that entered during the step, the adhesion increment (16c) with the propagator of the
 * turning coupling, the variable-step BDF2 update where the two previous feet are in the patch,
 * and the return map onto the friction bound (4)-(5). The geometry of a step (feet, entry times,
 * increments) depends on ds, the spins, the semilengths and the step before, not on the slips: when
 * two steps in a row share it the second stores it in the state, and the following steps with the
 * same geometry read it (geo_reused counts them). When the feet of a step and of the step before stay
 * on their rows (the rows' paths, the patch unchanged) the nodes whose feet are inside the rows are
 * updated by the row run, which reads the fields with weights constant along each row and no stored
 * geometry (row_run_nodes counts them). Self-checks after every step: finite
 * deflections and the friction bound at every node; a failed step leaves the state unchanged.
 *
 * Use: brushsym_transient_size gives the doubles of the state's memory for theory, patch, n, m;
 * the caller provides it; brushsym_transient_init prepares the undeformed state;
 * brushsym_transient_step advances it (no allocation); brushsym_transient_forces reads Fx, Fy, Mz
 * and the sliding fraction. brushsym_transient_set_state restarts from a saved deflection field.
 */

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* @BRUSHSYM_COMMON_DECLARATIONS@ */

/** The transient state and its grid (fill with brushsym_transient_init; read-only for the caller). */
typedef struct brushsym_transient {
    int theory, patch, pressure, n, m;
    double a0, b, Fz0, mu, kxx, kxy, kyy; /**< reference semilength and load of the grid */
    int iso;                  /**< K_t = k I */
    double kinv[4];           /**< K_t^-1, row major */
    size_t nodes;             /**< m (n + 1) */
    double *x0, *y0, *w0, *q0; /**< nodes, weights and pressure at the reference semilength */
    double *rows;             /**< eta_j / b, increasing (the rectangle's arcs: the variable t of each family's
                                   map of its feet, increasing in each family) */
    double *ux, *uy;          /**< deflection at s (nodes, row major: row j, column i) */
    double *px, *py;          /**< deflection at the start of the last step (if has_prev) */
    double *nx, *ny;          /**< room for the next step */
    double *sliding;          /**< 1 where the projection was active in the last step, else 0 */
    double *gt;               /**< scratch of the row quadrature (2 m) */
    double s, a, Fz;          /**< travelled distance, current semilength and load */
    int has_prev;
    double a_prev, ds_prev, pg_prev; /**< semilength at the start of the last step, its ds and phi_gamma */
    int line; /**< m = 1 (classic): the single row y = 0 of unit width, forces per unit width; patch and b
                   are then those of its step, the rectangle and infinity */
    double *rinv; /**< inverse denominators of the Lagrange weights across the rows (4 m) */
    double qmax;  /**< largest q0 */
    double *geo;  /**< the geometry of the last step at each node (feet, entry times, increments) */
    int geo_ok;   /**< geo holds the geometry of the step of geo_key */
    double geo_key[9]; /**< ds, phi_gamma, phi_psi, a_old, a_new, has_prev, ds_prev, pg_prev, a_prev */
    size_t geo_reused; /**< steps since init whose geometry was read from geo (the same as the step before's) */
    int has_last;      /**< last_key holds the key of the last step */
    double last_key[9]; /**< the key of the last step (its geometry is stored when the next step has the same) */
    double gspin, gkap, gsign; /**< the camber spin the rows follow (0: rows y = eta), its magnitude and sign */
    size_t row_run_nodes; /**< node updates since init by the row run (feet on their rows, no geometry read) */
    double *rfam;      /**< the rows along the arcs on the rectangle: the family of each row (transient.ArcRows,
                            0..3), else NULL */
    double *rst, *ren; /**< the travels at column 0 and column n of each row (the rectangle's arcs) */
    double ge2, ge4;   /**< the feet of the arcs through the corners (a, b) and (a, -b) */
    int franges[5];    /**< the first row of each family, then m */
    double glam[4];    /**< the leaning of the map of each family's feet (-1: the smooth step) */
} brushsym_transient;

/**
 * Number of doubles of the state for theory, patch, n columns (even, 4..20000) and m rows
 * (1..4000 classic, 3..4000 exact; m = 1 is the single row y = 0, the thin tyre), m (n + 1) <= 1e7.
 */
int brushsym_transient_size(int theory, int patch, int n, int m, size_t *ndoubles, brushsym_error *err);

/**
 * Prepare the undeformed state at s = 0 in buf (nbuf doubles) for the model: pressure (the
 * built-in distributions), mu > 0 (infinite: full adhesion), K_t = [[kxx, kxy], [kxy, kyy]]
 * positive definite (8), reference semilength a, semiwidth b (55)/(65) and load Fz > 0, grid_spin
 * the camber spin (1/m) whose arcs (26a) the rows follow (TransientModel's grid_spin: 0 for rows
 * y = eta; otherwise the exact theory with b |grid_spin| < 1, on the ellipse |grid_spin| (a^2 - b^2) < b,
 * on the rectangle the foot eta_2 of the arc through the corner (a, b) above -b and m >= 16, the rows in
 * the four families of transient.ArcRows). The grid passes the self-checks of TransientModel (area, load).
 */
int brushsym_transient_init(brushsym_transient *st, double *buf, size_t nbuf, int theory, int patch,
                            int pressure, double a, double b, double Fz, double mu, double kxx, double kxy,
                            double kyy, int n, int m, double grid_spin, brushsym_error *err);

/**
 * Restart from a deflection field ux[], uy[] (m (n + 1) values each, row major) at travelled
 * distance s with semilength a and load Fz: finite, and |K_t u| <= mu q_z at every node
 * (an admissible IC (11)). The step before is forgotten (the next step is a one-step update).
 */
int brushsym_transient_set_state(brushsym_transient *st, const double *ux, const double *uy, double s, double a,
                                 double Fz, brushsym_error *err);

/**
 * Advance by ds > 0 (m) with inputs constant over the step: slips sigma_x, sigma_y, spin phi
 * (1/m), camber ratio chi_gamma (exact theory; chi_psi = 1 - chi_gamma), the new load Fz > 0 and
 * semilength a (moving linearly over the step). In the exact theory b |chi_gamma phi| < 1
 * (54a/54b). On failure the state is unchanged.
 */
int brushsym_transient_step(brushsym_transient *st, double ds, double sigma_x, double sigma_y, double phi,
                            double chi_gamma, double Fz, double a, brushsym_error *err);

/** out[0] = Fx, out[1] = Fy (N), out[2] = Mz (N m), out[3] = the sliding fraction of the state. */
int brushsym_transient_forces(const brushsym_transient *st, double *out, brushsym_error *err);

#ifdef __cplusplus
}
#endif

#endif /* BRUSHSYM_TRANSIENT_H */
