/* LCM's tcpq:// server probed with one connection (tcpq_probe.h). */
#include "tcpq_probe.h"

#include <errno.h>
#include <netdb.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

int tcpq_probe(const char *url, char *why, size_t n) {
  if (strncmp(url, "tcpq://", 7) != 0) return 0;
  char host[256] = "127.0.0.1", port[16] = "7700";
  const char *net = url + 7, *end = strchr(net, '?');
  size_t len = end ? (size_t)(end - net) : strlen(net);
  const char *colon = memchr(net, ':', len);
  size_t hlen = colon ? (size_t)(colon - net) : len;
  if (hlen >= sizeof host || (colon && (size_t)(net + len - colon - 1) >= sizeof port)) {
    snprintf(why, n, "%.*s: address too long", (int)(len > 300 ? 300 : len), net);
    return -1;
  }
  if (hlen) memcpy(host, net, hlen), host[hlen] = '\0';
  if (colon && net + len > colon + 1) {
    memcpy(port, colon + 1, (size_t)(net + len - colon - 1));
    port[net + len - colon - 1] = '\0';
  }
  struct addrinfo hints, *ai = NULL;
  memset(&hints, 0, sizeof hints);
  hints.ai_family = AF_INET; /* LCM's provider speaks IPv4 only */
  hints.ai_socktype = SOCK_STREAM;
  int rc = getaddrinfo(host, port, &hints, &ai);
  if (rc != 0) {
    snprintf(why, n, "%s:%s: %s", host, port, gai_strerror(rc));
    return -1;
  }
  int fd = socket(ai->ai_family, ai->ai_socktype, ai->ai_protocol);
  int ok = fd >= 0 && connect(fd, ai->ai_addr, ai->ai_addrlen) == 0;
  int e = errno;
  if (fd >= 0) close(fd);
  freeaddrinfo(ai);
  if (ok) return 0;
  snprintf(why, n, "%s:%s: %s", host, port, strerror(e));
  return -1;
}
