#pragma once
// Linux SocketCAN backend: one non-blocking CAN_RAW socket bound to one interface.
// - CAN_RAW_FILTER from the configured id list: the loop never wakes for foreign traffic.
// - CAN_RAW_ERR_FILTER: bus-off and controller problems arrive as error frames and are counted.
// - SO_TIMESTAMP: each frame carries the kernel's receive time, converted to CLOCK_MONOTONIC us.
// - SO_RXQ_OVFL: frames the kernel dropped because we read too slowly are counted.
// - send never blocks: ENOBUFS (TX queue full) and EAGAIN are counted, the frame dropped.
// - ENETDOWN / ENODEV close the socket; send()/receive() reopen it with exponential
//   backoff scheduled at absolute times from the clock, one non-blocking attempt per
//   due time, so the caller's loop keeps its period while the link is down.
// One thread (the control loop) owns an instance; there is no locking inside.
// No heap: open() and the frame path use only the object and the stack.
#include <cstddef>
#include <cstdint>

#include "boomrt/can/frame.hpp"
#include "boomrt/hal/can_bus.hpp"
#include "boomrt/hal/can_filter.hpp"
#include "boomrt/hal/clock.hpp"
#include "boomrt/hal/error_frame.hpp"

namespace boomrt::hal {

struct SocketCanConfig {
  CanFilterList filters;                        // empty: accept nothing but error frames
  std::uint32_t error_mask = err::kDefaultMask;
  std::uint64_t reopen_backoff_min_us = 10'000;
  std::uint64_t reopen_backoff_max_us = 1'000'000;
  std::size_t max_frames_per_receive = 256;      // bounds one drain's work
  int send_buffer_bytes = 0;                     // SO_SNDBUF; 0 keeps the kernel default
  int receive_buffer_bytes = 0;                  // SO_RCVBUF; 0 keeps the kernel default
};

class SocketCanBus final : public CanBus {
 public:
  static constexpr std::size_t kInterfaceNameCapacity = 16;  // IFNAMSIZ, terminator included

  explicit SocketCanBus(const Clock& clock) noexcept : clock_(clock) {}
  ~SocketCanBus() override;

  // Checks the name's length (kNameTooLong: never truncated), resolves the
  // interface, opens and binds the socket. kLinkDown means the interface exists but
  // is down: the bus keeps the configuration and comes up by itself when it does.
  CanStatus open(const char* interface_name, const SocketCanConfig& config) noexcept;
  void close() noexcept;

  CanStatus send(const can::Frame& frame) noexcept override;
  CanStatus receive(FrameSpan out, std::size_t& count) noexcept override;
  using CanBus::receive;
  const CanCounters& counters() const noexcept override { return counters_; }
  bool link_up() const noexcept override { return fd_ >= 0; }
  bool bus_off() const noexcept override { return bus_off_; }

  // Lets the link recover without traffic: a due reopen attempt is made. Cheap
  // when the link is up. send() and receive() call it themselves.
  void service() noexcept;

  bool configured() const noexcept { return configured_; }
  int last_errno() const noexcept { return last_errno_; }
  std::uint64_t next_reopen_us() const noexcept { return next_reopen_us_; }
  const char* interface_name() const noexcept { return name_; }

  // Checks that name fits IFNAMSIZ with its terminator; kOk, kInvalidArgument
  // (null or empty) or kNameTooLong.
  static CanStatus check_interface_name(const char* name) noexcept;

 private:
  CanStatus open_socket() noexcept;
  void link_lost(int error_number) noexcept;

  const Clock& clock_;
  SocketCanConfig config_{};
  char name_[kInterfaceNameCapacity] = {};
  int fd_ = -1;
  bool configured_ = false;
  bool was_up_ = false;
  bool bus_off_ = false;
  int last_errno_ = 0;
  std::uint32_t kernel_drops_seen_ = 0;  // SO_RXQ_OVFL is cumulative per socket
  std::uint64_t backoff_us_ = 0;
  std::uint64_t next_reopen_us_ = 0;
  CanCounters counters_{};
};

}  // namespace boomrt::hal
