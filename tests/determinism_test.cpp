// Same input + same options + same seed = same output, whatever the number
// of threads (region fits run in parallel).
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "hvsa/approximate.h"
#include "support/shapes.h"

using namespace hvsa;
using Eigen::Vector3d;

TEST(Determinism, OneThreadAndManyGiveTheSameResult) {
  const Mesh m = test::concatenate(
      test::concatenate(test::cylinder_strip(1.0, 3.0, 2.0, 30, 12),
                        test::sphere_cap(Vector3d(4, 0, 0), 1.0, 1.2, 12, 24)),
      test::plane_grid(10, Vector3d(0, 4, 0), Vector3d(2, 0, 0), Vector3d(0, 2, 0.3)));
  Options o;
  o.proxies = 5;
  o.seeding = Seeding::Random;
  o.seed = 7;
  Result one, many;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = approximate(m, o);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 4);
    many = approximate(m, o);
  }
  EXPECT_EQ(one.labels, many.labels);
  EXPECT_EQ(one.energy, many.energy);
  ASSERT_EQ(one.regions.size(), many.regions.size());
  for (std::size_t i = 0; i < one.regions.size(); ++i)
    EXPECT_EQ(type_name(one.regions[i].proxy), type_name(many.regions[i].proxy));
}
