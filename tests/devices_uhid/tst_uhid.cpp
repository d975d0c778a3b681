// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// End to end through the kernel: a virtual HID joystick made with uhid, found
// by hidapi enumeration, opened with HidapiTransport, its descriptor read
// from sysfs, its reports decoded by HidGloveSource; then unplugged and
// plugged back. Needs /dev/uhid (the uhid module, usually root); skips with a
// message where it is missing.

#include <hid_glove_source.h>
#include <hidapi_transport.h>
#include <sysfs_report_descriptor.h>

#include <QElapsedTimer>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTest>

#include <linux/uhid.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <thread>
#include <unistd.h>

using namespace motiondex;

namespace {

constexpr quint16 TestVendor = 0x1209;  // pid.codes
constexpr quint16 TestProduct = 0x4d44;

// Joystick: X, Y signed 16-bit (-32767..32767), 8 buttons: 5-byte reports.
const std::uint8_t Descriptor[] = {
    0x05, 0x01, 0x09, 0x04, 0xA1, 0x01,
    0x09, 0x30, 0x09, 0x31, 0x16, 0x01, 0x80, 0x26, 0xFF, 0x7F, 0x75, 0x10, 0x95, 0x02, 0x81, 0x02,
    0x05, 0x09, 0x19, 0x01, 0x29, 0x08, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x08, 0x81, 0x02,
    0xC0,
};

bool writeEvent(int fd, const uhid_event &event)
{
    return ::write(fd, &event, sizeof(event)) == ssize_t(sizeof(event));
}

bool createDevice(int fd)
{
    uhid_event event;
    std::memset(&event, 0, sizeof(event));
    event.type = UHID_CREATE2;
    std::strncpy(reinterpret_cast<char *>(event.u.create2.name), "MotionDex uhid test joystick", sizeof(event.u.create2.name) - 1);
    std::strncpy(reinterpret_cast<char *>(event.u.create2.uniq), "MDXTEST1", sizeof(event.u.create2.uniq) - 1);
    event.u.create2.rd_size = sizeof(Descriptor);
    event.u.create2.bus = BUS_USB;
    event.u.create2.vendor = TestVendor;
    event.u.create2.product = TestProduct;
    std::memcpy(event.u.create2.rd_data, Descriptor, sizeof(Descriptor));
    return writeEvent(fd, event);
}

void destroyDevice(int fd)
{
    uhid_event event;
    std::memset(&event, 0, sizeof(event));
    event.type = UHID_DESTROY;
    writeEvent(fd, event);
}

bool sendReport(int fd, std::int16_t x, std::int16_t y, std::uint8_t buttons)
{
    uhid_event event;
    std::memset(&event, 0, sizeof(event));
    event.type = UHID_INPUT2;
    event.u.input2.size = 5;
    event.u.input2.data[0] = std::uint8_t(x & 0xFF);
    event.u.input2.data[1] = std::uint8_t(std::uint16_t(x) >> 8);
    event.u.input2.data[2] = std::uint8_t(y & 0xFF);
    event.u.input2.data[3] = std::uint8_t(std::uint16_t(y) >> 8);
    event.u.input2.data[4] = buttons;
    return writeEvent(fd, event);
}

std::optional<HidDeviceInfo> waitForDevice(int timeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < timeoutMs) {
        for (const HidDeviceInfo &info : HidapiTransport::enumerate()) {
            if (info.vendorId == TestVendor && info.productId == TestProduct)
                return info;
        }
        QTest::qWait(50);
    }
    return std::nullopt;
}

} // namespace

class TestUhid : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        if (!QFileInfo::exists(QStringLiteral("/dev/uhid")))
            QSKIP("/dev/uhid does not exist (load the uhid module: modprobe uhid); end-to-end HID test skipped");
        m_fd = ::open("/dev/uhid", O_RDWR | O_CLOEXEC);
        if (m_fd < 0)
            QSKIP(qPrintable(QStringLiteral("/dev/uhid cannot be opened (%1; it normally needs root); end-to-end HID test skipped")
                                 .arg(QString::fromLocal8Bit(std::strerror(errno)))));
        QVERIFY(createDevice(m_fd));
        m_info = waitForDevice(2500);
        if (!m_info)
            QSKIP("the uhid device's hidraw node did not appear within 2.5 s (no hidraw support or no udev?); skipped");
    }

    void cleanupTestCase()
    {
        stopSending();
        if (m_fd >= 0) {
            destroyDevice(m_fd);
            ::close(m_fd);
        }
    }

    void enumerationAndDescriptor()
    {
        QVERIFY(m_info->path.contains(QLatin1String("hidraw")));
        QCOMPARE(m_info->usagePage, 1);
        QCOMPARE(m_info->usage, 4);
        const QByteArray sysfs = readSysfsReportDescriptor(m_info->path);
        QCOMPARE(sysfs, QByteArray(reinterpret_cast<const char *>(Descriptor), sizeof(Descriptor)));
    }

    void readsDecodedFramesAndSurvivesReplug()
    {
        HidDeviceAddress address;
        address.vendorId = TestVendor;
        address.productId = TestProduct;
        HidGloveSource source(address);
        source.setReconnectInterval(100);
        QVERIFY2(source.open(), qPrintable(source.errorString()));
        QCOMPARE(source.profileName(), QStringLiteral("Generic HID joystick / gamepad"));
        QCOMPARE(source.channelNames(), (QStringList{"X", "Y"}));
        QVERIFY(source.start());
        startSending();

        std::vector<TimedFrame> frames;
        QElapsedTimer timer;
        timer.start();
        while (frames.size() < 50 && timer.elapsed() < 5000) {
            QTest::qWait(10);
            for (TimedFrame &f : source.drain())
                frames.push_back(std::move(f));
        }
        QVERIFY2(frames.size() >= 50, qPrintable(QString::number(frames.size())));
        for (std::size_t i = 0; i < frames.size(); ++i) {
            QCOMPARE(frames[i].values[1], -frames[i].values[0]);
            if (i > 0) {
                QVERIFY(frames[i].values[0] > frames[i - 1].values[0]);
                QVERIFY(frames[i].timestampNs >= frames[i - 1].timestampNs);
            }
        }

        QSignalSpy disconnected(&source, &HidGloveSource::disconnected);
        QSignalSpy reconnected(&source, &HidGloveSource::reconnected);
        stopSending();
        destroyDevice(m_fd);
        QVERIFY(disconnected.wait(3000) || disconnected.count() == 1);
        QCOMPARE(source.state(), MotionSource::State::Disconnected);
        QVERIFY(createDevice(m_fd));
        QVERIFY(reconnected.wait(5000) || reconnected.count() == 1);
        QTRY_COMPARE(source.state(), MotionSource::State::Running);
        source.drain();
        startSending();
        QTRY_VERIFY_WITH_TIMEOUT(source.buffer().size() >= 5, 3000);
        stopSending();
        source.stop();
    }

private:
    void startSending()
    {
        m_sending = true;
        m_sender = std::thread([this] {
            for (std::int16_t i = 1; m_sending; ++i) {
                sendReport(m_fd, i, std::int16_t(-i), std::uint8_t(i));
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
                if (i == 30000)
                    i = 1;
            }
        });
    }
    void stopSending()
    {
        m_sending = false;
        if (m_sender.joinable())
            m_sender.join();
    }

    int m_fd = -1;
    std::optional<HidDeviceInfo> m_info;
    std::atomic<bool> m_sending{false};
    std::thread m_sender;
};

QTEST_GUILESS_MAIN(TestUhid)
#include "tst_uhid.moc"
