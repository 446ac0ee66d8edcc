/* Whether an LCM tcpq:// URL's server answers, before LCM is asked: LCM's
 * tcpq provider prints three lines of its own on standard error when it
 * cannot connect (and Debian's 1.3.1 then returns a provider that fails
 * every publish, printing them again), where a tool owes its user one. */
#ifndef SKOG_TCPQ_PROBE_H
#define SKOG_TCPQ_PROBE_H

#include <stddef.h>

/* 0 when url is not tcpq:// or its server accepts a connection (closed
 * again at once); -1 with why[] saying what failed ("127.0.0.1:1:
 * Connection refused"). The address is LCM's: tcpq://HOST[:PORT][?...],
 * HOST 127.0.0.1 and PORT 7700 when left out. */
int tcpq_probe(const char *url, char *why, size_t n);

#endif
