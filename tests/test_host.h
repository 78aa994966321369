/*
 * test_host.h: a samara_host for driving a plugin's ops directly in a test, without the core's
 * configuration. The getters return the value set with test_host_set, else the default of the
 * option table the host serves (the plugin's own); log lines and errors are printed and counted, and
 * the last error is kept for the test to read. Sections are ignored: one host serves one table.
 */
#ifndef SAMARA_TEST_HOST_H
#define SAMARA_TEST_HOST_H

#include "samara/plugin.h"

#define TEST_HOST_MAX_SET 32

typedef struct test_host {
	samara_host host;
	const samara_option *options; /* the table served: the getters' defaults (borrowed) */
	const char *keys[TEST_HOST_MAX_SET], *values[TEST_HOST_MAX_SET]; /* overrides, INI text */
	int n_set;
	char last_error[1024];
	int errors;   /* host->error calls, and getter calls the table cannot answer */
	int bad_keys; /* of those, getter calls for undeclared keys or values that are not a choice */
	int warnings; /* log calls at SAMARA_LOG_WARNING or above */
	int quiet;    /* 1: do not print log lines */
	int log_level; /* print only log lines at this level or above (SAMARA_LOG_DEBUG: all) */
} test_host;

/* A host serving options (a NULL-key terminated table). */
void test_host_init(test_host *h, const samara_option *options);

/* Overrides one key with INI text (strings borrowed; they must outlive the host). A second call for
 * the same key replaces the first. */
void test_host_set(test_host *h, const char *key, const char *value);

#endif
