// The tunable the binaries restart with: huge pages asked for once, next to
// the user's own tunables, and never against a choice the user made.
#include <gtest/gtest.h>

#include "util/huge_pages.h"

namespace ccbn {
namespace {

TEST(HugePages, TheTunableJoinsTheUsersOwnAndNeverOverridesTheirChoice) {
    EXPECT_EQ(tunables_with_huge_pages(nullptr), "glibc.malloc.hugetlb=1");
    EXPECT_EQ(tunables_with_huge_pages(""), "glibc.malloc.hugetlb=1");
    EXPECT_EQ(tunables_with_huge_pages("glibc.malloc.arena_max=2"), "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1");
    // Set already (by the restart itself, or by the user either way): no restart.
    EXPECT_EQ(tunables_with_huge_pages("glibc.malloc.hugetlb=1"), std::nullopt);
    EXPECT_EQ(tunables_with_huge_pages("glibc.malloc.arena_max=2:glibc.malloc.hugetlb=0"), std::nullopt);
}

}  // namespace
}  // namespace ccbn
