#pragma once
// A tiny fork-join pool: the calling thread and n - 1 workers split an index range into
// contiguous chunks. Results must not depend on the split (the generator reduces by index).

#include <algorithm>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ink::tam::detail {

/// Fork-join over [0, n): run() returns when every chunk is done.
class ThreadPool {
  public:
    /// threads <= 0 means std::thread::hardware_concurrency().
    explicit ThreadPool(int threads) {
        int n = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
        n = std::max(1, std::min(n, 64));
        for (int i = 1; i < n; ++i) {
            m_workers.emplace_back([this, i] { work(i); });
        }
    }
    ~ThreadPool() {
        {
            std::lock_guard lock(m_mutex);
            m_stop = true;
        }
        m_wake.notify_all();
        for (auto& t : m_workers) {
            t.join();
        }
    }
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    /// Number of threads taking part, the caller included.
    [[nodiscard]] int size() const { return static_cast<int>(m_workers.size()) + 1; }

    /// Calls fn(worker, begin, end) on contiguous chunks covering [0, n).
    void run(int n, const std::function<void(int, int, int)>& fn) {
        if (m_workers.empty() || n < 2 * size()) {
            fn(0, 0, n);
            return;
        }
        {
            std::lock_guard lock(m_mutex);
            m_fn = &fn;
            m_n = n;
            m_pending = static_cast<int>(m_workers.size());
            ++m_generation;
        }
        m_wake.notify_all();
        chunk(0, fn, n);
        std::unique_lock lock(m_mutex);
        m_done.wait(lock, [this] { return m_pending == 0; });
        m_fn = nullptr;
    }

  private:
    void chunk(int worker, const std::function<void(int, int, int)>& fn, int n) const {
        const int parts = size();
        const int begin = static_cast<int>(static_cast<long long>(n) * worker / parts);
        const int end = static_cast<int>(static_cast<long long>(n) * (worker + 1) / parts);
        fn(worker, begin, end);
    }

    void work(int worker) {
        unsigned long long seen = 0;
        for (;;) {
            const std::function<void(int, int, int)>* fn = nullptr;
            int n = 0;
            {
                std::unique_lock lock(m_mutex);
                m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
                if (m_stop) {
                    return;
                }
                seen = m_generation;
                fn = m_fn;
                n = m_n;
            }
            chunk(worker, *fn, n);
            {
                std::lock_guard lock(m_mutex);
                --m_pending;
            }
            m_done.notify_one();
        }
    }

    std::vector<std::thread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_done;
    const std::function<void(int, int, int)>* m_fn = nullptr;
    int m_n = 0;
    int m_pending = 0;
    unsigned long long m_generation = 0;
    bool m_stop = false;
};

} // namespace ink::tam::detail
