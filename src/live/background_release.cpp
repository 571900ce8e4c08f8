#include "live/background_release.h"

namespace ccbn::live {

BackgroundRelease::BackgroundRelease() : thread_([this] { thread_main(); }) {}

BackgroundRelease::~BackgroundRelease() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        quit_ = true;
    }
    changed_.notify_all();
    thread_.join();
}

void BackgroundRelease::release(std::shared_ptr<const void> object) {
    if (!object) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        queue_.push_back(std::move(object));
    }
    changed_.notify_all();
}

void BackgroundRelease::thread_main() {
    for (;;) {
        std::vector<std::shared_ptr<const void>> batch;
        bool quit = false;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait(lock, [&] { return quit_ || !queue_.empty(); });
            batch.swap(queue_);
            quit = quit_;
        }
        batch.clear();  // outside the lock: release() never waits for a free
        if (quit) return;
    }
}

}  // namespace ccbn::live
