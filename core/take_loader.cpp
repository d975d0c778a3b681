// SPDX-FileCopyrightText: 2026 MotionDex developers
// SPDX-License-Identifier: MIT

#include "take_loader.h"

#include "gait_cycles.h"
#include "input_error.h"
#include "readers/reader_registry.h"

#include <algorithm>
#include <cctype>

namespace motiondex {

std::string labelFromFileName(const std::filesystem::path &file)
{
    std::string stem = file.stem().string();
    std::size_t end = stem.size();
    while (end > 0 && std::isdigit(static_cast<unsigned char>(stem[end - 1])))
        --end;
    const auto separator = [](char c) { return c == '-' || c == '_' || c == ' ' || c == '.'; };
    if (end < stem.size() && end > 1 && separator(stem[end - 1])) {
        // "change_mind_-1" -> "change_mind": every separator before the take number goes.
        while (end > 1 && separator(stem[end - 1]))
            --end;
        return stem.substr(0, end);
    }
    return stem;
}

std::string labelFor(const std::filesystem::path &file, LabelSource source)
{
    if (source == LabelSource::Folder) {
        const auto parent = file.parent_path().filename().string();
        return parent.empty() ? labelFromFileName(file) : parent;
    }
    return labelFromFileName(file);
}

std::string labelFor(const std::filesystem::path &file, const LoadOptions &options)
{
    std::string label = labelFor(file, options.labelSource);
    if (auto alias = options.labelAliases.find(label); alias != options.labelAliases.end())
        label = alias->second;
    return label;
}

Take loadTake(const std::filesystem::path &file, const LoadOptions &options)
{
    Take take = ReaderRegistry::instance().read(file, options.read);
    take.label = labelFor(file, options);
    if (take.performer.empty())
        take.performer = file.parent_path().filename().string();
    return take;
}

namespace {

Take pieceOf(const Take &take, Eigen::Index start, Eigen::Index count)
{
    Take piece = take;
    piece.frames = take.frames.middleRows(start, count);
    piece.source = take.source + " [frames " + std::to_string(start + 1) + "–" + std::to_string(start + count) + "]";
    return piece;
}

} // namespace

std::vector<FrameSpan> windowSpans(Eigen::Index frames, int window, int hop)
{
    std::vector<FrameSpan> spans;
    if (window < 2 || hop < 1)
        return spans;
    for (Eigen::Index start = 0; start + window <= frames; start += hop)
        spans.push_back({start, window});
    return spans;
}

std::vector<Take> cutIntoWindows(const Take &take, int window, int hop)
{
    std::vector<Take> windows;
    for (const FrameSpan &span : windowSpans(take.frameCount(), window, hop))
        windows.push_back(pieceOf(take, span.first, span.count));
    return windows;
}

std::vector<Take> cutIntoGaitCycles(const Take &take)
{
    std::vector<Take> strides;
    for (const FrameSpan &cycle : findGaitCycles(take.frames, take.frameRate).cycles)
        strides.push_back(pieceOf(take, cycle.first, cycle.count));
    return strides;
}

LoadedLibrary loadTakes(const std::filesystem::path &root, const LoadOptions &options)
{
    LoadedLibrary library;
    std::error_code ec;
    if (!std::filesystem::is_directory(root, ec)) {
        library.failures.push_back({root.string(), root.string() + ": not a folder"});
        return library;
    }
    std::vector<std::filesystem::path> files;
    const auto &registry = ReaderRegistry::instance();
    for (auto it = std::filesystem::recursive_directory_iterator(
             root, std::filesystem::directory_options::skip_permission_denied, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        if (it->is_regular_file(ec) && registry.hasReaderForExtension(it->path()))
            files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const auto &file : files) {
        try {
            library.takes.push_back(loadTake(file, options));
        } catch (const InputError &error) {
            library.failures.push_back({file.string(), error.what()});
        }
    }
    return library;
}

} // namespace motiondex
