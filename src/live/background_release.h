#pragma once
// Frees objects on a thread of its own. A frame that lets go of a snapshot
// of a million cells would spend some 40 ms returning its memory (and the
// optimizer's thread may be in the middle of a 20 s step); handed here, the
// memory is returned at once and off the render loop.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace ccbn::live {

class BackgroundRelease {
public:
    BackgroundRelease();
    ~BackgroundRelease();  ///< frees what is left, then joins
    BackgroundRelease(const BackgroundRelease&) = delete;
    BackgroundRelease& operator=(const BackgroundRelease&) = delete;

    /// Drops this reference on the release thread (the object goes when its
    /// last reference does).
    void release(std::shared_ptr<const void> object);

private:
    void thread_main();

    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<std::shared_ptr<const void>> queue_;  ///< guarded by mutex_
    bool quit_ = false;                               ///< guarded by mutex_
    std::thread thread_;
};

}  // namespace ccbn::live
