// Tests of common/huge_pages.hpp: the advice is advice only — it accepts any buffer (small,
// unaligned, empty, null) and changes no byte of it; reserveWithHugePages() reserves like
// std::vector::reserve().
#include "dqanim/common/huge_pages.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

namespace dqanim {
namespace {

TEST(AdviseHugePages, ChangesNoByteOfALargeBuffer) {
  // 5 MiB from an unaligned start: whole 2 MiB pages inside, partial pages at both ends.
  std::vector<std::uint8_t> bytes((std::size_t{5} << 20) + 3);
  std::iota(bytes.begin(), bytes.end(), std::uint8_t{0});
  adviseHugePages(bytes.data() + 1, bytes.size() - 1);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    ASSERT_EQ(bytes[i], static_cast<std::uint8_t>(i)) << "byte " << i;
  }
}

TEST(AdviseHugePages, AcceptsSmallEmptyAndNullBuffers) {
  std::vector<std::uint8_t> small(1000, 7);
  adviseHugePages(small.data(), small.size());
  EXPECT_EQ(small, std::vector<std::uint8_t>(1000, 7));
  adviseHugePages(small.data(), 0);
  adviseHugePages(nullptr, std::size_t{4} << 20);
}

TEST(ReserveWithHugePages, ReservesWithoutAddingElements) {
  std::vector<double> values;
  reserveWithHugePages(values, std::size_t{1} << 20);  // 8 MiB
  EXPECT_TRUE(values.empty());
  EXPECT_GE(values.capacity(), std::size_t{1} << 20);
  const double* data = values.data();
  values.resize(std::size_t{1} << 20, 2.5);
  EXPECT_EQ(values.data(), data) << "the reservation was not used";
  EXPECT_EQ(values.back(), 2.5);

  std::vector<int> kept = {1, 2, 3};
  reserveWithHugePages(kept, 1000);
  EXPECT_EQ(kept, (std::vector<int>{1, 2, 3}));
  EXPECT_GE(kept.capacity(), 1000u);
}

}  // namespace
}  // namespace dqanim
