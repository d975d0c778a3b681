// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#pragma once

#include <hid_transport.h>

#include <QByteArray>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <vector>

namespace motiondex {

// A scripted HID device for the read loop: the test queues reports and
// errors, unplugs and replugs; the reader thread consumes them. Thread-safe.
class FakeHidTransport final : public HidTransport
{
public:
    struct State
    {
        std::mutex mutex;
        std::condition_variable changed;
        std::deque<std::vector<std::uint8_t>> reports; // an empty entry is a read error
        bool plugged = true;
        HidDeviceInfo info;
        QByteArray descriptor;
        std::vector<HidDeviceAddress> openedWith;
        int reads = 0;
    };

    explicit FakeHidTransport(std::shared_ptr<State> state) : m_state(std::move(state)) {}

    bool open(const HidDeviceAddress &address) override
    {
        std::lock_guard lock(m_state->mutex);
        m_state->openedWith.push_back(address);
        if (!m_state->plugged || !address.matches(m_state->info)) {
            m_error = QStringLiteral("no HID device %1").arg(address.toString());
            return false;
        }
        m_open = true;
        return true;
    }
    void close() override { m_open = false; }
    bool isOpen() const override { return m_open; }

    int readTimeout(std::uint8_t *buffer, std::size_t size, int timeoutMs) override
    {
        std::unique_lock lock(m_state->mutex);
        ++m_state->reads;
        m_state->changed.wait_for(lock, std::chrono::milliseconds(timeoutMs),
                                  [&] { return !m_state->reports.empty() || !m_state->plugged; });
        if (!m_state->plugged) {
            m_error = QStringLiteral("No such device");
            return -1;
        }
        if (m_state->reports.empty())
            return 0;
        std::vector<std::uint8_t> report = std::move(m_state->reports.front());
        m_state->reports.pop_front();
        if (report.empty()) {
            m_error = QStringLiteral("Input/output error");
            return -1;
        }
        const std::size_t n = std::min(size, report.size());
        std::copy(report.begin(), report.begin() + std::ptrdiff_t(n), buffer);
        return int(n);
    }

    QByteArray reportDescriptor() override
    {
        std::lock_guard lock(m_state->mutex);
        return m_state->descriptor;
    }
    QString path() const override { return m_state->info.path; }
    HidDeviceInfo deviceInfo() const override { return m_state->info; }
    QString errorString() const override { return m_error; }

    // Test side.
    static void push(State &state, std::vector<std::uint8_t> report)
    {
        {
            std::lock_guard lock(state.mutex);
            state.reports.push_back(std::move(report));
        }
        state.changed.notify_all();
    }
    static void setPlugged(State &state, bool plugged)
    {
        {
            std::lock_guard lock(state.mutex);
            state.plugged = plugged;
            if (!plugged)
                state.reports.clear();
        }
        state.changed.notify_all();
    }

private:
    std::shared_ptr<State> m_state;
    bool m_open = false;
    QString m_error;
};

} // namespace motiondex
