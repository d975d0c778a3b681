// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// ReplaySource: pacing, looping, end of take, loading files off the GUI thread.

#include "shared_data.h"

#include <replay_source.h>

#include <QSignalSpy>
#include <QTest>

using namespace motiondex;

namespace {

Take syntheticTake(int frames, int channels, double rate)
{
    Take take;
    take.frames.resize(frames, channels);
    for (int f = 0; f < frames; ++f)
        for (int c = 0; c < channels; ++c)
            take.frames(f, c) = f * 10 + c;
    for (int c = 0; c < channels; ++c)
        take.channelNames.push_back("ch" + std::to_string(c));
    take.frameRate = rate;
    take.label = "wave";
    return take;
}

} // namespace

class TestReplay : public QObject
{
    Q_OBJECT

private slots:
    void playsEveryFrameAtTheTakesRate()
    {
        ReplaySource source(syntheticTake(40, 3, 200.0));
        QCOMPARE(source.channelNames(), (QStringList{"ch0", "ch1", "ch2"}));
        QCOMPARE(source.nominalRate(), 200.0);
        QSignalSpy ended(&source, &ReplaySource::endOfTake);
        QVERIFY(source.start());
        QVERIFY(ended.wait(3000));
        QCOMPARE(source.state(), MotionSource::State::Stopped);
        const std::vector<TimedFrame> frames = source.drain();
        QCOMPARE(frames.size(), std::size_t(40));
        for (int f = 0; f < 40; ++f)
            QCOMPARE(frames[f].values, (std::vector<double>{f * 10.0, f * 10.0 + 1, f * 10.0 + 2}));
        // 39 intervals of 5 ms; generous bounds for a loaded CI machine.
        const double span = double(frames.back().timestampNs - frames.front().timestampNs) / 1e6;
        QVERIFY2(span >= 190 && span < 400, qPrintable(QString::number(span)));
    }

    void loops()
    {
        ReplaySource source(syntheticTake(5, 1, 500.0));
        source.setLooping(true);
        QSignalSpy looped(&source, &ReplaySource::looped);
        QSignalSpy ended(&source, &ReplaySource::endOfTake);
        QVERIFY(source.start());
        QTRY_VERIFY_WITH_TIMEOUT(looped.count() >= 3, 3000);
        source.stop();
        QCOMPARE(ended.count(), 0);
        const std::vector<TimedFrame> frames = source.drain();
        QVERIFY(frames.size() >= 15);
        for (std::size_t i = 0; i < frames.size(); ++i)
            QCOMPARE(frames[i].values[0], double((i % 5) * 10));
    }

    void stopIsPromptAndRestartable()
    {
        ReplaySource source(syntheticTake(1000, 1, 2.0)); // 500 s take
        QVERIFY(source.start());
        QTest::qWait(50);
        QElapsedTimer timer;
        timer.start();
        source.stop();
        QVERIFY(timer.elapsed() < 200);
        QCOMPARE(source.state(), MotionSource::State::Stopped);
        QVERIFY(source.start());
        QTRY_COMPARE(source.state(), MotionSource::State::Running);
        source.stop();
    }

    void loadsATakeFileInTheBackground()
    {
        MOTIONDEX_REQUIRE_SHARED_DATA("auslan-hq/tctodd1/God-1.tsd");
        ReplaySource source(sharedDataPath(QStringLiteral("auslan-hq/tctodd1/God-1.tsd")));
        QSignalSpy loaded(&source, &ReplaySource::loaded);
        QSignalSpy ended(&source, &ReplaySource::endOfTake);
        QVERIFY(source.start()); // loads first, then plays
        QVERIFY(loaded.wait(5000));
        QVERIFY(source.isLoaded());
        QCOMPARE(source.channelNames().size(), 22);
        const Eigen::Index frames = source.take()->frameCount();
        QVERIFY(ended.wait(int(frames * 1000 / source.nominalRate()) + 5000));
        const std::vector<TimedFrame> played = source.drain();
        QCOMPARE(Eigen::Index(played.size()), frames);
        QCOMPARE(played[3].values[6], source.take()->frames(3, 6));
    }

    void badFilesAreReportedWithTheirName()
    {
        ReplaySource source(QStringLiteral("/nonexistent/take.tsd"));
        QSignalSpy errors(&source, &MotionSource::errorOccurred);
        source.load();
        QVERIFY(errors.wait(5000));
        QVERIFY(errors.first().first().toString().contains(QLatin1String("/nonexistent/take.tsd")));
        QCOMPARE(source.state(), MotionSource::State::Error);
        QVERIFY(!source.isLoaded());
    }
};

QTEST_GUILESS_MAIN(TestReplay)
#include "tst_replay.moc"
