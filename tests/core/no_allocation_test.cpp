// Every core boom algorithm, called 100,000 times with changing inputs, makes no
// heap allocation: counted by the global allocation hooks and forbidden to Eigen.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "boom_fixtures.hpp"

namespace boomrt::test {
namespace {

constexpr int kCalls = 100000;

class NoAllocation : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = make(default_boom_params());
    q_ << 0.1, 0.4, 0.3, 0.5, 0.2;
    qd_ << 0.2, -0.1, 0.3, 0.1, -0.2;
    qdd_ << 0.5, 0.2, -0.4, 0.3, 0.1;
  }
  // A different state each call, so nothing can be hoisted out of the loop.
  void vary(int k) { q_[k % 5] += 1e-7; }

  Model<double, 5> model_;
  Data<double, 5> data_;
  VecN<double, 5> q_, qd_, qdd_;
  double sink_ = 0;
};

#define BOOMRT_EXPECT_NO_ALLOCATION(body)          \
  do {                                             \
    AllocationScope scope;                         \
    for (int k = 0; k < kCalls; ++k) {             \
      vary(k);                                     \
      body;                                        \
    }                                              \
    EXPECT_EQ(scope.allocations(), 0u) << #body;   \
  } while (0)

TEST_F(NoAllocation, RneaAndBothWrenches) {
  BOOMRT_EXPECT_NO_ALLOCATION({
    sink_ += rnea(model_, data_, q_, qd_, qdd_)[1];
    sink_ += cg_wrench(model_, mount_wrench(data_)).moment_Nm.y();
  });
  EXPECT_NE(sink_, 0.0);
}

TEST_F(NoAllocation, RneaOnAMovingBase) {
  BaseMotion<double> base;
  base.omega_radps << 0.1, 0.2, 0.05;
  base.accel_mps2 << 1.0, 0.5, 0.0;
  BOOMRT_EXPECT_NO_ALLOCATION(sink_ += rnea(model_, data_, q_, qd_, qdd_, base)[2]);
}

TEST_F(NoAllocation, ForwardKinematics) {
  BOOMRT_EXPECT_NO_ALLOCATION({
    forward_kinematics(model_, data_, q_);
    sink_ += data_.p0_tool_m.x();
  });
}

TEST_F(NoAllocation, GravityAndCoriolisTorques) {
  BOOMRT_EXPECT_NO_ALLOCATION({
    sink_ += gravity_torques(model_, data_, q_)[1];
    sink_ += coriolis_torques(model_, data_, q_, qd_)[0];
  });
}

TEST_F(NoAllocation, MassMatrix) { BOOMRT_EXPECT_NO_ALLOCATION(sink_ += mass_matrix(model_, data_, q_)(1, 1)); }

TEST_F(NoAllocation, CoriolisMatrix) {
  BOOMRT_EXPECT_NO_ALLOCATION(sink_ += coriolis_matrix(model_, data_, q_, qd_)(0, 1));
}

TEST_F(NoAllocation, ForwardDynamics) {
  const VecN<double, 5> tau = VecN<double, 5>::Constant(1000.0);
  BOOMRT_EXPECT_NO_ALLOCATION({
    EXPECT_EQ(forward_dynamics(model_, data_, q_, qd_, tau), DynamicsStatus::kOk);
    sink_ += data_.qdd[0];
  });
}

TEST_F(NoAllocation, Energies) {
  const Vec3<double> g(0, 0, -9.80665);
  BOOMRT_EXPECT_NO_ALLOCATION({
    sink_ += kinetic_energy(model_, data_, q_, qd_);
    sink_ += potential_energy(model_, data_, q_, g);
  });
}

TEST(AllocationCounter, CountsAHeapAllocation) {
  // The hook itself must see allocations, or the tests above prove nothing.
  std::size_t n = 0;
  {
    AllocationScope scope;
    auto* p = new std::vector<int>(100);
    n = scope.allocations();
    delete p;
  }
  EXPECT_GE(n, 2u);
}

}  // namespace
}  // namespace boomrt::test
