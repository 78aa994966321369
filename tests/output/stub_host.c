/* A setup, a blob and synthetic states for the writer tests (stub_host.h). */
#include "stub_host.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

samara_setup stub_setup(const test_host *h, const char *section, double dt, long steps, const char *dir)
{
	samara_setup s;
	memset(&s, 0, sizeof(s));
	s.host = &h->host;
	s.section = section;
	s.dt = dt;
	s.steps = steps;
	s.output_dir = dir;
	return s;
}

static int blob_write(void *ctx, const void *data, size_t n)
{
	stub_blob *b = ctx;
	if (b->size + n > b->cap) {
		size_t cap = b->cap ? 2 * b->cap : 4096;
		while (cap < b->size + n)
			cap *= 2;
		unsigned char *p = realloc(b->data, cap);
		if (!p)
			return SAMARA_ERR_NOMEM;
		b->data = p;
		b->cap = cap;
	}
	memcpy(b->data + b->size, data, n);
	b->size += n;
	return SAMARA_OK;
}

static int blob_read(void *ctx, void *data, size_t n)
{
	stub_blob *b = ctx;
	if (b->pos + n > b->size)
		return SAMARA_ERR_IO;
	memcpy(data, b->data + b->pos, n);
	b->pos += n;
	return SAMARA_OK;
}

void stub_blob_init(stub_blob *b)
{
	memset(b, 0, sizeof(*b));
	b->blob.ctx = b;
	b->blob.write = blob_write;
	b->blob.read = blob_read;
}

void stub_blob_rewind(stub_blob *b)
{
	b->pos = 0;
}

void stub_blob_free(stub_blob *b)
{
	free(b->data);
	memset(b, 0, sizeof(*b));
}

void stub_state(double t, double heading, double coning, double pitch, double spin, double sink,
		const double x[3], samara_body_state *s, samara_kinematics *k)
{
	memset(s, 0, sizeof(*s));
	s->t = t;
	samara_orientation_from_angles(heading, coning, pitch, s->R);
	for (int i = 0; i < 3; i++) {
		s->x[i] = x ? x[i] : 0.0;
		s->omega[i] = s->R[3 * 2 + i] * spin; /* R^T (0, 0, spin): the third row of R */
	}
	s->u[2] = -sink;
	samara_kinematics_of(s, k);
}

int stub_mkdir(const char *path)
{
	char buf[4096];
	snprintf(buf, sizeof(buf), "%s", path);
	for (char *p = buf + 1; *p; p++)
		if (*p == '/') {
			*p = 0;
			if (mkdir(buf, 0777) != 0 && errno != EEXIST)
				return -1;
			*p = '/';
		}
	return mkdir(buf, 0777) != 0 && errno != EEXIST ? -1 : 0;
}

char *stub_read_file(const char *path, size_t *size)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 65536, n = 0;
	char *buf = malloc(cap + 1);
	size_t got;
	while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
		n += got;
		if (n == cap) {
			char *p = realloc(buf, 2 * cap + 1);
			if (!p) {
				free(buf);
				buf = NULL;
				break;
			}
			buf = p;
			cap *= 2;
		}
	}
	fclose(f);
	if (buf)
		buf[n] = 0;
	if (size)
		*size = n;
	return buf;
}
