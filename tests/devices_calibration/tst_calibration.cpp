// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// Calibration capture, normalisation (0..1 and degrees), persistence; the
// sample buffer and rate meter it is fed from.

#include <calibration.h>
#include <input_error.h>
#include <rate_meter.h>
#include <sample_buffer.h>

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <thread>

using namespace motiondex;

class TestCalibration : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void capturesRangesAndNormalises()
    {
        Calibration c({QStringLiteral("index"), QStringLiteral("thumb")});
        c.capture({5, 5}); // ignored: not capturing
        c.beginCapture();
        c.capture({10, 100});
        c.capture({50, 300});
        c.capture({30, 200});
        c.endCapture();
        QCOMPARE(c.channel(0).rawMinimum, 10.0);
        QCOMPARE(c.channel(0).rawMaximum, 50.0);
        QCOMPARE(c.apply(0, 30), 0.5);
        QCOMPARE(c.apply(0, 0), 0.0);  // clamped
        QCOMPARE(c.apply(0, 99), 1.0); // clamped
        c.setDegrees(1, 0, 90);
        QCOMPARE(c.apply({30, 250}), (std::vector<double>{0.5, 67.5}));
    }

    void flatChannelMapsToItsMinimum()
    {
        Calibration c({QStringLiteral("never moved")});
        c.beginCapture();
        c.capture({7});
        QCOMPARE(c.apply(0, 7), 0.0);
    }

    void savesAndLoadsPerDevice()
    {
        const QString file = Calibration::defaultFile(0x0d7f, 0x0100, QStringLiteral("A/B 1"));
        QVERIFY(file.endsWith(QLatin1String("calibration/0d7f_0100_A_B_1.json")));
        QVERIFY(Calibration::defaultFile(1, 2, QString()).endsWith(QLatin1String("0001_0002_noserial.json")));
        Calibration c({QStringLiteral("a"), QStringLiteral("b")});
        c.setRawRange(0, 1, 3);
        c.setRawRange(1, -5, 5);
        c.setDegrees(1, -45, 45);
        QString error;
        QVERIFY2(c.save(file, &error), qPrintable(error));
        const Calibration loaded = Calibration::load(file);
        QCOMPARE(loaded.channelCount(), std::size_t(2));
        QCOMPARE(loaded.channel(1).name, QStringLiteral("b"));
        QCOMPARE(loaded.apply(1, 0), 0.0);
        QCOMPARE(loaded.apply(0, 2), 0.5);
        QFile::remove(file);
    }

    void badCalibrationFilesNameTheField()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("c.json"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"version": 1, "channels": [{"name": "a", "rawMin": 0, "rawMax": "x", "outMin": 0, "outMax": 1}]})");
        f.close();
        try {
            Calibration::load(file);
            QFAIL("no error");
        } catch (const InputError &e) {
            QCOMPARE(QString::fromStdString(e.where()), QStringLiteral("field channels[0].rawMax"));
            QCOMPARE(QString::fromStdString(e.file()), file);
        }
    }

    void bufferIsThreadSafe()
    {
        SampleBuffer buffer(1 << 16);
        std::thread producer([&] {
            for (int i = 0; i < 20000; ++i) {
                const double v[2] = {double(i), -double(i)};
                buffer.push(i, v, 2);
            }
        });
        std::vector<TimedFrame> all;
        while (all.size() < 20000) {
            for (TimedFrame &f : buffer.drain())
                all.push_back(std::move(f));
        }
        producer.join();
        for (int i = 0; i < 20000; ++i)
            QCOMPARE(all[i].values[0], double(i));
        QCOMPARE(buffer.droppedCount(), 0u);
    }

    void rateMeter()
    {
        RateMeter meter;
        for (int i = 0; i <= 200; ++i)
            meter.tick(1'000'000'000 + qint64(i) * 5'000'000); // 200 Hz for 1 s
        QVERIFY(qAbs(meter.rate(2'000'000'000) - 200.0) < 1e-9);
        QCOMPARE(meter.rate(10'000'000'000), 0.0); // silent for long: no rate
    }
};

QTEST_GUILESS_MAIN(TestCalibration)
#include "tst_calibration.moc"
