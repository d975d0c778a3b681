// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// bench hostile: the hostile and unlucky inputs of issue 13, each of which must
// be answered (loaded, or refused with a clear error) within 1 s and 256 MiB.
//
// Every case runs in a child process (this executable, `bench hostile --case
// NAME`) so that its peak memory is its own (the child's VmHWM, the whole
// process: Qt and the executable included) and an unbounded allocation cannot
// take the bench with it. The parent writes each case's inputs first, so the
// child's time is the handling alone; the child also reports it.
#include "cli_common.h"

#include "device_profile.h"
#include "input_error.h"
#include "library_store.h"
#include "report_decoder.h"
#include "report_descriptor_parser.h"
#include "take_loader.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <functional>
#include <random>

extern char **environ;

namespace motiondex::cli {

namespace {

constexpr double kTimeLimitMs = 1000.0;
constexpr double kMemoryLimitMiB = 256.0;

const QDir sharedData{QStringLiteral(MOTIONDEX_SHARED_DATA)};

struct HostileCase
{
    const char *name;
    const char *input; // what the case feeds in, for the table
    // Writes the case's inputs into `work` (in the parent). Returns false, with
    // `why`, when it cannot (a shared recording it starts from is missing).
    std::function<bool(const QDir &work, QString &why)> prepare;
    // Handles them (in the child) and says what came of it. InputError is the
    // expected answer to most cases; it is caught by the caller.
    std::function<QString(const QDir &work)> run;
};

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

bool sparseFile(const QString &path, qint64 size)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write("not a take", 10) == 10 && f.resize(size);
}

QString loaded(const Take &take)
{
    return QStringLiteral("loaded: %1 frames × %2 channels").arg(take.frames.rows()).arg(take.frames.cols());
}

// The case's file loaded as an import would load it.
std::function<QString(const QDir &)> loads(const char *file, ReadOptions read = {})
{
    return [file, read](const QDir &work) {
        LoadOptions options;
        options.read = read;
        return loaded(loadTake(work.filePath(QString::fromLatin1(file)).toStdString(), options));
    };
}

ReadOptions resampledTo(double rate)
{
    ReadOptions read;
    read.resampleRate = rate;
    return read;
}

QByteArray bvhWith(const QByteArray &rootName, const QByteArray &joints, const QByteArray &frames,
                   const QByteArray &frameTime, const QByteArray &values)
{
    return "HIERARCHY\nROOT " + rootName + "\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
                                            "Xrotation Yrotation\n"
           + joints + "}\nMOTION\nFrames: " + frames + "\nFrame Time: " + frameTime + "\n" + values;
}

QByteArray bvhFrameTime(const QByteArray &frameTime)
{
    return bvhWith("hips", " End Site\n {\n  OFFSET 0 10 0\n }\n", "2", frameTime, "0 0 0 0 0 0\n1 2 3 4 5 6\n");
}

// A copy of a shared C3D recording with one float parameter (Intel encoding)
// replaced: walks the parameter section as the format lays it out (c3d.org).
bool patchedC3d(const QString &relative, const QByteArray &group, const QByteArray &name, float value,
                const QString &target, QString &why)
{
    QFile in(sharedData.filePath(relative));
    if (!in.open(QIODevice::ReadOnly)) {
        why = QStringLiteral("%1 is not in the shared data").arg(relative);
        return false;
    }
    QByteArray bytes = in.readAll();
    const auto byteAt = [&](qsizetype at) { return at < bytes.size() ? std::uint8_t(bytes[at]) : std::uint8_t(0); };
    qsizetype at = (qsizetype(byteAt(0)) - 1) * 512 + 4;
    int groupId = 0;
    while (at + 4 < bytes.size()) {
        const int length = std::abs(std::int8_t(byteAt(at)));
        const int id = std::int8_t(byteAt(at + 1));
        if (length == 0)
            break;
        const QByteArray entry = bytes.mid(at + 2, length).toUpper();
        const qsizetype offsetField = at + 2 + length;
        const int next = std::int16_t(byteAt(offsetField) | (byteAt(offsetField + 1) << 8));
        if (id < 0 && entry == group)
            groupId = -id;
        if (id > 0 && id == groupId && entry == name && byteAt(offsetField + 2) == 4 && byteAt(offsetField + 3) == 0) {
            std::memcpy(bytes.data() + offsetField + 4, &value, sizeof value);
            return writeFile(target, bytes);
        }
        if (next <= 0)
            break;
        at = offsetField + next;
    }
    why = QStringLiteral("%1 has no float %2:%3").arg(relative, QString::fromLatin1(group), QString::fromLatin1(name));
    return false;
}

std::function<bool(const QDir &, QString &)> c3dWith(const char *group, const char *name, float value)
{
    return [=](const QDir &work, QString &why) {
        return patchedC3d(QStringLiteral("c3d/c3d.org/sample01/Eb015pi.c3d"), group, name, value,
                          work.filePath(QStringLiteral("patched.c3d")), why);
    };
}

QByteArray deviceProfile(const QByteArray &vendorId, const QByteArray &channels)
{
    return R"({"name": "hostile", "match": {"vendorId": )" + vendorId
           + R"(, "productId": 1}, "layout": "channels", "channels": [)" + channels + "]}";
}

QByteArray profileChannel(int index, int byte, const QByteArray &scale = "1", int bits = 8)
{
    return R"({"name": "c)" + QByteArray::number(index) + R"(", "byte": )" + QByteArray::number(byte) + R"(, "bits": )"
           + QByteArray::number(bits) + R"(, "scale": )" + scale + "}";
}

std::function<QString(const QDir &)> profileLoads()
{
    return [](const QDir &work) {
        const DeviceProfile profile = DeviceProfile::load(work.filePath(QStringLiteral("profile.json")));
        return QStringLiteral("loaded: %1 channels").arg(profile.channels.size());
    };
}

std::vector<HostileCase> hostileCases()
{
    std::vector<HostileCase> cases;
    const auto file = [](const char *name, std::function<QByteArray()> bytes) {
        return
            [=](const QDir &work, QString &) { return writeFile(work.filePath(QString::fromLatin1(name)), bytes()); };
    };

    // 1. A 430-byte BVH whose resampled size once overflowed the blob size.
    cases.push_back({"bvh-frame-time-298261-resampled", "BVH, Frames: 2, Frame Time: 298261.615, resample to 100 Hz",
                     file("t.bvh", [] { return bvhFrameTime("298261.615"); }), loads("t.bvh", resampledTo(100))});
    // 3. Memory from small files.
    cases.push_back({"bvh-long-root-name-1500-end-sites", "1 MB BVH: 600 KB ROOT name, 1,500 End Sites",
                     file("t.bvh",
                          [] {
                              QByteArray sites;
                              for (int i = 0; i < 1500; ++i)
                                  sites += " End Site\n {\n  OFFSET 0 1 0\n }\n";
                              return bvhWith(QByteArray(600000, 'r'), sites, "1", "0.01", "0 0 0 0 0 0\n");
                          }),
                     loads("t.bvh")});
    cases.push_back({"bvh-1000-byte-names-1500-joints", "BVH: 1,500 joints named with 1,000 bytes each",
                     file("t.bvh",
                          [] {
                              QByteArray joints;
                              QByteArray values = "0 0 0 0 0 0";
                              for (int i = 0; i < 1500; ++i) {
                                  joints += " JOINT " + QByteArray::number(i).rightJustified(1000, 'j')
                                            + "\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
                                              "  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n";
                                  values += " 1 2 3";
                              }
                              return bvhWith("hips", joints, "2", "0.01", values + "\n" + values + "\n");
                          }),
                     loads("t.bvh")});
    cases.push_back({"bvh-frame-time-1e6-resampled", "BVH, Frame Time: 1e6, resample to 29 Hz",
                     file("t.bvh", [] { return bvhFrameTime("1e6"); }), loads("t.bvh", resampledTo(29))});
    cases.push_back({"bvh-frame-time-1e-300", "BVH, Frame Time: 1e-300",
                     file("t.bvh", [] { return bvhFrameTime("1e-300"); }), loads("t.bvh")});
    cases.push_back({"bvh-frame-time-1e300", "BVH, Frame Time: 1e300",
                     file("t.bvh", [] { return bvhFrameTime("1e300"); }), loads("t.bvh")});
    cases.push_back({"bvh-1000000-joints", "80 MB BVH of 1,000,000 joints",
                     file("t.bvh",
                          [] {
                              QByteArray joints;
                              joints.reserve(72 << 20);
                              for (int i = 0; i < 1000000; ++i)
                                  joints += "JOINT j" + QByteArray::number(i)
                                            + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n"
                                              "End Site\n{\nOFFSET 0 1 0\n}\n}\n";
                              return bvhWith("hips", joints, "1", "0.01", "0\n");
                          }),
                     loads("t.bvh")});
    cases.push_back({"c3d-rate-1/33000-resampled", "C3D POINT:RATE 1/33000 (c3d.org Eb015pi), resample to 1000 Hz",
                     c3dWith("POINT", "RATE", 1.0f / 33000), loads("patched.c3d", resampledTo(1000))});
    cases.push_back(
        {"c3d-rate-0", "C3D POINT:RATE 0 (c3d.org Eb015pi)", c3dWith("POINT", "RATE", 0.0f), loads("patched.c3d")});
    cases.push_back({"c3d-scale-nan", "C3D POINT:SCALE NaN, integer data (c3d.org Eb015pi)",
                     c3dWith("POINT", "SCALE", std::numeric_limits<float>::quiet_NaN()), loads("patched.c3d")});
    for (const auto &[name, input, fileName, size] :
         {std::tuple{"sparse-2GiB-c3d", "2 GiB sparse file named .c3d, not a C3D", "big.c3d", qint64(2) << 30},
          std::tuple{"sparse-2GiB-tsd", "2 GiB sparse file named .tsd", "big.tsd", qint64(2) << 30},
          std::tuple{"sparse-9GiB-c3d", "9 GiB sparse file named .c3d", "big.c3d", qint64(9) << 30},
          std::tuple{"sparse-2GiB-trc", "2 GiB sparse file named .trc", "big.trc", qint64(2) << 30},
          std::tuple{"sparse-2GiB-mvnx", "2 GiB sparse file named .mvnx", "big.mvnx", qint64(2) << 30}}) {
        const QString target = QString::fromLatin1(fileName);
        cases.push_back({name, input,
                         [=](const QDir &work, QString &) { return sparseFile(work.filePath(target), size); },
                         loads(fileName)});
    }
    cases.push_back({"sparse-500MiB-tsd", "500 MiB sparse file named .tsd (zeros, under the file limit)",
                     [](const QDir &work, QString &) {
                         QFile f(work.filePath(QStringLiteral("zeros.tsd")));
                         return f.open(QIODevice::WriteOnly) && f.resize(qint64(500) << 20);
                     },
                     loads("zeros.tsd")});
    // Marker formats: counts their headers declare are not trusted for allocation.
    cases.push_back({"trc-1000000-markers-declared", "TRC whose header declares 1,000,000 markers, 2 frames of 3",
                     file("t.trc",
                          [] {
                              return QByteArray(
                                  "PathFileType\t4\t(X/Y/Z)\tt.trc\n"
                                  "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\t"
                                  "OrigDataStartFrame\tOrigNumFrames\n"
                                  "100\t100\t2\t1000000\tm\t100\t1\t2\n"
                                  "Frame#\tTime\tm1\t\t\tm2\t\t\tm3\t\t\n"
                                  "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3\n"
                                  "1\t0.00\t1\t2\t3\t4\t5\t6\t7\t8\t9\n"
                                  "2\t0.01\t1\t2\t3\t4\t5\t6\t7\t8\t9\n");
                          }),
                     loads("t.trc")});
    cases.push_back({"mvnx-segment-count-1e9", "MVNX whose frames declare 1,000,000,000 segments, positions of one",
                     file("t.mvnx",
                          [] {
                              QByteArray frames;
                              for (int f = 0; f < 3; ++f)
                                  frames += "<frame time=\"" + QByteArray::number(f * 17)
                                            + "\" type=\"normal\"><orientation>1 0 0 0</orientation><position>0 0 "
                                            + QByteArray::number(f) + "</position></frame>\n";
                              return "<?xml version=\"1.0\"?>\n<mvnx version=\"4\"><subject frameRate=\"60\" "
                                     "segmentCount=\"1000000000\"><segments><segment label=\"Pelvis\" "
                                     "id=\"1\"/></segments><frames segmentCount=\"1000000000\">\n"
                                     + frames + "</frames></subject></mvnx>\n";
                          }),
                     loads("t.mvnx")});
    cases.push_back({"csv-one-line-of-100MiB", "100 MiB CSV of one line without a separator",
                     file("line.csv", [] { return QByteArray(100 << 20, 'x'); }), loads("line.csv")});
    cases.push_back({"csv-10M-columns", "20 MB CSV: one row of 10,000,000 columns",
                     file("wide.csv",
                          [] {
                              QByteArray row;
                              row.reserve(20 << 20);
                              for (int i = 0; i < 10000000; ++i)
                                  row += "1,";
                              row.back() = '\n';
                              return row;
                          }),
                     loads("wide.csv")});
    cases.push_back({"query-3-frames-2000-columns", "a library of four 3-frame × 2,000-column takes, queried with one",
                     [](const QDir &work, QString &) {
                         std::mt19937 random(5);
                         std::uniform_real_distribution<double> value(-1, 1);
                         for (int t = 0; t < 4; ++t) {
                             QByteArray text;
                             for (int r = 0; r < 3; ++r) {
                                 for (int c = 0; c < 2000; ++c)
                                     text += QByteArray::number(value(random), 'g', 6) + (c + 1 < 2000 ? "," : "\n");
                             }
                             if (!writeFile(work.filePath(QStringLiteral("library/take%1.csv").arg(t)), text))
                                 return false;
                         }
                         return true;
                     },
                     [](const QDir &work) {
                         const LoadedLibrary library = loadTakes(
                             work.filePath(QStringLiteral("library")).toStdString());
                         const MotionIndex index = buildFolderIndex(library.takes, IndexParams{});
                         const QueryResult result = index.query(TakeMoments::of(library.takes[0].frames), {});
                         return QStringLiteral("answered: %1 matches, best Ψ %2")
                             .arg(result.matches.size())
                             .arg(result.matches.empty() ? 0.0 : result.matches.front().psi, 0, 'f', 3);
                     }});
    // 4. Values the signature cannot square.
    cases.push_back({"csv-values-1e200", "CSV of values 1e200",
                     file("big.csv", [] { return "1e200,2e200\n3e200,1e200\n"; }), loads("big.csv")});
    cases.push_back({"csv-values-1e-200", "CSV of values 1e-200",
                     file("tiny.csv", [] { return "1e-200,2e-200\n3e-200,1e-200\n"; }), loads("tiny.csv")});
    // 6. Undefined behaviour.
    cases.push_back({"amc-frame-number-int64-max", "HDM05 AMC whose second frame is numbered 9223372036854775807",
                     [](const QDir &work, QString &why) {
                         QFile asf(sharedData.filePath(QStringLiteral("hdm05/3/HDM_dg.asf")));
                         QFile amc(sharedData.filePath(QStringLiteral("hdm05/3/HDM_dg_grabHighR_014_120.amc")));
                         if (!asf.open(QIODevice::ReadOnly) || !amc.open(QIODevice::ReadOnly)) {
                             why = QStringLiteral("hdm05/3 is not in the shared data");
                             return false;
                         }
                         QByteArray text = amc.readAll();
                         const qsizetype second = text.indexOf("\n2\n");
                         const qsizetype third = text.indexOf("\n3\n");
                         if (second < 0 || third < 0)
                             return false;
                         text = text.left(second) + "\n9223372036854775807\n"
                                + text.mid(second + 3, third - second - 2);
                         return writeFile(work.filePath(QStringLiteral("HDM_dg.asf")), asf.readAll())
                                && writeFile(work.filePath(QStringLiteral("HDM_dg_hostile_120.amc")), text);
                     },
                     loads("HDM_dg_hostile_120.amc")});
    // 7. Not files; device profiles; the HID descriptor.
    cases.push_back({"directory-as-take", "a folder named take.csv",
                     [](const QDir &work, QString &) { return work.mkpath(QStringLiteral("take.csv")); },
                     loads("take.csv")});
    cases.push_back({"fifo-as-take", "a FIFO named take.csv (nobody writes to it)",
                     [](const QDir &work, QString &) {
                         return ::mkfifo(QFile::encodeName(work.filePath(QStringLiteral("take.csv"))).constData(), 0600)
                                == 0;
                     },
                     loads("take.csv")});
    cases.push_back({"dangling-link-as-take", "a symbolic link to nothing named take.csv",
                     [](const QDir &work, QString &) {
                         return QFile::link(work.filePath(QStringLiteral("nothing")),
                                            work.filePath(QStringLiteral("take.csv")));
                     },
                     loads("take.csv")});
    cases.push_back({"profile-vendor-id-1e30", "device profile with \"vendorId\": 1e30",
                     file("profile.json", [] { return deviceProfile("1e30", profileChannel(0, 0)); }), profileLoads()});
    cases.push_back({"profile-channel-at-byte-4095", "device profile with a 32-bit channel at byte 4095 (past 4,096)",
                     file("profile.json", [] { return deviceProfile("4660", profileChannel(0, 4095, "1", 32)); }),
                     profileLoads()});
    cases.push_back({"profile-scale-1e308", "device profile with a channel scale of 1e308",
                     file("profile.json", [] { return deviceProfile("4660", profileChannel(0, 0, "1e308")); }),
                     profileLoads()});
    cases.push_back({"profile-200000-channels", "device profile of 200,000 channels",
                     file("profile.json",
                          [] {
                              QByteArray channels;
                              for (int i = 0; i < 200000; ++i)
                                  channels += (i ? "," : "") + profileChannel(i, i % 8);
                              return deviceProfile("4660", channels);
                          }),
                     profileLoads()});
    cases.push_back({"hid-descriptor-32768-inputs", "30-byte HID report descriptor declaring 32,768 same-named inputs",
                     file("descriptor.bin",
                          [] {
                              // Usage Page (Generic Desktop), Usage (X), Logical 0..255, Report Size 8,
                              // Report Count 32768, Input (Data, Variable), within an application collection.
                              return QByteArray::fromHex("05010904a101093015002600ff75089600808102c0");
                          }),
                     [](const QDir &work) {
                         QFile f(work.filePath(QStringLiteral("descriptor.bin")));
                         if (!f.open(QIODevice::ReadOnly))
                             return QStringLiteral("cannot read the descriptor");
                         const ReportDescriptor descriptor = ReportDescriptorParser::parse(f.readAll(), f.fileName());
                         const ReportDecoder decoder = ReportDecoder::fromDescriptor(descriptor);
                         return QStringLiteral("loaded: %1 channels").arg(decoder.channelCount());
                     }});
    // 5. Opening never writes into a file that is not a library.
    cases.push_back(
        {"foreign-sqlite-opened", "an SQLite contacts database opened as a library",
         [](const QDir &work, QString &why) {
             const QString path = work.filePath(QStringLiteral("contacts.sqlite"));
             {
                 QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("c"));
                 db.setDatabaseName(path);
                 QSqlQuery q(db);
                 if (!db.open() || !q.exec(QStringLiteral("CREATE TABLE contacts(name TEXT, phone TEXT)"))
                     || !q.exec(QStringLiteral("INSERT INTO contacts VALUES('Ann', '0123')"))) {
                     why = QStringLiteral("cannot create the contacts database");
                     return false;
                 }
                 db.close();
             }
             QSqlDatabase::removeDatabase(QStringLiteral("c"));
             return true;
         },
         [](const QDir &work) {
             const QString path = work.filePath(QStringLiteral("contacts.sqlite"));
             QFile f(path);
             const QByteArray before = f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
             f.close();
             QString error;
             LibraryStore store;
             const bool opened = store.open(path, &error);
             store.close();
             const bool unchanged = f.open(QIODevice::ReadOnly) && f.readAll() == before;
             return QStringLiteral("%1: %2 (the file is %3)")
                 .arg(opened ? QStringLiteral("opened") : QStringLiteral("refused"), opened ? QString() : error,
                      unchanged ? QStringLiteral("unchanged") : QStringLiteral("CHANGED"));
         }});
    return cases;
}

