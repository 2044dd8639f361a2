/* fm-act: the fault-matrix harness's hand on the guest, for the faults the plant
 * cannot inject itself (bus down, a stalled ECU). It finds the plant's t = 0 on the
 * bus (the first frame from the boom's sensor node, source address 0x81, which the
 * plant sends in its period 0) and then performs each action at its scenario time on
 * CLOCK_MONOTONIC, printing when it actually did (relative to t = 0), so the judge
 * can use the real times rather than the planned ones.
 *
 * usage: fm-act IFACE ACTION...
 *   ACTION = T:down | T:up | T:stop:PID | T:cont:PID      (T in seconds after t = 0)
 * Exit 0 when every action was done, 1 on a failed action, 2 on bad arguments,
 * 3 when no boom frame arrived within 60 s. Plain C and static: the guest has no
 * libstdc++ for a harness tool.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <linux/can.h>
#include <net/if.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#define BOOM_SENSOR_SA 0x81u
#define MAX_ACTIONS 64

struct action {
  double t_s;
  char what[8];
  int pid;
};

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void sleep_until_s(double t) {
  struct timespec ts;
  ts.tv_sec = (time_t)t;
  ts.tv_nsec = (long)((t - (double)ts.tv_sec) * 1e9);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
  }
}

/* ip link set IFACE up|down, by ioctl (no fork: a fork under TCG costs milliseconds). */
static int set_link(const char* iface, int up) {
  int fd = socket(AF_INET, SOCK_DGRAM, 0);
  struct ifreq ifr;
  int rc = -1;
  if (fd < 0) return -1;
  memset(&ifr, 0, sizeof ifr);
  strncpy(ifr.ifr_name, iface, IFNAMSIZ - 1);
  if (ioctl(fd, SIOCGIFFLAGS, &ifr) == 0) {
    if (up) ifr.ifr_flags |= IFF_UP;
    else ifr.ifr_flags &= ~IFF_UP;
    rc = ioctl(fd, SIOCSIFFLAGS, &ifr);
  }
  close(fd);
  return rc;
}

static int parse_action(const char* text, struct action* a) {
  char what[8] = {0};
  int pid = 0;
  char* end = NULL;
  a->t_s = strtod(text, &end);
  if (end == text || *end != ':' || !(a->t_s >= 0)) return 0;
  if (sscanf(end + 1, "%7[a-z]:%d", what, &pid) < 1) return 0;
  if (strcmp(what, "down") != 0 && strcmp(what, "up") != 0 && strcmp(what, "stop") != 0 &&
      strcmp(what, "cont") != 0)
    return 0;
  if ((strcmp(what, "stop") == 0 || strcmp(what, "cont") == 0) && pid <= 1) return 0;
  strcpy(a->what, what);
  a->pid = pid;
  return 1;
}

/* Waits for the first frame from the boom's sensor node: its receive time is t = 0. */
static int wait_for_t0(const char* iface, double* t0) {
  int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  struct sockaddr_can addr;
  struct can_frame f;
  double give_up = now_s() + 60.0;
  if (fd < 0) return 0;
  memset(&addr, 0, sizeof addr);
  addr.can_family = AF_CAN;
  addr.can_ifindex = (int)if_nametoindex(iface);
  if (addr.can_ifindex == 0 || bind(fd, (struct sockaddr*)&addr, sizeof addr) != 0) {
    close(fd);
    return 0;
  }
  while (now_s() < give_up) {
    struct pollfd p = {fd, POLLIN, 0};
    if (poll(&p, 1, 1000) <= 0) continue;
    if (read(fd, &f, sizeof f) != (ssize_t)sizeof f) continue;
    if ((f.can_id & CAN_EFF_FLAG) && (f.can_id & 0xFFu) == BOOM_SENSOR_SA) {
      *t0 = now_s();
      close(fd);
      return 1;
    }
  }
  close(fd);
  return 0;
}

int main(int argc, char** argv) {
  struct action actions[MAX_ACTIONS];
  int n = 0, failed = 0;
  double t0 = 0;
  if (argc < 3 || argc - 2 > MAX_ACTIONS) {
    fprintf(stderr, "usage: fm-act IFACE T:down|T:up|T:stop:PID|T:cont:PID ...\n");
    return 2;
  }
  for (int i = 2; i < argc; ++i) {
    if (!parse_action(argv[i], &actions[n])) {
      fprintf(stderr, "fm-act: bad action '%s' (T:down, T:up, T:stop:PID, T:cont:PID)\n", argv[i]);
      return 2;
    }
    if (n > 0 && actions[n].t_s < actions[n - 1].t_s) {
      fprintf(stderr, "fm-act: action '%s' is before the previous one\n", argv[i]);
      return 2;
    }
    ++n;
  }
  if (!wait_for_t0(argv[1], &t0)) {
    fprintf(stderr, "fm-act: no frame from the boom (SA 0x%02x) on %s within 60 s\n", BOOM_SENSOR_SA, argv[1]);
    return 3;
  }
  for (int i = 0; i < n; ++i) {
    const struct action* a = &actions[i];
    int rc;
    sleep_until_s(t0 + a->t_s);
    const double done_mono = now_s();
    const double done_at = done_mono - t0;
    if (strcmp(a->what, "down") == 0) rc = set_link(argv[1], 0);
    else if (strcmp(a->what, "up") == 0) rc = set_link(argv[1], 1);
    else rc = kill(a->pid, strcmp(a->what, "stop") == 0 ? SIGSTOP : SIGCONT);
    if (rc != 0) {
      fprintf(stderr, "fm-act: %s at %.3f s failed: %s\n", a->what, a->t_s, strerror(errno));
      failed = 1;
    }
    /* mono: CLOCK_MONOTONIC, the clock of boomrt-ecu's loop and of its transition log. */
    printf("FM_ACT %s planned=%.4f done=%.4f mono=%.6f\n", a->what, a->t_s, done_at, done_mono);
    fflush(stdout);
  }
  return failed;
}
