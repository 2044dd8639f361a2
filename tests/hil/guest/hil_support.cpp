#include "hil_support.hpp"

#include <errno.h>
#include <fcntl.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <linux/netlink.h>
#include <linux/pkt_sched.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <signal.h>
#include <spawn.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>

extern char** environ;

namespace boomrt::hil {

bool Report::check(bool ok, const std::string& what) {
  ++checks_;
  if (!ok) failures_.push_back(what);
  return ok;
}

std::string fmt(const char* format, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, format);
  std::vsnprintf(buf, sizeof(buf), format, ap);
  va_end(ap);
  return buf;
}

std::uint64_t mono_us() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000ULL + static_cast<std::uint64_t>(ts.tv_nsec) / 1000ULL;
}

void sleep_us(std::uint64_t us) {
  timespec ts{static_cast<time_t>(us / 1000000U), static_cast<long>((us % 1000000U) * 1000U)};
  while (nanosleep(&ts, &ts) != 0 && errno == EINTR) {
  }
}

RawPeer::RawPeer(const char* ifname, bool receive_all) {
  fd_ = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK, CAN_RAW);
  if (fd_ < 0) return;
  if (!receive_all) setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, nullptr, 0);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(if_nametoindex(ifname));
  int rcvbuf = 4 << 20;
  setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof(rcvbuf));
  if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    close(fd_);
    fd_ = -1;
  }
}

RawPeer::~RawPeer() {
  if (fd_ >= 0) close(fd_);
}

bool RawPeer::send_raw(const can_frame& cf) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    if (write(fd_, &cf, sizeof(cf)) == static_cast<ssize_t>(sizeof(cf))) return true;
    if (errno != ENOBUFS && errno != EAGAIN && errno != ENETDOWN) return false;
    sleep_us(1000);  // the peer is a test tool: it may wait, the HAL never does
  }
  return false;
}

bool RawPeer::send(const can::Frame& f) {
  can_frame cf{};
  cf.can_id = f.id | (f.extended() ? CAN_EFF_FLAG : 0U) | (f.remote() ? CAN_RTR_FLAG : 0U);
  cf.len = f.dlc;
  std::memcpy(cf.data, f.data.data(), 8);
  return send_raw(cf);
}

bool RawPeer::send_error(std::uint32_t classes, std::uint8_t detail1) {
  can_frame cf{};
  cf.can_id = CAN_ERR_FLAG | classes;
  cf.len = CAN_ERR_DLC;
  cf.data[1] = detail1;
  return send_raw(cf);
}

int RawPeer::drain(std::vector<can_frame>* out) {
  int n = 0;
  can_frame cf{};
  while (true) {
    const ssize_t r = read(fd_, &cf, sizeof(cf));
    if (r != static_cast<ssize_t>(sizeof(cf))) {
      if (r < 0 && errno == ENETDOWN) continue;  // reported once after a down/up
      break;
    }
    ++n;
    if (out != nullptr) out->push_back(cf);
  }
  return n;
}

bool set_link(const char* ifname, bool up) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  ifreq ifr{};
  std::snprintf(ifr.ifr_name, sizeof(ifr.ifr_name), "%s", ifname);
  bool ok = ioctl(fd, SIOCGIFFLAGS, &ifr) == 0;
  if (ok) {
    if (up) {
      ifr.ifr_flags = static_cast<short>(ifr.ifr_flags | IFF_UP);
    } else {
      ifr.ifr_flags = static_cast<short>(ifr.ifr_flags & ~IFF_UP);
    }
    ok = ioctl(fd, SIOCSIFFLAGS, &ifr) == 0;
  }
  close(fd);
  return ok;
}

bool set_txqueuelen(const char* ifname, int len) {
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  ifreq ifr{};
  std::snprintf(ifr.ifr_name, sizeof(ifr.ifr_name), "%s", ifname);
  ifr.ifr_qlen = len;
  const bool ok = ioctl(fd, SIOCSIFTXQLEN, &ifr) == 0;
  close(fd);
  return ok;
}

