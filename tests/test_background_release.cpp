// The release thread the viewer hands its old snapshots to (also run under
// ThreadSanitizer by .ci/run).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "live/background_release.h"

namespace ccbn {
namespace {

/// A shared object whose deleter records the thread it ran on.
struct Watched {
    std::atomic<bool> freed{false};
    std::thread::id freed_on;
    std::shared_ptr<const void> make() {
        return std::shared_ptr<const int>(new int(7), [this](const int* p) {
            freed_on = std::this_thread::get_id();
            delete p;
            freed = true;
        });
    }
    bool wait(double seconds) const {
        auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (!freed && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return freed;
    }
};

TEST(BackgroundRelease, FreesOnItsOwnThreadAtOnce) {
    live::BackgroundRelease release;
    Watched a;
    release.release(a.make());
    release.release(nullptr);  // nothing to free
    ASSERT_TRUE(a.wait(10));
    EXPECT_NE(a.freed_on, std::this_thread::get_id());
}

TEST(BackgroundRelease, AnObjectStillReferencedLivesOn) {
    live::BackgroundRelease release;
    Watched a;
    std::shared_ptr<const void> kept = a.make();
    release.release(kept);
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (kept.use_count() > 1 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_EQ(kept.use_count(), 1);  // the release thread let go of its reference
    EXPECT_FALSE(a.freed);
    kept.reset();  // the last reference: freed here
    EXPECT_TRUE(a.freed);
    EXPECT_EQ(a.freed_on, std::this_thread::get_id());
}

TEST(BackgroundRelease, DestructionFreesWhatIsQueued) {
    Watched objects[50];
    {
        live::BackgroundRelease release;
        for (Watched& w : objects) release.release(w.make());
    }
    for (const Watched& w : objects) EXPECT_TRUE(w.freed);
}

}  // namespace
}  // namespace ccbn
