// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// HidGloveSource's read loop against a scripted transport: decoding,
// timestamps, short and foreign reports, read errors, unplug and replug,
// a stalled consumer.

#include "fake_hid_transport.h"

#include <hid_glove_source.h>

#include <QSignalSpy>
#include <QTest>

using namespace motiondex;

namespace {

// Gamepad, no report ids: X, Y (8-bit, 0..255), 8 buttons. 3-byte reports.
const QByteArray GamepadDescriptor = QByteArray::fromHex(
    "050109 05a101"
    "0930 0931 1500 26ff00 7508 9502 8102"
    "0509 1901 2908 1500 2501 7501 9508 8102"
    "c0");

std::shared_ptr<FakeHidTransport::State> gamepadState()
{
    auto state = std::make_shared<FakeHidTransport::State>();
    state->info.path = QStringLiteral("/dev/hidraw7");
    state->info.vendorId = 0x2341;
    state->info.productId = 0x8036;
    state->info.serialNumber = QStringLiteral("SN1");
    state->info.product = QStringLiteral("Flex glove");
    state->descriptor = GamepadDescriptor;
    return state;
}

std::vector<TimedFrame> drainUntil(MotionSource &source, std::size_t count, int timeoutMs = 3000)
{
    std::vector<TimedFrame> frames;
    QElapsedTimer timer;
    timer.start();
    while (frames.size() < count && timer.elapsed() < timeoutMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        for (TimedFrame &f : source.drain())
            frames.push_back(std::move(f));
        QTest::qWait(2);
    }
    return frames;
}

} // namespace

class TestHidSource : public QObject
{
    Q_OBJECT

private slots:
    void decodesFramesWithMonotonicTimestamps()
    {
        auto state = gamepadState();
        HidGloveSource source(std::make_unique<FakeHidTransport>(state), *HidDeviceAddress::parse(QStringLiteral("/dev/hidraw7")));
        source.setProfileLibrary(DeviceProfileLibrary::standard());
        QVERIFY2(source.open(), qPrintable(source.errorString()));
        // The generic joystick/gamepad profile applies: axes only.
        QCOMPARE(source.profileName(), QStringLiteral("Generic HID joystick / gamepad"));
        QCOMPARE(source.channelNames(), (QStringList{"X", "Y"}));
        QSignalSpy available(&source, &MotionSource::framesAvailable);
        const qint64 before = monotonicNowNs();
        QVERIFY(source.start());
        QCOMPARE(source.state(), MotionSource::State::Running);
        for (int i = 0; i < 100; ++i)
            FakeHidTransport::push(*state, {std::uint8_t(i), std::uint8_t(255 - i), 0x01});
        const std::vector<TimedFrame> frames = drainUntil(source, 100);
        QCOMPARE(frames.size(), std::size_t(100));
        for (int i = 0; i < 100; ++i) {
            QCOMPARE(frames[i].values, (std::vector<double>{double(i), double(255 - i)}));
            QVERIFY(frames[i].timestampNs >= before);
            if (i > 0)
                QVERIFY(frames[i].timestampNs >= frames[i - 1].timestampNs);
        }
        // Coalesced: far fewer notifications than frames is allowed, none is not.
        QVERIFY(available.count() >= 1);
        QVERIFY(available.count() <= 100);
        source.stop();
        QCOMPARE(source.state(), MotionSource::State::Stopped);
        QCOMPARE(source.statistics().reports, 100u);
    }

    void descriptorOnlyDevicesGetEveryInput()
    {
        auto state = gamepadState();
        state->info.vendorId = 0x1234; // no VID:PID profile
        HidGloveSource source(std::make_unique<FakeHidTransport>(state), *HidDeviceAddress::parse(QStringLiteral("1234:8036")));
        source.setProfileLibrary(DeviceProfileLibrary()); // no profiles at all
        QVERIFY(source.open());
        QVERIFY(source.profileName().isEmpty());
        QCOMPARE(source.channelNames().size(), 10);
        QCOMPARE(source.channelNames().at(2), QStringLiteral("Button 1"));
    }

    void shortAndForeignReportsAreCountedAndReported()
    {
        auto state = gamepadState();
        HidGloveSource source(std::make_unique<FakeHidTransport>(state), *HidDeviceAddress::parse(QStringLiteral("2341:8036")));
        source.setProfileLibrary(DeviceProfileLibrary());
        QSignalSpy errors(&source, &MotionSource::errorOccurred);
        QVERIFY(source.start());
        FakeHidTransport::push(*state, {1, 2, 3});
        FakeHidTransport::push(*state, {9});        // partial report
        FakeHidTransport::push(*state, {9, 9});     // partial report
        FakeHidTransport::push(*state, {4, 5, 6});
        const std::vector<TimedFrame> frames = drainUntil(source, 2);
        QCOMPARE(frames.size(), std::size_t(2));
        QCOMPARE(frames[1].values[0], 4.0);
        QTRY_COMPARE(source.statistics().shortReports, 2u);
        QTRY_COMPARE(errors.count(), 1); // reported once, counted always
        QVERIFY(errors.first().first().toString().contains(QLatin1String("1-byte report")));
        QCOMPARE(source.state(), MotionSource::State::Running);
        source.stop();
    }

