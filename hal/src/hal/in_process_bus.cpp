#include "boomrt/hal/in_process_bus.hpp"
#include "boomrt/hal/rx_sorting.hpp"

namespace boomrt::hal {

bool InProcessBus::attach(InProcessNode* node) noexcept {
  if (node_count_ >= kMaxNodes) return false;
  nodes_[node_count_++] = node;
  return true;
}

void InProcessBus::detach(InProcessNode* node) noexcept {
  for (std::size_t i = 0; i < node_count_; ++i) {
    if (nodes_[i] == node) {
      nodes_[i] = nodes_[node_count_ - 1];
      nodes_[--node_count_] = nullptr;
      return;
    }
  }
}

void InProcessBus::deliver(const can::Frame& frame, const InProcessNode* sender) noexcept {
  if (!link_up_) return;
  ++frames_on_wire_;
  can::Frame stamped = frame;
  stamped.timestamp_us = clock_.now_us();
  if (monitor_ != nullptr) monitor_->on_wire(stamped);
  for (std::size_t i = 0; i < node_count_; ++i) {
    // Like CAN_RAW's default: a node does not receive its own frames.
    if (nodes_[i] != sender) nodes_[i]->accept_from_wire(stamped);
  }
}

InProcessNode::InProcessNode(InProcessBus& bus, const CanFilterList& filters,
                             std::uint32_t error_mask) noexcept
    : bus_(bus), filters_(filters), error_mask_(error_mask & err::kAllClasses) {
  if (!bus_.attach(this)) attach_status_ = CanStatus::kBusFull;
}

InProcessNode::~InProcessNode() {
  if (attach_status_ == CanStatus::kOk) bus_.detach(this);
}

CanStatus InProcessNode::send(const can::Frame& frame) noexcept {
  if (attach_status_ != CanStatus::kOk) return CanStatus::kNotOpen;
  if (!valid_for_send(frame)) {
    ++counters_.tx_invalid_frame;
    return CanStatus::kInvalidFrame;
  }
  if (!bus_.link_up()) {
    ++counters_.tx_link_down;
    return CanStatus::kLinkDown;
  }
  if (tx_quota_ == 0U) {
    ++counters_.tx_no_buffer;
    return CanStatus::kNoBuffer;
  }
  if (tx_quota_ != kUnlimitedTx) --tx_quota_;
  ++counters_.tx_frames;
  bus_.deliver(frame, this);
  return CanStatus::kOk;
}

void InProcessNode::accept_from_wire(const can::Frame& frame) noexcept {
  // The kernel's filter stage: foreign ids and unrequested error classes never queue.
  if (frame.error()) {
    if ((frame.id & error_mask_) == 0U) return;
  } else if (filters_.match(frame) == nullptr) {
    return;
  }
  if (rx_size_ == kRxDepth) {
    ++counters_.rx_queue_overflow;  // the newest is lost, as when a socket's rcvbuf is full
    return;
  }
  rx_ring_[(rx_head_ + rx_size_) % kRxDepth] = frame;
  ++rx_size_;
}

CanStatus InProcessNode::receive(FrameSpan out, std::size_t& count) noexcept {
  count = 0;
  if (attach_status_ != CanStatus::kOk) return CanStatus::kNotOpen;
  if (out.data == nullptr && out.capacity != 0U) return CanStatus::kInvalidArgument;
  while (rx_size_ > 0U) {
    if (count >= out.capacity) {
      ++counters_.rx_buffer_full;  // the rest stays queued for the next call
      break;
    }
    const can::Frame frame = rx_ring_[rx_head_];
    rx_head_ = (rx_head_ + 1U) % kRxDepth;
    --rx_size_;
    sort_received(filters_, frame, out, count, counters_, bus_off_);
  }
  if (!bus_.link_up()) return CanStatus::kLinkDown;
  return CanStatus::kOk;
}

}  // namespace boomrt::hal