// The kernel's netlink macros (NLMSG_DATA, RTA_DATA, NLMSG_HDRLEN) are C casts.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
namespace {
// One rtnetlink request with an ack; true when the kernel acked with error 0.
bool qdisc_request(const char* ifname, std::uint16_t type, std::uint16_t flags, bool with_pfifo,
                   std::uint32_t limit) {
  const int fd = socket(AF_NETLINK, SOCK_RAW, NETLINK_ROUTE);
  if (fd < 0) return false;
  alignas(nlmsghdr) unsigned char buf[256] = {};
  auto* nh = reinterpret_cast<nlmsghdr*>(buf);
  nh->nlmsg_len = NLMSG_LENGTH(sizeof(tcmsg));
  nh->nlmsg_type = type;
  nh->nlmsg_flags = static_cast<std::uint16_t>(NLM_F_REQUEST | NLM_F_ACK | flags);
  auto* tc = reinterpret_cast<tcmsg*>(NLMSG_DATA(nh));
  tc->tcm_family = AF_UNSPEC;
  tc->tcm_ifindex = static_cast<int>(if_nametoindex(ifname));
  tc->tcm_parent = TC_H_ROOT;
  tc->tcm_handle = 0x10000U;  // 1:
  auto add_attr = [&](std::uint16_t atype, const void* data, std::size_t len) {
    auto* rta = reinterpret_cast<rtattr*>(buf + NLMSG_ALIGN(nh->nlmsg_len));
    rta->rta_type = atype;
    rta->rta_len = static_cast<std::uint16_t>(RTA_LENGTH(len));
    std::memcpy(RTA_DATA(rta), data, len);
    nh->nlmsg_len = NLMSG_ALIGN(nh->nlmsg_len) + RTA_ALIGN(rta->rta_len);
  };
  if (with_pfifo) {
    add_attr(TCA_KIND, "pfifo", 6);
    tc_fifo_qopt opt{};
    opt.limit = limit;
    add_attr(TCA_OPTIONS, &opt, sizeof(opt));
  }
  sockaddr_nl sa{};
  sa.nl_family = AF_NETLINK;
  bool ok = sendto(fd, buf, nh->nlmsg_len, 0, reinterpret_cast<sockaddr*>(&sa), sizeof(sa)) >= 0;
  if (ok) {
    alignas(nlmsghdr) unsigned char reply[1024];
    const ssize_t r = recv(fd, reply, sizeof(reply), 0);
    const auto* rh = reinterpret_cast<const nlmsghdr*>(reply);
    ok = r >= static_cast<ssize_t>(NLMSG_LENGTH(sizeof(nlmsgerr))) && rh->nlmsg_type == NLMSG_ERROR &&
         reinterpret_cast<const nlmsgerr*>(NLMSG_DATA(rh))->error == 0;
    if (!ok && r > 0 && rh->nlmsg_type == NLMSG_ERROR) {
      std::fprintf(stderr, "qdisc request: %s\n", std::strerror(-reinterpret_cast<const nlmsgerr*>(NLMSG_DATA(rh))->error));
    }
  }
  close(fd);
  return ok;
}
}  // namespace
#pragma GCC diagnostic pop

bool add_pfifo_root(const char* ifname, std::uint32_t limit) {
  return qdisc_request(ifname, RTM_NEWQDISC, NLM_F_CREATE | NLM_F_REPLACE, true, limit);
}

bool del_root_qdisc(const char* ifname) { return qdisc_request(ifname, RTM_DELQDISC, 0, false, 0); }

pid_t spawn(const std::vector<std::string>& argv, const char* out_path) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out_path != nullptr ? out_path : "/dev/null",
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

bool stop(pid_t pid, int signal_number) {
  if (pid <= 0) return false;
  kill(pid, signal_number);
  int status = 0;
  return waitpid(pid, &status, 0) == pid;
}

bool wait_exit(pid_t pid, int timeout_ms) {
  for (int i = 0; i < timeout_ms; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return true;
    sleep_us(1000);
  }
  return false;
}

int wait_status(pid_t pid, int timeout_ms) {
  for (int i = 0; i < timeout_ms; ++i) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    sleep_us(1000);
  }
  stop(pid, SIGKILL);
  return -1;
}

}  // namespace boomrt::hil
