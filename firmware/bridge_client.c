/* edflow-bridge-client: drives the virtual camera's AXI4-Lite bus through
 * the socket bridge (docs/bridge.md) from the command line or a pipe.
 *
 *   edflow-bridge-client [-H HOST] -p PORT REQUEST...   each REQUEST one
 *       protocol line, e.g. "r 0x43C5003C" "w 0x43C50010 0x504"
 *   edflow-bridge-client -p PORT < requests.txt         lines from stdin
 *
 * Prints one answer line per request; exits 1 if any answer is "err". */
#define _POSIX_C_SOURCE 200112L
#include <arpa/inet.h>
#include <netdb.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

static int connect_to(const char* host, const char* port) {
  struct addrinfo hints, *res, *p;
  int fd = -1;
  memset(&hints, 0, sizeof hints);
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  if (getaddrinfo(host, port, &hints, &res) != 0) return -1;
  for (p = res; p && fd < 0; p = p->ai_next) {
    fd = socket(p->ai_family, p->ai_socktype, p->ai_protocol);
    if (fd >= 0 && connect(fd, p->ai_addr, p->ai_addrlen) != 0) {
      close(fd);
      fd = -1;
    }
  }
  freeaddrinfo(res);
  return fd;
}

/* Sends one request line and prints the answer line; 1 if it was an error. */
static int request(FILE* conn, const char* line) {
  char answer[256];
  fprintf(conn, "%s\n", line);
  fflush(conn);
  if (!fgets(answer, sizeof answer, conn)) {
    fprintf(stderr, "edflow-bridge-client: connection closed\n");
    exit(2);
  }
  fputs(answer, stdout);
  return strncmp(answer, "err", 3) == 0;
}

int main(int argc, char** argv) {
  const char* host = "127.0.0.1";
  const char* port = NULL;
  int i = 1, failed = 0, fd;
  FILE* conn;
  char line[256];
  for (; i + 1 < argc && argv[i][0] == '-'; i += 2) {
    if (strcmp(argv[i], "-p") == 0) port = argv[i + 1];
    else if (strcmp(argv[i], "-H") == 0) host = argv[i + 1];
    else break;
  }
  if (!port) {
    fprintf(stderr, "usage: edflow-bridge-client [-H HOST] -p PORT [REQUEST...]\n");
    return 2;
  }
  fd = connect_to(host, port);
  if (fd < 0) {
    fprintf(stderr, "edflow-bridge-client: cannot connect to %s:%s\n", host, port);
    return 2;
  }
  conn = fdopen(fd, "r+");
  if (i < argc) {
    for (; i < argc; ++i) failed |= request(conn, argv[i]);
  } else {
    while (fgets(line, sizeof line, stdin)) {
      line[strcspn(line, "\r\n")] = '\0';
      if (line[0] != '\0' && line[0] != '#') failed |= request(conn, line);
    }
  }
  fprintf(conn, "q\n");
  fclose(conn);
  return failed;
}
