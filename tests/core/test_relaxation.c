/*
 * The strong coupling's relaxation (plugins/coupling/strong/relaxation.c) on the fixed-point problem
 * that makes a light body's loose coupling unstable: x <- g(x) = b - k x with k = 1.5 (an added mass of
 * 1.5 body masses). The plain iteration diverges (|k| > 1); a constant factor w converges when
 * |1 - w (1 + k)| < 1; Aitken's factor finds w = 1 / (1 + k) for a linear map after one step and then
 * converges at once. Exact fixed point x* = b / (1 + k); tolerances are round-off.
 *
 * The interface quasi-Newton update (iqn) on a coupled 6-D linear map G(x) = b - K x whose plain
 * iteration diverges (K has eigenvalues beyond -1 and 1): after n = 6 independent secant pairs its
 * inverse Jacobian is exact, so it converges within n + 1 iterations; a second solve with another b
 * (the next time step, the pairs kept) then converges at its first quasi-Newton iterate.
 */
#include <math.h>
#include <string.h>

#include "../../plugins/coupling/strong/relaxation.h"
#include "check.h"

static const double k = 1.5, b[2] = {1.0, -2.0};

static void g_of(const double *x, double *g)
{
	for (int i = 0; i < 2; i++)
		g[i] = b[i] - k * x[i];
}

/* Iterations to reach |x - x*| < 1e-12, or -1 within max. */
static int iterate(enum relaxation_kind kind, double w0, int max, double *err_out)
{
	relaxation r;
	relaxation_init(&r, kind, w0, 2);
	relaxation_restart(&r);
	double x[2] = {0.0, 0.0}, g[2];
	for (int it = 1; it <= max; it++) {
		g_of(x, g);
		relaxation_apply(&r, x, g);
		double err = fmax(fabs(x[0] - b[0] / (1 + k)), fabs(x[1] - b[1] / (1 + k)));
		*err_out = err;
		if (err < 1e-12)
			return it;
		if (!isfinite(err))
			return -1;
	}
	return -1;
}

/* K: a rotation-like coupling plus a diagonal with |entries| up to 1.6 (the plain iteration diverges). */
static const double K6[6][6] = {
	{1.6, 0.3, 0.0, 0.1, 0.0, 0.2},  {-0.2, 0.9, 0.4, 0.0, 0.1, 0.0}, {0.1, -0.3, -1.4, 0.2, 0.0, 0.1},
	{0.0, 0.2, 0.1, 0.5, -0.3, 0.0}, {0.3, 0.0, 0.0, 0.2, -0.7, 0.4}, {0.0, 0.1, 0.2, 0.0, 0.3, 1.2},
};

static void g6_of(const double *b6, const double *x, double *g)
{
	for (int i = 0; i < 6; i++) {
		g[i] = b6[i];
		for (int j = 0; j < 6; j++)
			g[i] -= K6[i][j] * x[j];
	}
}

/* x* solving (I + K) x = b by Gaussian elimination with partial pivoting. */
static void fixed_point6(const double *b6, double *xs)
{
	double a[6][7];
	for (int i = 0; i < 6; i++) {
		for (int j = 0; j < 6; j++)
			a[i][j] = K6[i][j] + (i == j);
		a[i][6] = b6[i];
	}
	for (int c = 0; c < 6; c++) {
		int p = c;
		for (int i = c + 1; i < 6; i++)
			if (fabs(a[i][c]) > fabs(a[p][c]))
				p = i;
		for (int j = 0; j < 7; j++) {
			double t = a[c][j];
			a[c][j] = a[p][j];
			a[p][j] = t;
		}
		for (int i = c + 1; i < 6; i++) {
			double f = a[i][c] / a[c][c];
			for (int j = c; j < 7; j++)
				a[i][j] -= f * a[c][j];
		}
	}
	for (int i = 5; i >= 0; i--) {
		double s = a[i][6];
		for (int j = i + 1; j < 6; j++)
			s -= a[i][j] * xs[j];
		xs[i] = s / a[i][i];
	}
}

/* Iterations of r (already initialised) from x to |x - x*| < 1e-11, or -1 within max. */
static int iterate6(relaxation *r, const double *b6, double *x, int max)
{
	double xs[6], g[6];
	fixed_point6(b6, xs);
	relaxation_restart(r);
	for (int it = 1; it <= max; it++) {
		g6_of(b6, x, g);
		relaxation_apply(r, x, g);
		double err = 0.0;
		for (int i = 0; i < 6; i++)
			err = fmax(err, fabs(x[i] - xs[i]));
		if (err < 1e-11)
			return it;
		if (!isfinite(err))
			return -1;
	}
	return -1;
}

int main(void)
{
	double err;
	int n_none = iterate(RELAX_NONE, 1.0, 50, &err);
	CHECK(n_none < 0, "no relaxation: the iteration diverges for an added mass of 1.5");
	int n_const = iterate(RELAX_CONSTANT, 0.5, 200, &err);
	printf("constant w = 0.5: %d iterations (contraction |1 - 0.5 * 2.5| = 0.25)\n", n_const);
	CHECK(n_const > 0 && n_const <= 25, "constant relaxation converges");
	int n_aitken = iterate(RELAX_AITKEN, 0.5, 50, &err);
	printf("Aitken from w = 0.5: %d iterations\n", n_aitken);
	CHECK(n_aitken > 0 && n_aitken <= 4, "Aitken converges in a few iterations on a linear map");

	const double b6[6] = {1.0, -2.0, 0.5, 3.0, -1.0, 0.25}, b6_next[6] = {1.1, -1.9, 0.4, 3.2, -0.9, 0.3};
	relaxation plain6;
	relaxation_init(&plain6, RELAX_NONE, 1.0, 6);
	double x6[6] = {0};
	CHECK(iterate6(&plain6, b6, x6, 60) < 0, "6-D map: the plain iteration diverges");
	relaxation aitken6;
	relaxation_init(&aitken6, RELAX_AITKEN, 0.5, 6);
	memset(x6, 0, sizeof(x6));
	int n_aitken6 = iterate6(&aitken6, b6, x6, 200);
	relaxation iqn;
	relaxation_init(&iqn, RELAX_IQN, 0.5, 6);
	memset(x6, 0, sizeof(x6));
	int n_iqn = iterate6(&iqn, b6, x6, 50);
	int n_iqn_next = iterate6(&iqn, b6_next, x6, 50);
	printf("6-D map: Aitken %d iterations, iqn %d, iqn on the next step (pairs kept) %d\n", n_aitken6, n_iqn,
	       n_iqn_next);
	CHECK(n_iqn > 0 && n_iqn <= 7, "iqn converges within n + 1 = 7 iterations on a 6-D linear map");
	CHECK(n_iqn_next == 1, "iqn with the pairs of the previous step converges at its first iterate");
	return check_failures();
}
