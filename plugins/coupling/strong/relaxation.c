/* Fixed-point relaxation (relaxation.h). */
#include "relaxation.h"

#include <math.h>
#include <string.h>

/* Aitken's factor is kept within these bounds: a tiny factor stalls the iteration, a large one is an
 * extrapolation that the light-body problem does not tolerate. */
#define AITKEN_MIN 1e-3
#define AITKEN_MAX 1.5

/* An IQN column whose part orthogonal to the newer ones is below this fraction of its length carries
 * no new information and would make the least-squares problem singular: it is dropped. */
#define IQN_FILTER 1e-8

void relaxation_init(relaxation *r, enum relaxation_kind kind, double w0, int n)
{
	memset(r, 0, sizeof(*r));
	r->kind = kind;
	r->w0 = w0;
	r->w = kind == RELAX_NONE ? 1.0 : w0;
	r->n = n > RELAX_MAX ? RELAX_MAX : n;
}

void relaxation_restart(relaxation *r)
{
	r->w = r->kind == RELAX_NONE ? 1.0 : r->w0;
	r->have_previous = 0;
}

static double dot(const double *a, const double *b, int n)
{
	double s = 0.0;
	for (int i = 0; i < n; i++)
		s += a[i] * b[i];
	return s;
}

static void drop_column(relaxation *r, int j)
{
	for (int c = j; c + 1 < r->n_cols; c++) {
		memcpy(r->v[c], r->v[c + 1], sizeof(r->v[c]));
		memcpy(r->wcol[c], r->wcol[c + 1], sizeof(r->wcol[c]));
	}
	r->n_cols--;
}

static void push_column(relaxation *r, const double *dv, const double *dw)
{
	if (r->n_cols == RELAX_COLS)
		r->n_cols--; /* the oldest goes */
	for (int c = r->n_cols; c > 0; c--) {
		memcpy(r->v[c], r->v[c - 1], sizeof(r->v[c]));
		memcpy(r->wcol[c], r->wcol[c - 1], sizeof(r->wcol[c]));
	}
	memcpy(r->v[0], dv, sizeof(r->v[0]));
	memcpy(r->wcol[0], dw, sizeof(r->wcol[0]));
	r->n_cols++;
}

/*
 * c minimising |V c + res| by modified Gram-Schmidt (V = Q R), dropping, newest first, the columns that
 * are nearly dependent on newer ones. Returns the number of columns used (the rest were dropped).
 */
static int least_squares(relaxation *r, const double *res, double *c)
{
	int n = r->n;
	double q[RELAX_COLS][RELAX_MAX], rr[RELAX_COLS][RELAX_COLS];
	int j = 0;
	while (j < r->n_cols) {
		memcpy(q[j], r->v[j], sizeof(q[j]));
		double len0 = sqrt(dot(q[j], q[j], n));
		for (int i = 0; i < j; i++) {
			rr[i][j] = dot(q[i], q[j], n);
			for (int k = 0; k < n; k++)
				q[j][k] -= rr[i][j] * q[i][k];
		}
		double len = sqrt(dot(q[j], q[j], n));
		if (!(len > IQN_FILTER * len0) || !(len0 > 0.0)) {
			drop_column(r, j);
			continue;
		}
		rr[j][j] = len;
		for (int k = 0; k < n; k++)
			q[j][k] /= len;
		j++;
	}
	int m = r->n_cols;
	/* R c = -Q^T res, back substitution */
	for (int i = m - 1; i >= 0; i--) {
		double s = -dot(q[i], res, n);
		for (int l = i + 1; l < m; l++)
			s -= rr[i][l] * c[l];
		c[i] = s / rr[i][i];
	}
	return m;
}

static double apply_iqn(relaxation *r, double *x, const double *g, const double *res)
{
	if (r->have_previous) {
		double dv[RELAX_MAX] = {0}, dw[RELAX_MAX] = {0};
		for (int i = 0; i < r->n; i++) {
			dv[i] = res[i] - r->r_prev[i];
			dw[i] = g[i] - r->g_prev[i];
		}
		push_column(r, dv, dw);
	}
	memcpy(r->r_prev, res, sizeof(r->r_prev));
	memcpy(r->g_prev, g, sizeof(r->g_prev));
	r->have_previous = 1;
	double c[RELAX_COLS];
	int m = r->n_cols > 0 ? least_squares(r, res, c) : 0;
	if (m == 0) {
		for (int i = 0; i < r->n; i++)
			x[i] += r->w0 * res[i];
		r->w = r->w0;
		return r->w;
	}
	for (int i = 0; i < r->n; i++) {
		double s = g[i];
		for (int l = 0; l < m; l++)
			s += r->wcol[l][i] * c[l];
		x[i] = s;
	}
	r->w = 1.0;
	return r->w;
}

double relaxation_apply(relaxation *r, double *x, const double *g)
{
	double res[RELAX_MAX] = {0};
	for (int i = 0; i < r->n; i++)
		res[i] = g[i] - x[i];
	if (r->kind == RELAX_IQN)
		return apply_iqn(r, x, g, res);
	if (r->kind == RELAX_AITKEN && r->have_previous) {
		double num = 0.0, den = 0.0;
		for (int i = 0; i < r->n; i++) {
			double d = res[i] - r->r_prev[i];
			num += r->r_prev[i] * d;
			den += d * d;
		}
		if (den > 0.0) {
			double w = -r->w * num / den;
			r->w = fmin(AITKEN_MAX, fmax(AITKEN_MIN, w));
		}
	}
	double w = r->kind == RELAX_NONE ? 1.0 : r->w;
	for (int i = 0; i < r->n; i++) {
		x[i] += w * res[i];
		r->r_prev[i] = res[i];
	}
	r->have_previous = 1;
	return w;
}
