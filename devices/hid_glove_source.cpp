// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "hid_glove_source.h"

#include "hidapi_transport.h"
#include "input_error.h"
#include "input_limits.h"

#include <QThread>

#include <chrono>
#include <thread>

namespace motiondex {

HidGloveSource::HidGloveSource(const HidDeviceAddress &address, QObject *parent)
    : HidGloveSource(std::make_unique<HidapiTransport>(), address, parent)
{}

HidGloveSource::HidGloveSource(std::unique_ptr<HidTransport> transport, const HidDeviceAddress &address,
                               QObject *parent)
    : MotionSource(parent)
    , m_transport(std::move(transport))
    , m_address(address)
    , m_reconnectAddress(address)
{}

HidGloveSource::~HidGloveSource()
{
    stop();
    if (m_transport)
        m_transport->close();
}

void HidGloveSource::setProfileLibrary(DeviceProfileLibrary library)
{
    m_library = std::move(library);
}

QString HidGloveSource::name() const
{
    if (m_opened)
        return m_info.displayName();
    return m_address.toString();
}

double HidGloveSource::nominalRate() const
{
    return m_profile ? m_profile->nominalRate : 0.0;
}

bool HidGloveSource::failOpen(const QString &message)
{
    m_transport->close();
    reportError(message);
    setState(State::Error);
    return false;
}

bool HidGloveSource::open()
{
    if (m_thread)
        return m_opened;
    m_opened = false;
    if (!m_transport->open(m_address))
        return failOpen(m_transport->errorString());
    m_info = m_transport->deviceInfo();
    // Replugging renumbers hidraw nodes, so reconnect by identity, not path.
    m_reconnectAddress = m_address.isPath() ? HidDeviceAddress::fromInfo(m_info) : m_address;

    m_descriptor.reset();
    QString descriptorError;
    const QByteArray bytes = m_transport->reportDescriptor();
    if (!bytes.isEmpty()) {
        try {
            m_descriptor = ReportDescriptorParser::parse(bytes, m_transport->reportDescriptorOrigin());
        } catch (const InputError &e) {
            descriptorError = QString::fromStdString(e.what());
        }
    } else {
        descriptorError = QStringLiteral("%1: report descriptor not available").arg(m_info.path);
    }

    if (!m_library)
        m_library = DeviceProfileLibrary::standard();
    m_profile.reset();
    if (m_forcedProfile)
        m_profile = m_forcedProfile;
    else if (const DeviceProfile *match = m_library->bestMatch(m_info, m_descriptor ? &*m_descriptor : nullptr))
        m_profile = *match;

    try {
        if (m_profile)
            m_decoder = m_profile->makeDecoder(m_descriptor ? &*m_descriptor : nullptr);
        else if (m_descriptor)
            m_decoder = ReportDecoder::fromDescriptor(*m_descriptor);
        else
            return failOpen(QStringLiteral("no profile matches %1 and its descriptor is unusable: %2")
                                .arg(m_info.displayName(), descriptorError));
    } catch (const InputError &e) {
        return failOpen(QString::fromStdString(e.what()));
    }
    if (m_decoder.isEmpty())
        return failOpen(QStringLiteral("%1 has no input channels").arg(m_info.displayName()));
    m_opened = true;
    return true;
}

bool HidGloveSource::start()
{
    if (m_thread)
        return true;
    if (!m_transport->isOpen() || !m_opened) {
        if (!open())
            return false;
    }
    m_stopRequested = false;
    resetRate();
    m_thread = QThread::create([this] { readLoop(); });
    m_thread->setObjectName(QStringLiteral("hid-read"));
    m_thread->start(QThread::TimeCriticalPriority);
    setState(State::Running);
    return true;
}

void HidGloveSource::stop()
{
    if (!m_thread)
        return;
    m_stopRequested = true;
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    setState(State::Stopped);
}

HidGloveSource::Statistics HidGloveSource::statistics() const
{
    Statistics s;
    s.reports = m_reports.load();
    s.shortReports = m_shortReports.load();
    s.otherReports = m_otherReports.load();
    s.disconnects = m_disconnects.load();
    s.reconnects = m_reconnects.load();
    return s;
}

void HidGloveSource::readLoop()
{
    // hidraw delivers whole reports of at most HID_MAX_BUFFER_SIZE bytes.
    std::vector<std::uint8_t> buffer(limits::kMaxReportBytes); // profiles are checked against this size
    std::vector<double> values(m_decoder.channelCount(), 0.0);
    bool connected = m_transport->isOpen();
    const std::size_t expected = m_decoder.requiredLength(m_decoder.channels().front().reportId);

    while (!m_stopRequested.load(std::memory_order_relaxed)) {
        if (!connected) {
            // Sleep in slices so that stop() is not held up by the interval.
            const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(m_reconnectIntervalMs);
            while (!m_stopRequested && std::chrono::steady_clock::now() < until)
                std::this_thread::sleep_for(std::chrono::milliseconds(std::min(m_reconnectIntervalMs, 20)));
            if (m_stopRequested)
                break;
            if (m_transport->open(m_reconnectAddress)) {
                connected = true;
                ++m_reconnects;
                postState(State::Running);
                post([this] { emit reconnected(); });
            }
            continue;
        }

        const int n = m_transport->readTimeout(buffer.data(), buffer.size(), m_readTimeoutMs);
        if (n == 0)
            continue;
        if (n < 0) {
            const QString reason = m_transport->errorString();
            m_transport->close();
            connected = false;
            ++m_disconnects;
            postError(QStringLiteral("%1 disconnected: %2").arg(m_info.displayName(), reason));
            postState(State::Disconnected);
            post([this] { emit disconnected(); });
            continue;
        }
        const qint64 timestamp = monotonicNowNs();
        switch (m_decoder.decode(buffer.data(), std::size_t(n), values.data())) {
        case ReportDecoder::Result::Decoded:
            ++m_reports;
            pushFrame(timestamp, values.data(), values.size());
            break;
        case ReportDecoder::Result::ShortReport:
            // Reported once; the count keeps track of the rest.
            if (m_shortReports.fetch_add(1) == 0)
                postError(QStringLiteral("%1 sent a %2-byte report; the layout needs %3 bytes (ignored and counted)")
                              .arg(m_info.displayName())
                              .arg(n)
                              .arg(expected));
            break;
        case ReportDecoder::Result::OtherReport: ++m_otherReports; break;
        }
    }
}

} // namespace motiondex