    void unplugKeepsBufferAndReplugReconnects()
    {
        auto state = gamepadState();
        HidGloveSource source(std::make_unique<FakeHidTransport>(state), *HidDeviceAddress::parse(QStringLiteral("/dev/hidraw7")));
        source.setProfileLibrary(DeviceProfileLibrary());
        source.setReconnectInterval(30);
        QSignalSpy disconnected(&source, &HidGloveSource::disconnected);
        QSignalSpy reconnected(&source, &HidGloveSource::reconnected);
        QSignalSpy errors(&source, &MotionSource::errorOccurred);
        QVERIFY(source.start());
        for (int i = 0; i < 5; ++i)
            FakeHidTransport::push(*state, {std::uint8_t(i), 0, 0});
        QTRY_COMPARE(source.statistics().reports, 5u);
        FakeHidTransport::setPlugged(*state, false);
        QTRY_COMPARE(disconnected.count(), 1);
        QCOMPARE(source.state(), MotionSource::State::Disconnected);
        QVERIFY(errors.last().first().toString().contains(QLatin1String("disconnected")));
        // What arrived before the unplug is still there to be drained.
        QCOMPARE(source.buffer().size(), std::size_t(5));
        QTest::qWait(100); // several failed reopen attempts
        QCOMPARE(reconnected.count(), 0);

        // Replugged under a new hidraw node: found again by VID:PID:serial.
        {
            std::lock_guard lock(state->mutex);
            state->info.path = QStringLiteral("/dev/hidraw9");
            state->openedWith.clear();
        }
        FakeHidTransport::setPlugged(*state, true);
        QTRY_COMPARE(reconnected.count(), 1);
        QTRY_COMPARE(source.state(), MotionSource::State::Running);
        {
            std::lock_guard lock(state->mutex);
            QVERIFY(!state->openedWith.empty());
            QCOMPARE(state->openedWith.back().toString(), QStringLiteral("2341:8036:SN1"));
        }
        FakeHidTransport::push(*state, {77, 0, 0});
        const std::vector<TimedFrame> frames = drainUntil(source, 6);
        QCOMPARE(frames.size(), std::size_t(6));
        QCOMPARE(frames.back().values[0], 77.0);
        QCOMPARE(source.statistics().disconnects, 1u);
        QCOMPARE(source.statistics().reconnects, 1u);
        source.stop();
    }

    void readErrorIsADisconnection()
    {
        auto state = gamepadState();
        HidGloveSource source(std::make_unique<FakeHidTransport>(state), *HidDeviceAddress::parse(QStringLiteral("2341:8036")));
        source.setProfileLibrary(DeviceProfileLibrary());
        source.setReconnectInterval(20);
        QSignalSpy disconnected(&source, &HidGloveSource::disconnected);
        QSignalSpy reconnected(&source, &HidGloveSource::reconnected);
        QVERIFY(source.start());
        FakeHidTransport::push(*state, {}); // EIO from hid_read
        QTRY_COMPARE(disconnected.count(), 1);
        // The device is still there, so the next attempt succeeds.
        QTRY_COMPARE(reconnected.count(), 1);
        FakeHidTransport::push(*state, {1, 2, 3});
        QCOMPARE(drainUntil(source, 1).size(), std::size_t(1));
        source.stop();
    }

    void stalledConsumerLosesNothingUntilTheBufferIsFull()
    {
        auto state = gamepadState();
        HidGloveSource source(std::make_unique<FakeHidTransport>(state), *HidDeviceAddress::parse(QStringLiteral("2341:8036")));
        source.setProfileLibrary(DeviceProfileLibrary());
        QVERIFY(source.start());
        // No event processing, no draining: a frozen GUI.
        for (int i = 0; i < 3000; ++i)
            FakeHidTransport::push(*state, {std::uint8_t(i), 0, 0});
        QTRY_COMPARE_WITH_TIMEOUT(source.statistics().reports, 3000u, 5000);
        QCOMPARE(source.droppedFrames(), 0u);
        QCOMPARE(source.drain().size(), std::size_t(3000));
        source.stop();
    }

    void overflowIsCountedAndSignalled()
    {
        SampleBuffer buffer(4);
        const double v[1] = {1};
        for (int i = 0; i < 10; ++i)
            buffer.push(i, v, 1);
        QCOMPARE(buffer.droppedCount(), 6u);
        const std::vector<TimedFrame> frames = buffer.drain();
        QCOMPARE(frames.size(), std::size_t(4));
        QCOMPARE(frames.front().timestampNs, 6); // oldest dropped first
    }

    void openFailureIsAnError()
    {
        auto state = gamepadState();
        state->plugged = false;
        HidGloveSource source(std::make_unique<FakeHidTransport>(state), *HidDeviceAddress::parse(QStringLiteral("2341:8036")));
        QSignalSpy errors(&source, &MotionSource::errorOccurred);
        QVERIFY(!source.start());
        QCOMPARE(source.state(), MotionSource::State::Error);
        QCOMPARE(errors.count(), 1);
        QVERIFY(errors.first().first().toString().contains(QLatin1String("2341:8036")));
    }

    void malformedDescriptorWithoutProfileIsAnError()
    {
        auto state = gamepadState();
        state->descriptor = QByteArray("\x05\x01\xA1\x01\x26\xFF", 6);
        HidGloveSource source(std::make_unique<FakeHidTransport>(state), *HidDeviceAddress::parse(QStringLiteral("2341:8036")));
        source.setProfileLibrary(DeviceProfileLibrary());
        QVERIFY(!source.open());
        QVERIFY2(source.errorString().contains(QLatin1String("byte 4")), qPrintable(source.errorString()));
    }
};

QTEST_GUILESS_MAIN(TestHidSource)
#include "tst_hid_source.moc"
