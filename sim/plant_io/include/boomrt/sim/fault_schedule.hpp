#pragma once
// Up to kMaxFaultWindows checked fault windows, asked by kind and absolute time.
// Fixed size, no heap.
#include <array>
#include <cstddef>
#include <cstdint>

#include "boomrt/sim/fault_window.hpp"

namespace boomrt::sim {

constexpr std::size_t kMaxFaultWindows = 16;

class FaultSchedule {
 public:
  // false when full or when the window fails check_fault_window(w, joint_count).
  bool add(const FaultWindow& w, int joint_count) {
    if (count_ >= kMaxFaultWindows) return false;
    if (check_fault_window(w, joint_count) != FaultWindowError::kOk) return false;
    windows_[count_++] = w;
    return true;
  }

  void clear() { count_ = 0; }

  // The first window of this kind active at now_us (in the order added), or nullptr.
  const FaultWindow* active(FaultKind k, std::uint64_t now_us) const {
    for (std::size_t i = 0; i < count_; ++i) {
      if (windows_[i].kind == k && windows_[i].active(now_us)) return &windows_[i];
    }
    return nullptr;
  }

  bool any_active(std::uint64_t now_us) const {
    for (std::size_t i = 0; i < count_; ++i) {
      if (windows_[i].active(now_us)) return true;
    }
    return false;
  }

  std::size_t size() const { return count_; }
  const FaultWindow& operator[](std::size_t i) const { return windows_[i]; }

 private:
  std::array<FaultWindow, kMaxFaultWindows> windows_{};
  std::size_t count_ = 0;
};

}  // namespace boomrt::sim
