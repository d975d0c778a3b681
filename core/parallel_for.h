// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace motiondex {

// Runs body(i) for i in [0, count) on up to `threads` threads (0: the
// hardware's), in chunks taken from a shared counter so uneven items balance.
// Signatures of a large library are independent of each other; this is how
// the benchmark and the library's background derivation use both cores. The
// first exception a body throws is rethrown on the calling thread.
template<typename Body> void parallelFor(std::size_t count, Body &&body, unsigned threads = 0, std::size_t chunk = 64)
{
    if (threads == 0)
        threads = std::max(1u, std::thread::hardware_concurrency());
    threads = unsigned(std::min<std::size_t>(threads, (count + chunk - 1) / std::max<std::size_t>(chunk, 1)));
    if (threads <= 1) {
        for (std::size_t i = 0; i < count; ++i)
            body(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto work = [&] {
        try {
            for (std::size_t start; (start = next.fetch_add(chunk)) < count;)
                for (std::size_t i = start; i < std::min(count, start + chunk); ++i)
                    body(i);
        } catch (...) {
            const std::lock_guard lock(failureMutex);
            if (!failure)
                failure = std::current_exception();
            next = count; // the others stop at their next chunk
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(work);
    work();
    for (auto &thread : pool)
        thread.join();
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace motiondex
