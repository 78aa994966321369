/*
 * stub_host.h: what the writer tests share beside the stub host of test_host.h: a writer's setup, a
 * memory blob for save/restore, a builder of synthetic body states from the samara angles, and small
 * file helpers.
 */
#ifndef SAMARA_TEST_STUB_HOST_H
#define SAMARA_TEST_STUB_HOST_H

#include <stddef.h>

#include "samara/plugin.h"
#include "test_host.h"

/* A setup for a writer: dt, steps, output_dir; the other pointers are NULL. */
samara_setup stub_setup(const test_host *h, const char *section, double dt, long steps, const char *dir);

typedef struct stub_blob {
	samara_blob blob;
	unsigned char *data;
	size_t size, cap, pos;
} stub_blob;

/* An empty growable memory stream; stub_blob_free releases it. */
void stub_blob_init(stub_blob *b);
void stub_blob_rewind(stub_blob *b);
void stub_blob_free(stub_blob *b);

/*
 * A body state at time t with the given samara angles (rad), spin about the vertical (rad/s),
 * sinking velocity (m/s) and centre-of-mass position; kinematics filled from it by libsamara.
 */
void stub_state(double t, double heading, double coning, double pitch, double spin, double sink,
		const double x[3], samara_body_state *s, samara_kinematics *k);

/* Make a directory (and its parents); returns 0 on success. */
int stub_mkdir(const char *path);

/* The whole content of a file, malloc'ed and NUL-terminated, or NULL. */
char *stub_read_file(const char *path, size_t *size);

#endif
