#pragma once
// An in-process CAN bus for lockstep simulation and unit tests: several nodes on
// one wire, each with its own filters and a fixed-capacity receive ring. A frame
// sent by one node is stamped with the bus clock and lands at once in every other
// node whose filter accepts it (like the kernel's CAN_RAW_FILTER). Single-threaded
// by design: the simulator steps plant, bus and controller in one thread.
// No heap: all storage is inside the objects.
#include <array>
#include <cstddef>
#include <cstdint>

#include "boomrt/can/frame.hpp"
#include "boomrt/hal/bus_monitor.hpp"
#include "boomrt/hal/can_bus.hpp"
#include "boomrt/hal/can_filter.hpp"
#include "boomrt/hal/clock.hpp"
#include "boomrt/hal/error_frame.hpp"

namespace boomrt::hal {

class InProcessNode;

class InProcessBus {
 public:
  static constexpr std::size_t kMaxNodes = 8;

  explicit InProcessBus(const Clock& clock) noexcept : clock_(clock) {}
  InProcessBus(const InProcessBus&) = delete;
  InProcessBus& operator=(const InProcessBus&) = delete;

  // Fault injection: a down link refuses sends (kLinkDown) and delivers nothing.
  void set_link_up(bool up) noexcept { link_up_ = up; }
  bool link_up() const noexcept { return link_up_; }

  // A frame from outside every node (foreign traffic, error frames from the
  // controller): offered to every node's filter.
  void inject(const can::Frame& frame) noexcept { deliver(frame, nullptr); }

  // Every frame on the wire (not those a down link refuses) also goes to `monitor`
  // (nullptr: none); the monitor outlives the bus or is removed first.
  void set_monitor(BusMonitor* monitor) noexcept { monitor_ = monitor; }

  std::size_t node_count() const noexcept { return node_count_; }
  std::uint64_t frames_on_wire() const noexcept { return frames_on_wire_; }

 private:
  friend class InProcessNode;
  bool attach(InProcessNode* node) noexcept;
  void detach(InProcessNode* node) noexcept;
  void deliver(const can::Frame& frame, const InProcessNode* sender) noexcept;

  const Clock& clock_;
  std::array<InProcessNode*, kMaxNodes> nodes_{};
  std::size_t node_count_ = 0;
  std::uint64_t frames_on_wire_ = 0;
  bool link_up_ = true;
  BusMonitor* monitor_ = nullptr;
};

class InProcessNode final : public CanBus {
 public:
  static constexpr std::size_t kRxDepth = 64;
  static constexpr std::uint64_t kUnlimitedTx = ~std::uint64_t{0};

  // Attaches to bus; attach_status() is kBusFull when the bus has no free slot,
  // and such a node refuses every call with kNotOpen.
  InProcessNode(InProcessBus& bus, const CanFilterList& filters,
                std::uint32_t error_mask = err::kDefaultMask) noexcept;
  ~InProcessNode() override;

  CanStatus attach_status() const noexcept { return attach_status_; }
  const CanFilterList& filters() const noexcept { return filters_; }

  CanStatus send(const can::Frame& frame) noexcept override;
  CanStatus receive(FrameSpan out, std::size_t& count) noexcept override;
  using CanBus::receive;
  const CanCounters& counters() const noexcept override { return counters_; }
  bool link_up() const noexcept override { return bus_.link_up(); }
  bool bus_off() const noexcept override { return bus_off_; }

  // Fault injection: the next `frames` sends succeed, later ones fail with kNoBuffer
  // (a full TX queue) until the quota is raised again.
  void set_tx_quota(std::uint64_t frames) noexcept { tx_quota_ = frames; }
  std::size_t rx_queued() const noexcept { return rx_size_; }

 private:
  friend class InProcessBus;
  void accept_from_wire(const can::Frame& frame) noexcept;

  InProcessBus& bus_;
  CanFilterList filters_;
  std::uint32_t error_mask_;
  CanStatus attach_status_ = CanStatus::kOk;
  std::array<can::Frame, kRxDepth> rx_ring_{};
  std::size_t rx_head_ = 0;  // oldest
  std::size_t rx_size_ = 0;
  std::uint64_t tx_quota_ = kUnlimitedTx;
  CanCounters counters_{};
  bool bus_off_ = false;
};

}  // namespace boomrt::hal