// The process's peak resident memory since its exec (VmHWM). Not wait4's
// ru_maxrss: Linux carries the spawning process's peak across exec into it.
qint64 peakResidentKiB()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray &line : status.readAll().split('\n'))
        if (line.startsWith("VmHWM:"))
            return line.mid(6).trimmed().split(' ').value(0).toLongLong();
    return -1;
}

// In the child: run one case, print "<milliseconds>\t<peak KiB>\t<outcome>" on stdout.
int runOneCase(const HostileCase &hostile, const QDir &work)
{
    QElapsedTimer timer;
    timer.start();
    QString outcome;
    try {
        outcome = hostile.run(work);
    } catch (const InputError &e) {
        outcome = QStringLiteral("refused: ") + QString::fromUtf8(e.what());
    } catch (const std::exception &e) {
        outcome = QStringLiteral("refused (%1): ").arg(QString::fromLatin1(typeid(e).name()))
                  + QString::fromUtf8(e.what());
    }
    const double ms = double(timer.nsecsElapsed()) / 1e6;
    out() << QString::number(ms, 'f', 3) << '\t' << peakResidentKiB() << '\t' << outcome.simplified() << '\n';
    out().flush();
    return 0;
}

struct CaseResult
{
    QString outcome;
    double handlingMs = 0.0;
    double processMs = 0.0;
    double peakMiB = 0.0;
    bool ran = false;
};

