// The build-once cache's failures: a builder that runs out of memory is said as memory, with the
// fix, not as an internal error; a failed build is not kept.
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>

#include "common/build_cache.h"

namespace crackfx::detail {
namespace {

TEST(BuildCache, ABuildThatRunsOutOfMemoryIsSaidAsMemoryWithTheFix) {
  BuildCache<int> cache("the layer textures", 4);
  std::shared_ptr<int> out;
  Status status = cache.get(
      1, [](std::shared_ptr<int>&) -> Status { throw std::bad_alloc(); }, out);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("ran out of memory while building the layer textures"),
            std::string::npos)
      << status.message();
  EXPECT_NE(status.message().find("ulimit -v and -d"), std::string::npos) << status.message();
  EXPECT_EQ(status.message().find("bad_alloc"), std::string::npos) << status.message();

  // Not kept: the next request builds again.
  status = cache.get(
      1,
      [](std::shared_ptr<int>& value) {
        value = std::make_shared<int>(7);
        return Status::success();
      },
      out);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(*out, 7);
}

TEST(BuildCache, AnyOtherExceptionIsAnInternalErrorNamingTheThing) {
  BuildCache<int> cache("the scene", 4);
  std::shared_ptr<int> out;
  Status status = cache.get(
      2, [](std::shared_ptr<int>&) -> Status { throw std::runtime_error("broken"); }, out);
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.message(), "internal error while building the scene: broken");
}

}  // namespace
}  // namespace crackfx::detail
