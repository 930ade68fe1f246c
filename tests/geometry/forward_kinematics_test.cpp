// Forward kinematics: round trip through inverse kinematics, and its failures.
#include "stewartlab/geometry/forward_kinematics.hpp"

#include <gtest/gtest.h>

#include "stewartlab/error.hpp"
#include "stewartlab/geometry/leg_kinematics.hpp"
#include "support/test_model.hpp"

namespace stewartlab {
namespace {

using testing::default_model;

TEST(ForwardKinematics, RoundTripAtRandomReachablePoses) {
  std::mt19937_64 rng(20);
  for (int n = 0; n < 200; ++n) {
    const Vec6 q = testing::random_pose(rng, 0.4, 0.25);
    const Vec6 lengths = leg_lengths(default_model(), q);
    const auto fk = forward_kinematics(default_model(), lengths, default_model().home_pose);
    EXPECT_LT((fk.q - q).cwiseAbs().maxCoeff(), 1e-10) << "pose " << q.transpose();
    EXPECT_LE(fk.residual, 1e-12);
  }
}

TEST(ForwardKinematics, RejectsLengthsOutsideTheStroke) {
  Vec6 lengths = Vec6::Constant(3.2);
  lengths[3] = 5.0;
  try {
    forward_kinematics(default_model(), lengths, default_model().home_pose);
    FAIL() << "expected a KinematicsError";
  } catch (const KinematicsError& err) {
    EXPECT_NE(std::string(err.what()).find("leg 4"), std::string::npos) << err.what();
  }
}

TEST(ForwardKinematics, ReportsNonConvergence) {
  std::mt19937_64 rng(21);
  const Vec6 lengths = leg_lengths(default_model(), testing::random_pose(rng));
  ForwardKinematicsOptions options;
  options.max_iterations = 1;
  try {
    forward_kinematics(default_model(), lengths, default_model().home_pose, options);
    FAIL() << "expected a KinematicsError";
  } catch (const KinematicsError& err) {
    EXPECT_NE(std::string(err.what()).find("did not converge"), std::string::npos) << err.what();
  }
}

}  // namespace
}  // namespace stewartlab
