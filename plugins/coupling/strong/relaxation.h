/*
 * relaxation.h: acceleration of a fixed-point iteration x <- G(x), as the strong coupling applies it to
 * the loads. Plain arrays of length n, n <= RELAX_MAX.
 *
 * - none:     x_{k+1} = G(x_k).
 * - constant: x_{k+1} = x_k + w r_k, r_k = G(x_k) - x_k.
 * - aitken:   the same with Aitken's dynamic factor (Irons and Tuck's form, as in Kuettler and Wall
 *             2008): w_k = -w_{k-1} r_{k-1} . (r_k - r_{k-1}) / |r_k - r_{k-1}|^2, restarted from w0
 *             every step.
 * - iqn:      interface quasi-Newton with an inverse Jacobian from least squares (IQN-ILS, Degroote,
 *             Bathe and Vierendeels 2009). Each iteration adds the secant pair (dr, dG) = (r_k - r_{k-1},
 *             G(x_k) - G(x_{k-1})) as columns of V and W; the next iterate is x_{k+1} = G(x_k) + W c with
 *             c minimising |V c + r_k|. The pairs of earlier steps are kept (newest first, at most
 *             RELAX_COLS), so a step starts with the Jacobian information of the last ones: for a map
 *             that changes slowly from step to step, the first iterate is already a quasi-Newton one.
 *             With no pair yet (the very first iteration) it takes a constant step w0.
 */
#ifndef STRONG_RELAXATION_H
#define STRONG_RELAXATION_H

#define RELAX_MAX 6
#define RELAX_COLS RELAX_MAX

enum relaxation_kind { RELAX_NONE = 0, RELAX_CONSTANT = 1, RELAX_AITKEN = 2, RELAX_IQN = 3 };

typedef struct relaxation {
	enum relaxation_kind kind;
	double w0;          /* the constant factor, Aitken's first, and IQN's first step */
	double w;           /* the factor used last (1 for IQN's quasi-Newton steps) */
	int n;
	int have_previous;  /* r_prev (and g_prev) hold this step's previous iteration */
	double r_prev[RELAX_MAX];
	double g_prev[RELAX_MAX];
	int n_cols;                        /* IQN secant pairs kept, newest first */
	double v[RELAX_COLS][RELAX_MAX];   /* residual differences */
	double wcol[RELAX_COLS][RELAX_MAX]; /* output differences */
} relaxation;

void relaxation_init(relaxation *r, enum relaxation_kind kind, double w0, int n);

/* Starts a new fixed-point iteration (a new time step): Aitken restarts from w0; IQN keeps its pairs. */
void relaxation_restart(relaxation *r);

/* One update of x given g = G(x); returns the factor used (1 for a quasi-Newton step). */
double relaxation_apply(relaxation *r, double *x, const double *g);

#endif