// In the parent: this executable on one case, its answer and its peak memory.
CaseResult spawnCase(const HostileCase &hostile, const QDir &work)
{
    CaseResult result;
    const QByteArray self = QFile::encodeName(QCoreApplication::applicationFilePath());
    const QByteArray resultPath = QFile::encodeName(work.filePath(QStringLiteral("answer.txt")));
    const QByteArray workPath = QFile::encodeName(work.path());
    std::vector<QByteArray> args{self, "bench", "hostile", "--case", hostile.name, "--work", workPath};
    std::vector<char *> argv;
    for (QByteArray &a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, resultPath.constData(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0600);
    QElapsedTimer timer;
    timer.start();
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, self.constData(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) {
        result.outcome = QStringLiteral("could not start: %1").arg(QString::fromLocal8Bit(std::strerror(spawned)));
        return result;
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.processMs = double(timer.nsecsElapsed()) / 1e6;
    QFile answer(QString::fromLocal8Bit(resultPath));
    const QString text = answer.open(QIODevice::ReadOnly) ? QString::fromUtf8(answer.readAll()).trimmed() : QString();
    const QStringList fields = text.split(QLatin1Char('\t'));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || fields.size() < 3) {
        result.outcome = WIFSIGNALED(status) ? QStringLiteral("CRASHED: signal %1").arg(WTERMSIG(status))
                                             : QStringLiteral("FAILED: exit %1 %2").arg(WEXITSTATUS(status)).arg(text);
        return result;
    }
    result.ran = true;
    result.handlingMs = fields[0].toDouble();
    result.peakMiB = fields[1].toDouble() / 1024.0;
    result.outcome = fields.mid(2).join(QLatin1Char(' '));
    return result;
}

} // namespace

