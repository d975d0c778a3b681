// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

// info FILE: what a take file holds, or why it cannot be read.
#include "cli_common.h"
#include "input_error.h"
#include "reader_registry.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

namespace motiondex::cli {

int runInfo(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.addPositionalArgument("FILE", "A take file in any format MotionDex reads.");
    addLoadOptions(parser);
    parser.addOption({"json", "Also write what the file holds as JSON to OUT.", "OUT"});
    if (!parseSubcommand(parser, arguments, "Prints a take file's format, frames, rate, attributes and channels."))
        return parser.isSet("help") ? 0 : 2;
    if (parser.positionalArguments().size() != 1) {
        err() << "error: info takes exactly one FILE\n";
        return 2;
    }
    const auto load = loadOptionsFrom(parser);
    if (!load)
        return 2;
    const std::string file = parser.positionalArguments().front().toStdString();
    try {
        const Take take = loadTake(file, *load);
        const TakeReader *reader = ReaderRegistry::instance().readerFor(file);
        out() << "file:       " << QString::fromStdString(file) << "\n"
              << "format:     " << QString::fromStdString(reader ? reader->formatName() : "?") << "\n"
              << "frames:     " << take.frameCount() << "\n"
              << "rate:       " << take.frameRate << " Hz\n"
              << "duration:   " << QString::number(take.durationSeconds(), 'f', 3) << " s\n"
              << "attributes: " << take.attributeCount() << "\n"
              << "label:      " << QString::fromStdString(take.label) << "\n"
              << "channels:  ";
        for (const auto &name : take.channelNames)
            out() << " " << QString::fromStdString(name);
        out() << "\n";
        if (parser.isSet("json")) {
            QJsonArray channels;
            for (const auto &name : take.channelNames)
                channels.append(QString::fromStdString(name));
            const QJsonObject o{{"file", QString::fromStdString(file)},
                                {"format", QString::fromStdString(reader ? reader->formatName() : "")},
                                {"frames", qint64(take.frameCount())},
                                {"rate", take.frameRate},
                                {"duration", take.durationSeconds()},
                                {"attributes", qint64(take.attributeCount())},
                                {"label", QString::fromStdString(take.label)},
                                {"performer", QString::fromStdString(take.performer)},
                                {"channels", channels}};
            if (!writeJson(parser.value("json"), o))
                return 1;
        }
        return 0;
    } catch (const InputError &error) {
        err() << "error: " << error.what() << "\n";
        return 1;
    }
}

} // namespace motiondex::cli