int runHostileBench(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addOption({"case", "Run only the case NAME (in this process; the bench runs each case so).", "NAME"});
    parser.addOption({"work", "The folder the case's inputs were written to (with --case).", "DIR"});
    parser.addOption({"json", "Also write one JSON object per case to FILE.", "FILE"});
    if (!parseSubcommand(parser, arguments,
                         "Feeds every hostile input of issue 13 to MotionDex, each in a process of its own, and "
                         "measures the time and peak memory of its answer against 1 s and 256 MiB."))
        return parser.isSet("help") ? 0 : 2;
    const std::vector<HostileCase> cases = hostileCases();
    if (parser.isSet("case")) {
        for (const HostileCase &hostile : cases)
            if (QString::fromLatin1(hostile.name) == parser.value("case"))
                return runOneCase(hostile, QDir(parser.value("work")));
        err() << "error: bench hostile: no case named '" << parser.value("case") << "'\n";
        return 2;
    }

    out() << QStringLiteral("%1  %2  %3  %4  %5  %6\n")
                 .arg("case", -36)
                 .arg("ms", 8)
                 .arg("proc ms", 8)
                 .arg("peak MiB", 8)
                 .arg("within", 6)
                 .arg("answer");
    QJsonArray rows;
    int failures = 0;
    for (const HostileCase &hostile : cases) {
        QTemporaryDir dir;
        const QDir work(dir.path());
        QString why;
        work.mkpath(QStringLiteral("library"));
        CaseResult result;
        if (!hostile.prepare(work, why))
            result.outcome = QStringLiteral("not run: ")
                             + (why.isEmpty() ? QStringLiteral("its input could not be written") : why);
        else
            result = spawnCase(hostile, work);
        const bool within = result.ran && result.handlingMs <= kTimeLimitMs && result.peakMiB <= kMemoryLimitMiB
                            && !result.outcome.contains(QLatin1String("CHANGED"));
        failures += within ? 0 : 1;
        out() << QStringLiteral("%1  %2  %3  %4  %5  %6\n")
                     .arg(QString::fromLatin1(hostile.name), -36)
                     .arg(result.handlingMs, 8, 'f', 1)
                     .arg(result.processMs, 8, 'f', 1)
                     .arg(result.peakMiB, 8, 'f', 1)
                     .arg(within ? QStringLiteral("yes") : QStringLiteral("NO"), 6)
                     .arg(result.outcome.left(160));
        out().flush();
        QJsonObject row;
        row["case"] = QString::fromLatin1(hostile.name);
        row["input"] = QString::fromUtf8(hostile.input);
        row["answer"] = result.outcome;
        row["handling_ms"] = result.handlingMs;
        row["process_ms"] = result.processMs;
        row["peak_rss_mib"] = result.peakMiB;
        row["within_limits"] = within;
        rows.append(row);
    }
    out() << QStringLiteral("%1 of %2 cases answered within %3 ms and %4 MiB (peak RSS of the whole process)\n")
                 .arg(int(cases.size()) - failures)
                 .arg(cases.size())
                 .arg(kTimeLimitMs)
                 .arg(kMemoryLimitMiB);
    if (parser.isSet("json") && !writeJson(parser.value("json"), rows))
        return 1;
    return failures == 0 ? 0 : 1;
}

} // namespace motiondex::cli
